#pragma once
// What the designer decides with: per actuator, required against available capability and
// the largest payload it carries on this duty cycle; per machine, the battery for a shift.
//   capacity = (n_cycles E_cycle + P_aux T_shift) / (eta_battery eta_converter DoD)
// and its marginal change per kg of payload from the exact sensitivity dE_cycle/dm.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hdmm/study/sweep.hpp"

namespace hdmm::study {

struct BatteryOptions {
  double cycles_per_shift = 100;
  double shift_duration_s = 8 * 3600.0;
  double depth_of_discharge = 0.8;
  double battery_efficiency = 0.95;
  double converter_efficiency = 0.97;
  double auxiliary_power_W = 0;
};

// The four limits of a sizing row, each as required against available at the largest payload
// of the grid (docs/method.md, "Sizing"):
//   peak force: the peak phase current |i| of the EMLA chain against I_peak (the current is
//               what bounds the force the chain delivers, its inertia and di/dt included);
//   thermal:    the RMS load force over the cycle against the continuous envelope's force at
//               the cycle's RMS load speed (steady state, motoring), as servo sizing compares
//               RMS torque with continuous torque;
//   speed:      the peak load speed against the speed of the motor at w_max;
//   voltage:    the peak phase voltage |v| of the chain against V_dc / sqrt(3) (SVPWM).
enum class Limit { PeakForce, Thermal, Speed, Voltage };
inline constexpr Limit kLimits[] = {Limit::PeakForce, Limit::Thermal, Limit::Speed, Limit::Voltage};
const char* limitName(Limit l);  // "peak force", "thermal", "speed", "voltage"
const char* limitKey(Limit l);   // "peak_force", "thermal", "speed", "voltage"
const char* limitUnit(Limit l);  // SI unit of required and available: "A", "N", "m_s", "V"

struct LimitCheck {
  double required = 0, available = 0;  // in limitUnit()
  double utilisation_percent = 0;      // 100 required / available; NaN when available is 0
  bool pass = true;                    // required <= available (1 + 1e-9)
  double required_t_s = 0;             // time of the required value (thermal: the cycle's end)
  // First time beyond the bound; NaN when it passes. Thermal: when the cycle's heat budget,
  // the integral of F_cont^2 over the cycle, is used up by the integral of F^2.
  double first_failure_t_s = 0;
};

// required beyond available by more than 1e-9 relative (a bound met exactly passes, e.g. the
// voltage in field weakening). Inline: the part checks call it at every sample.
inline constexpr double kBoundTolerance = 1e-9;
inline bool beyondBound(double required, double available) {
  return !(required <= available * (1 + kBoundTolerance));
}
// Fills utilisation (NaN when available is 0) and pass from required and available; a pass
// clears first_failure_t_s.
void judge(LimitCheck& c);

struct ActuatorSizing {
  std::string name;
  double payload_kg = 0;  // of the checks: the largest of the grid
  double required_peak_force_N = 0, available_peak_force_N = 0;       // at the peak-force speed
  double required_rms_force_N = 0, available_continuous_force_N = 0;  // at the RMS speed
  double rms_speed_m_s = 0;
  double required_peak_speed_m_s = 0, available_speed_m_s = 0;
  double required_peak_power_W = 0, available_peak_power_W = 0;  // max v F_peak(v), motoring
  LimitCheck limits[4];                                          // indexed by Limit
  Limit binding = Limit::PeakForce;                              // the highest utilisation
  // Largest payload on this duty cycle by each criterion, and the smaller of the two (the
  // headline). Peak: no sample of the chain outside its peak envelope (current, voltage,
  // speed). Thermal: RMS force within the continuous force at the RMS speed.
  double max_payload_peak_kg = 0, max_payload_thermal_kg = 0, max_payload_kg = 0;
  bool max_payload_peak_bounded = true, max_payload_thermal_bounded = true;
  bool max_payload_bounded = true;                 // false: still inside at the search limit
  Limit max_payload_criterion = Limit::PeakForce;  // PeakForce or Thermal

