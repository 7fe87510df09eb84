// Energy from steady-state maps (the paper's way) against the full EMLA model on the
// reference duty at 200 kg: the power map agrees with the quasi-static model within the
// map's interpolation error, and converges as the grid is refined.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "hdmm/emla/efficiency_map.hpp"
#include "hdmm/io/study_config.hpp"
#include "hdmm/scalar/lanes.hpp"
#include "hdmm/study/map_energy.hpp"
#include "hdmm/study/payload_study.hpp"
#include "reference_machine.hpp"

namespace hdmm::study {
namespace {

TEST(MapEnergy, PowerMapAgreesWithTheQuasiStaticModelWithinItsInterpolationError) {
  const io::StudyInputs in =
      io::loadStudy(test::referenceConfigPath(), {.trajectory = true, .emla = true});
  const IkResult motion = solveInverseKinematics(in.model, *in.trajectory, in.ik);
  const AffineLoads loads = affineLoads(in.model, motion);
  const double m = 200, dt = loads.dt_s;
  for (std::size_t a = 0; a < 2; ++a) {  // lift and tilt
    const emla::EmlaParams& p = in.emlas[a];
    std::vector<double> f(loads.samples()), v = loads.speed_m_s[a];
    double fmax = 0, vmax = 0, quasi_static = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      f[k] = loads.f0_N[a][k] + m * loads.f1_N_kg[a][k];
      fmax = std::max(fmax, std::abs(f[k]));
      vmax = std::max(vmax, std::abs(v[k]));
      const double w = (k == 0 || k + 1 == f.size()) ? 0.5 * dt : dt;
      quasi_static += w * emla::steadyState(p, f[k], v[k]).battery_power_W;
    }
    const ActuatorRun<double> full = runActuator<double>(p, loads, a, m);
    // Bilinear interpolation of a piecewise-smooth map converges at second order: each
    // refinement (step halved) cuts the error by more than 2, and the difference between
    // successive grids bounds the error of the coarser one (Richardson: 4/3 of it).
    std::vector<double> err, energy;
    for (int n : {26, 51, 101, 201}) {
      const PowerMap map = buildPowerMap(p, 1.05 * vmax, 1.05 * fmax, n, 2 * n - 1);
      const MapEnergies e = mapEnergies(map, f, v, dt, true);
      energy.push_back(e.power_map_J);
      err.push_back(std::abs(e.power_map_J - quasi_static));
      std::printf(
          "%s %3dx%3d map: E_power_map %.2f J, quasi-static model %.2f J (|diff| %.2f J), "
          "paper's eta sum %.1f J, full model %.1f J\n",
          p.name.c_str(), n, 2 * n - 1, e.power_map_J, quasi_static, err.back(), e.paper_J,
          full.summary.energy_J);
    }
    for (std::size_t g = 0; g + 1 < err.size(); ++g) {
      EXPECT_GT(err[g] / err[g + 1], 2.0) << "grid " << g;
      EXPECT_LE(err[g], 2.0 * 4.0 / 3.0 * std::abs(energy[g] - energy[g + 1])) << "grid " << g;
    }
    const double previous = err.back();
    // The dynamics (inertia, di/dt, elastic rates) change the cycle energy by under 0.5 %.
    EXPECT_NEAR(full.summary.energy_J, quasi_static, 5e-3 * std::abs(quasi_static));
    EXPECT_LT(previous, 1e-4 * std::abs(quasi_static));  // 201 x 401 grid: within 0.01 %
  }
}

// The payload lanes' lookups (one column load and two permutes while the lanes' force rows lie
// within kLanes - 1 consecutive rows, else gathers) against one scalar accumulator per lane.
// Lanes close together take the window, lanes spread over the map the gathers, and lanes whose
// first and last rows lie 6 apart (the window's last row used) or 7 apart (the first case of
// the gathers) the edge between them; the test counts the cases from the grid itself. Forces
// and speeds beyond the grid test the clamping.
TEST(MapEnergy, LanesMatchOneScalarAccumulatorPerLane) {
  const io::StudyInputs in = io::loadStudy(test::referenceConfigPath(), {.emla = true});
  const double fmax = 20e3, vmax = 0.1;
  const PowerMap map = buildPowerMap(in.emlas[0], vmax, fmax, 26, 51);
  const double step = map.force_N[1] - map.force_N[0];
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> force(-1.2 * fmax, 1.2 * fmax),
      speed(-1.2 * vmax, 1.2 * vmax), tight(0, 2.0 * step), edge(5.0 * step, 8.0 * step);
  for (bool regen : {true, false}) {
    BasicMapEnergyAccumulator<Lanes> lanes(map, regen);
    std::vector<MapEnergyAccumulator> alone(kLanes, MapEnergyAccumulator(map, regen));
    // hi - lo of the lanes' rows: < 6 and 6 (window, its edge), 7 (gathers, their edge), more
    int spans[4] = {0, 0, 0, 0};
    for (int k = 0; k < 6000; ++k) {
      const double v = speed(rng), w = 1e-3 * (1 + k % 3);
      const int mode = k % 3;  // tight, near the edge, spread
      const double base = force(rng);
      const double delta = mode == 0 ? tight(rng) / (kLanes - 1) : edge(rng) / (kLanes - 1);
      Lanes f;
      std::int64_t lo = 1 << 30, hi = -1;
      for (int l = 0; l < kLanes; ++l) {
        f.set(l, mode == 2 ? force(rng) : base + l * delta);
        const double x = std::clamp(v < 0 ? -f[l] : f[l], map.force_N.front(), map.force_N.back());
        const auto row = std::min<std::int64_t>(std::floor((x - map.force_N.front()) / step),
                                                static_cast<std::int64_t>(map.force_N.size()) - 2);
        lo = std::min(lo, row), hi = std::max(hi, row);
        alone[l].add(w, f[l], v);
      }
      spans[std::clamp<std::int64_t>(hi - lo - (kLanes - 3), 0, 3)] += 1;
      lanes.add(w, f, v);
    }
    EXPECT_GT(spans[0], 2000);
    EXPECT_GT(spans[1], 100);
    EXPECT_GT(spans[2], 100);
    EXPECT_GT(spans[3], 1500);
    for (int l = 0; l < kLanes; ++l) {
      const MapEnergies a = lanes.energies(l), b = alone[l].energies();
      EXPECT_NEAR(a.paper_J, b.paper_J, 1e-12 * std::abs(b.paper_J)) << "lane " << l;
      EXPECT_NEAR(a.power_map_J, b.power_map_J, 1e-12 * std::abs(b.power_map_J)) << "lane " << l;
    }
  }
}

}  // namespace
}  // namespace hdmm::study
