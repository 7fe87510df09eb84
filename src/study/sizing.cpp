#include "hdmm/study/sizing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "hdmm/emla/efficiency_map.hpp"
#include "hdmm/scalar/lane_reductions.hpp"

namespace hdmm::study {

double shiftEnergy_J(const BatteryOptions& b, double e) {
  const double drawn = b.cycles_per_shift * e + b.auxiliary_power_W * b.shift_duration_s;
  return drawn / (b.battery_efficiency * b.converter_efficiency);
}

double batteryCapacity_Wh(const BatteryOptions& b, double e) {
  return shiftEnergy_J(b, e) / b.depth_of_discharge / 3600.0;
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

double maxPayloadThermal_kg(const AffineLoads& L, std::size_t a, double bound, double limit,
                            bool& bounded) {
  const std::vector<double>&f0 = L.f0_N[a], &f1 = L.f1_N_kg[a];
  const double n = static_cast<double>(f0.size());
  double s00 = 0, s01 = 0, s11 = 0;
  for (std::size_t k = 0; k < f0.size(); ++k)
    s00 += f0[k] * f0[k], s01 += f0[k] * f1[k], s11 += f1[k] * f1[k];
  // c2 m^2 + 2 c1 m + (c0 - bound^2) = 0
  const double c0 = s00 / n, c1 = s01 / n, c2 = s11 / n, b2 = bound * bound;
  bounded = true;
  if (!(bound > 0) || c0 > b2) return 0.0;
  if (c2 <= 0) {  // the payload does not load this actuator
    bounded = false;
    return limit;
  }
  // The larger root, written to avoid cancellation when c1 > 0.
  const double disc = std::sqrt(std::max(0.0, c1 * c1 - c2 * (c0 - b2)));
  const double root = c1 > 0 ? (b2 - c0) / (c1 + disc) : (disc - c1) / c2;
  if (root >= limit) {
    bounded = false;
    return limit;
  }
  return std::max(0.0, root);
}

namespace {
struct LimitText {
  const char *name, *key, *unit;
};
constexpr LimitText kLimitText[] = {{"peak force", "peak_force", "A"},
                                    {"thermal", "thermal", "N"},
                                    {"speed", "speed", "m_s"},
                                    {"voltage", "voltage", "V"}};
}  // namespace

void judge(LimitCheck& c) {
  c.utilisation_percent =
      c.available > 0 ? 100 * c.required / c.available : std::numeric_limits<double>::quiet_NaN();
  c.pass = !beyondBound(c.required, c.available);
  if (c.pass) c.first_failure_t_s = std::numeric_limits<double>::quiet_NaN();
}

const char* limitName(Limit l) { return kLimitText[static_cast<int>(l)].name; }
const char* limitKey(Limit l) { return kLimitText[static_cast<int>(l)].key; }
const char* limitUnit(Limit l) { return kLimitText[static_cast<int>(l)].unit; }

bool ActuatorSizing::pass() const {
  return std::all_of(std::begin(limits), std::end(limits),
                     [](const LimitCheck& c) { return c.pass; });
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string format(const char* f, double v) {
  std::array<char, 64> b{};
  std::snprintf(b.data(), b.size(), f, v);
  return b.data();
}

// The value of a check with its unit, for people: kN for forces.
std::string quantity(Limit l, double v) {
  switch (l) {
    case Limit::PeakForce:
      return format("%.3g A", v);
    case Limit::Thermal:
      return format("%.3g kN", v / 1e3);
    case Limit::Speed:
      return format("%.3g m/s", v);
    case Limit::Voltage:
      return format("%.3g V", v);
  }
  return "";
}

}  // namespace

std::string utilisationText(const LimitCheck& c) {
  if (!std::isfinite(c.utilisation_percent)) return "-";
  const std::string text = format("%.1f", c.utilisation_percent);
  return !c.pass && text == "100.0" ? "> 100.0" : text;
}

std::string failureLine(const ActuatorSizing& s) {
  const auto percent = [](const LimitCheck& c) {
    return std::isfinite(c.utilisation_percent) ? utilisationText(c) + " %" : "no capacity";
  };
  if (s.pass()) return "";
  const Limit b = s.binding;
  const LimitCheck& c = s.check(b);
  std::string line = s.name + " fails " + limitName(b) + ": ";
  switch (b) {
    case Limit::PeakForce:
      line += quantity(b, c.required) + " phase current at t = " + format("%.2f s", c.required_t_s);
      break;
    case Limit::Thermal:
      line += quantity(b, c.required) + " RMS force over the cycle";
      break;
    case Limit::Speed:
      line += quantity(b, c.required) + " at t = " + format("%.2f s", c.required_t_s);
      break;
    case Limit::Voltage:
      line += quantity(b, c.required) + " phase voltage at t = " + format("%.2f s", c.required_t_s);
      break;
  }
  if (std::isfinite(c.first_failure_t_s))
    line += b == Limit::Thermal
                ? " (its heat budget used up at t = " + format("%.2f s)", c.first_failure_t_s)
                : " (beyond the bound from t = " + format("%.2f s)", c.first_failure_t_s);
  line += ", available " + quantity(b, c.available);
  if (b == Limit::Thermal) line += " continuous at " + format("%.3g m/s", s.rms_speed_m_s);
  line += " (" + percent(c) + ")";
  std::string others;
  for (const Limit l : kLimits)
    if (l != b && !s.check(l).pass)
      others +=
          std::string(others.empty() ? "" : ", ") + limitName(l) + " (" + percent(s.check(l)) + ")";
  if (!others.empty()) line += "; also " + others;
  return line;
}

ActuatorSizing sizeActuator(const emla::EmlaParams& p, const AffineLoads& loads, std::size_t a,
                            double m, const Scalars& value, const emla::EvaluationOptions& o,
                            double limit, const ChainPeaks* chain, bool peak_power_curve) {
  const double dt = loads.dt_s;
  const unsigned peak = emla::kCurrentLimit | emla::kVoltageLimit | emla::kSpeedLimit;
  ActuatorSizing s;
  s.name = p.name;
  s.payload_kg = m;
  s.required_peak_force_N = value.peak_force_N;
  s.required_rms_force_N = value.rms_force_N;
  s.required_peak_speed_m_s = value.peak_speed_m_s;
  s.required_peak_power_W = value.peak_power_W;
  s.available_speed_m_s = p.motor.max_speed_rad_s / p.motorPerLoad_rad_m();
  const double v_env = emla::maxLoadSpeed_m_s(p);  // the envelope's last speed, inside

  // The load side: forces, speeds and the heat budget, sample by sample.
  const std::vector<double>&f0 = loads.f0_N[a], &f1 = loads.f1_N_kg[a], &v = loads.speed_m_s[a];
  const std::size_t n = f0.size();
  // One pass, kLanes samples per step: the peak force and speed (their first samples), the RMS
  // speed, the heat sum and the first sample too fast.
  LanePeak force_peak, speed_peak;
  Lanes sum_v2_lanes = 0.0, heat_lanes = 0.0;
  const Lanes mass(m);
  for (std::size_t k0 = 0; k0 < n; k0 += kLanes) {
    const LaneBlock b(k0, n);
    const Lanes fs = lanesAt(f0, k0) + mass * lanesAt(f1, k0), vk = lanesAt(v, k0);
    force_peak.add(abs(fs), b, kInfinity, 0);
    speed_peak.add(abs(vk), b, s.available_speed_m_s, kBoundTolerance);  // beyondBound
    sum_v2_lanes += select(b.valid, vk * vk, Lanes(0.0));
    heat_lanes += select(b.valid, fs * fs, Lanes(0.0));
  }
  std::size_t k_force = 0, k_speed = 0;
  if (n) {
    force_peak.value(k_force);
    speed_peak.value(k_speed);
  }
  const std::int64_t too_fast = speed_peak.firstBeyond();
  const std::size_t k_too_fast = too_fast == kNoSample ? n : static_cast<std::size_t>(too_fast);
  const double sum_v2 = sumOf(sum_v2_lanes), heat_total = sumOf(heat_lanes);
  s.rms_speed_m_s = n ? std::sqrt(sum_v2 / static_cast<double>(n)) : 0.0;
  const double f_at = f0.empty() ? 0.0 : f0[k_force] + m * f1[k_force];
  const double v_at = v.empty() ? 0.0 : v[k_force];
  const emla::Quadrant q = f_at * v_at >= 0 ? emla::Quadrant::Motoring : emla::Quadrant::Generating;
  s.available_peak_force_N =
      std::abs(emla::envelopeForce_N(p, q, std::min(std::abs(v_at), v_env), peak, o));
  const double cont =
      emla::envelopeForce_N(p, emla::Quadrant::Motoring, std::min(s.rms_speed_m_s, v_env),
                            peak | emla::kOutsideContinuous, o);
  s.available_continuous_force_N = std::isfinite(cont) ? cont : 0.0;
  if (!peak_power_curve) s.available_peak_power_W = kNaN;
  for (int i = 1; i <= 40 && peak_power_curve; ++i) {  // the peak envelope's largest power
    const double vi = v_env * i / 40.0;
    const double f = emla::envelopeForce_N(p, emla::Quadrant::Motoring, vi, peak, o);
    if (std::isfinite(f)) s.available_peak_power_W = std::max(s.available_peak_power_W, f * vi);
  }

  LimitCheck& thermal = s.check(Limit::Thermal);
  thermal.required = s.required_rms_force_N;
  thermal.available = s.available_continuous_force_N;
  thermal.required_t_s = n ? static_cast<double>(n - 1) * dt : 0.0;
  thermal.first_failure_t_s = kNaN;
  const double budget = static_cast<double>(n) * thermal.available * thermal.available;
  double heat = 0;  // the running sum only where its total is beyond the budget (it grows)
  const bool overheats = beyondBound(heat_total, budget);
  for (std::size_t k = 0; overheats && k < n && !std::isfinite(thermal.first_failure_t_s); ++k) {
    const double f = f0[k] + m * f1[k];
    heat += f * f;
    if (beyondBound(heat, budget)) thermal.first_failure_t_s = static_cast<double>(k) * dt;
  }
  // The running sum adds in another order than the total: within rounding of the bound, the end.
  if (overheats && !std::isfinite(thermal.first_failure_t_s))
    thermal.first_failure_t_s = static_cast<double>(n - 1) * dt;
  LimitCheck& speed = s.check(Limit::Speed);
  speed.required = n ? std::abs(v[k_speed]) : 0.0;
  speed.available = s.available_speed_m_s;
  speed.required_t_s = static_cast<double>(k_speed) * dt;
  speed.first_failure_t_s = k_too_fast < n ? static_cast<double>(k_too_fast) * dt : kNaN;

  // The chain at the payload: peak phase current and voltage, and when they first exceed.
  ChainPeaks peaks(p);
  if (!chain) {
    ActuatorStream<double> run(p, loads, a, m, o);
    while (run.next()) peaks.add(run.emla(), static_cast<double>(run.sample()) * dt);
    chain = &peaks;
  }
  s.check(Limit::PeakForce) = chain->current;
  s.check(Limit::Voltage) = chain->voltage;
  double highest = -1;
  for (const Limit l : kLimits) {
    LimitCheck& c = s.check(l);
    judge(c);
    // No capacity at all (NaN utilisation) binds before any finite one.
    const double u = std::isfinite(c.utilisation_percent) ? c.utilisation_percent : kInfinity;
    if (u > highest) highest = u, s.binding = l;
  }

  if (limit <= 0) return s;
  s.max_payload_peak_kg = maxPayload_kg(p, loads, a, limit, o, s.max_payload_peak_bounded);
  s.max_payload_thermal_kg = maxPayloadThermal_kg(loads, a, s.available_continuous_force_N, limit,
                                                  s.max_payload_thermal_bounded);
  const bool thermal_first = s.max_payload_thermal_kg < s.max_payload_peak_kg;
  s.max_payload_criterion = thermal_first ? Limit::Thermal : Limit::PeakForce;
  s.max_payload_kg = thermal_first ? s.max_payload_thermal_kg : s.max_payload_peak_kg;
  s.max_payload_bounded =
      thermal_first ? s.max_payload_thermal_bounded : s.max_payload_peak_bounded;
  return s;
}

std::vector<ActuatorSizing> actuatorSizing(const std::vector<emla::EmlaParams>& emlas,
                                           const AffineLoads& loads, const SweepResult& sweep,
                                           const emla::EvaluationOptions& o, double limit) {
  std::vector<ActuatorSizing> out;
  if (sweep.points.empty()) return out;
  const PayloadPoint& last = sweep.points.back();
  for (std::size_t a = 0; a < emlas.size(); ++a)
    out.push_back(
        sizeActuator(emlas[a], loads, a, last.payload_kg, last.actuators[a].value, o, limit));
  return out;
}

}  // namespace hdmm::study
