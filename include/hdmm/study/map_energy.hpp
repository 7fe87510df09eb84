#pragma once
// Energy of a duty cycle from steady-state maps, the paper's way (its eq. energyexpenditure):
//   psi3_paper = dt sum P_load / eta(f, v)   where the actuator drives the load,
//                dt sum P_load * eta(f, v)   where the load drives it (the battery gets P eta),
// with eta the DC-bus efficiency of the steady-state map, bilinearly interpolated; and from a
// map of the steady-state DC power itself, dt sum P_dc(f, v), which also counts what holding a
// load costs (eta -> 0 as v -> 0 makes P / eta ill-conditioned there, and the paper's sum
// counts nothing for a load held still). The drivetrain is symmetric in the direction of
// motion, (f, v) ~ (-f, -v), so the maps cover v >= 0 and both signs of force.
#include <vector>

#include "hdmm/emla/drivetrain.hpp"
#include "hdmm/scalar/lanes.hpp"

namespace hdmm::study {

struct PowerMap {
  std::vector<double> speed_m_s, force_N;      // ascending, uniform grids
  std::vector<double> dc_power_W, efficiency;  // row-major [force][speed]; NaN: undefined
  // The same, column-major [speed][force] with columns of column_stride (force_N.size() plus
  // kLanes of padding): the payload lanes share the speed, so their forces' rows are a few
  // consecutive entries of one column (one load instead of gathers).
  std::vector<double> dc_power_columns_W, efficiency_columns;
  std::size_t column_stride = 0;
  double dcPower(double f, double v) const;  // bilinear; clamped to the grid
  double dcEfficiency(double f, double v) const;
};

PowerMap buildPowerMap(const emla::EmlaParams& p, double max_speed_m_s, double max_force_N,
                       int n_speed, int n_force, const emla::EvaluationOptions& o = {});

struct MapEnergies {
  double paper_J = 0;      // dt sum P / eta (or P eta), eta interpolated
  double power_map_J = 0;  // dt sum P_dc(f, v) interpolated
};

// Accumulated sample by sample; weight_s is the sample's quadrature weight (trapezoidal).
// R is double, or Lanes for the payload lanes (one force per lane, the speed shared).
template <class R>
class BasicMapEnergyAccumulator {
 public:
  BasicMapEnergyAccumulator(const PowerMap& map, bool regeneration_to_battery)
      : map_(&map), regen_(regeneration_to_battery) {}
  void add(double weight_s, const R& force_N, double speed_m_s);
  MapEnergies energies(int lane = 0) const {
    return {hdmm::lane(paper_J_, lane), hdmm::lane(power_map_J_, lane)};
  }

 private:
  const PowerMap* map_;
  bool regen_;
  R paper_J_ = 0.0, power_map_J_ = 0.0;
};
using MapEnergyAccumulator = BasicMapEnergyAccumulator<double>;
extern template class BasicMapEnergyAccumulator<double>;
extern template class BasicMapEnergyAccumulator<Lanes>;

MapEnergies mapEnergies(const PowerMap& map, const std::vector<double>& force_N,
                        const std::vector<double>& speed_m_s, double dt_s,
                        bool regeneration_to_battery);

}  // namespace hdmm::study