  const LimitCheck& check(Limit l) const { return limits[static_cast<int>(l)]; }
  LimitCheck& check(Limit l) { return limits[static_cast<int>(l)]; }
  bool pass() const;
};

// The utilisation for people, "%.1f" of the percentage: "-" when undefined, "> 100.0" when
// it fails by less than the last digit shows.
std::string utilisationText(const LimitCheck& c);

// One line on a failing actuator: its binding limit with the value and when, the bound, the
// utilisation and the first time beyond it, then the other failing limits; empty when it
// passes. E.g. "tilt fails speed: 0.9 m/s at t = 3.50 s (beyond the bound from t = 3.14 s),
// available 0.333 m/s (270 %)".
std::string failureLine(const ActuatorSizing& s);

struct BatteryPoint {
  double payload_kg = 0;
  double cycle_energy_J = 0, cycle_energy_per_kg = 0;
  double capacity_Wh = 0, capacity_per_kg_Wh = 0;  // marginal, from the exact derivative
};

// The energy drawn from the cells per shift, (n_cycles E_cycle + P_aux T_shift) / (eta_battery
// eta_converter), in J; the capacity is that over the depth of discharge, in Wh.
double shiftEnergy_J(const BatteryOptions& b, double cycle_energy_J);
double batteryCapacity_Wh(const BatteryOptions& b, double cycle_energy_J);
double batteryCapacityPerKg_Wh(const BatteryOptions& b, double cycle_energy_per_kg);

std::vector<BatteryPoint> batterySizing(const SweepResult& sweep, const BatteryOptions& b);

// Largest payload in [0, limit_kg] with no sample of the actuator outside its peak envelope
// (bisection to 0.01 kg; the envelope use grows with the payload on a given motion).
double maxPayload_kg(const emla::EmlaParams& params, const AffineLoads& loads, std::size_t actuator,
                     double limit_kg, const emla::EvaluationOptions& o, bool& bounded);

// Largest payload in [0, limit_kg] whose RMS force is within bound_N. The force is affine in
// the payload, f_k = f0_k + m f1_k, so over the n samples
//   RMS^2(m) = mean f0^2 + 2 m mean f0 f1 + m^2 mean f1^2,
// a convex quadratic: the answer is its larger root of RMS^2 = bound^2 in closed form (0 when
// RMS(0) > bound; limit_kg, unbounded, when the root lies beyond it).
double maxPayloadThermal_kg(const AffineLoads& loads, std::size_t actuator, double bound_N,
                            double limit_kg, bool& bounded);

// The chain's peak phase current and voltage against the drive's bounds, and when they are
// first exceeded, gathered sample by sample from a stream of the chain.
struct ChainPeaks {
  LimitCheck current, voltage;
  explicit ChainPeaks(const emla::EmlaParams& params) {
    current.available = params.motor.peak_current_A;
    voltage.available = params.voltageLimit_V();
    current.first_failure_t_s = voltage.first_failure_t_s =
        std::numeric_limits<double>::quiet_NaN();
  }
  void add(const emla::EmlaSample<double>& x, double t_s) {
    if (x.current_A > current.required) current.required = x.current_A, current.required_t_s = t_s;
    if (x.voltage_V > voltage.required) voltage.required = x.voltage_V, voltage.required_t_s = t_s;
    if (!std::isfinite(current.first_failure_t_s) && beyondBound(x.current_A, current.available))
      current.first_failure_t_s = t_s;
    if (!std::isfinite(voltage.first_failure_t_s) && beyondBound(x.voltage_V, voltage.available))
      voltage.first_failure_t_s = t_s;
  }
};

// The sizing row of actuator a at payload m, whose cycle's metrics are `value`; the largest
// payloads are searched up to limit_kg (not at all when limit_kg <= 0: they stay 0). `chain`:
// the peaks of a stream of this chain at m that the caller ran already; null: streamed here.
// peak_power_curve false: available_peak_power_W (40 envelope points, reported only) is NaN.
ActuatorSizing sizeActuator(const emla::EmlaParams& params, const AffineLoads& loads,
                            std::size_t actuator, double payload_kg, const Scalars& value,
                            const emla::EvaluationOptions& o, double payload_search_limit_kg,
                            const ChainPeaks* chain = nullptr, bool peak_power_curve = true);

std::vector<ActuatorSizing> actuatorSizing(const std::vector<emla::EmlaParams>& emlas,
                                           const AffineLoads& loads, const SweepResult& sweep,
                                           const emla::EvaluationOptions& o,
                                           double payload_search_limit_kg);

}  // namespace hdmm::study
