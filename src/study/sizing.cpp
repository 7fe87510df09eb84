#include "hdmm/study/sizing.hpp"

#include <algorithm>
#include <cmath>

#include "hdmm/emla/efficiency_map.hpp"

namespace hdmm::study {

double batteryCapacity_Wh(const BatteryOptions& b, double e) {
  const double drawn = b.cycles_per_shift * e + b.auxiliary_power_W * b.shift_duration_s;
  return drawn / (b.battery_efficiency * b.converter_efficiency * b.depth_of_discharge) / 3600.0;
}

double batteryCapacityPerKg_Wh(const BatteryOptions& b, double de) {
  return b.cycles_per_shift * de /
         (b.battery_efficiency * b.converter_efficiency * b.depth_of_discharge) / 3600.0;
}

std::vector<BatteryPoint> batterySizing(const SweepResult& sweep, const BatteryOptions& b) {
  std::vector<BatteryPoint> out;
  for (const PayloadPoint& p : sweep.points)
    out.push_back({p.payload_kg, p.machine_energy_J, p.machine_energy_per_kg,
                   batteryCapacity_Wh(b, p.machine_energy_J),
                   batteryCapacityPerKg_Wh(b, p.machine_energy_per_kg)});
  return out;
}

double maxPayload_kg(const emla::EmlaParams& p, const AffineLoads& loads, std::size_t a,
                     double limit, const emla::EvaluationOptions& o, bool& bounded) {
  const unsigned peak = emla::kCurrentLimit | emla::kVoltageLimit | emla::kSpeedLimit;
  const auto inside = [&](double m) {  // stops at the first sample outside
    ActuatorStream<double> run(p, loads, a, m, o);
    while (run.next())
      if (run.emla().flags & peak) return false;
    return true;
  };
  bounded = true;
  if (!inside(0.0)) return 0.0;
  if (inside(limit)) {
    bounded = false;
    return limit;
  }
  double lo = 0, hi = limit;
  while (hi - lo > 0.01) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return lo;
}

std::vector<ActuatorSizing> actuatorSizing(const std::vector<emla::EmlaParams>& emlas,
                                           const AffineLoads& loads, const SweepResult& sweep,
                                           const emla::EvaluationOptions& o, double limit) {
  std::vector<ActuatorSizing> out;
  if (sweep.points.empty()) return out;
  const PayloadPoint& last = sweep.points.back();
  for (std::size_t a = 0; a < emlas.size(); ++a) {
    const emla::EmlaParams& p = emlas[a];
    const ActuatorPoint& r = last.actuators[a];
    ActuatorSizing s;
    s.name = p.name;
    s.required_peak_force_N = r.value.peak_force_N;
    s.required_rms_force_N = r.value.rms_force_N;
    s.required_peak_speed_m_s = r.value.peak_speed_m_s;
    s.required_peak_power_W = r.value.peak_power_W;
    const unsigned peak = emla::kCurrentLimit | emla::kVoltageLimit | emla::kSpeedLimit;
    s.available_peak_force_N =
        emla::envelopeForce_N(p, emla::Quadrant::Motoring, s.required_peak_speed_m_s, peak);
    s.available_continuous_force_N = emla::envelopeForce_N(
        p, emla::Quadrant::Motoring, s.required_peak_speed_m_s, peak | emla::kOutsideContinuous);
    s.available_speed_m_s = emla::maxLoadSpeed_m_s(p);
    for (int i = 1; i <= 40; ++i) {  // the peak envelope's largest mechanical power
      const double v = s.available_speed_m_s * i / 40.0;
      const double f = emla::envelopeForce_N(p, emla::Quadrant::Motoring, v, peak);
      if (std::isfinite(f)) s.available_peak_power_W = std::max(s.available_peak_power_W, f * v);
    }
    s.max_payload_kg = maxPayload_kg(p, loads, a, limit, o, s.max_payload_bounded);
    out.push_back(s);
  }
  return out;
}

}  // namespace hdmm::study
