#pragma once
// One EMLA from the rod back to the DC bus (design: data flow is the architecture):
//   load (f, v) -> series spring -> screw -> gearbox -> planetary -> PMSM -> inverter -> DC bus
// The series stiffness c_eq (params.hpp) deflects by f / c_eq, so the nut moves at
// v + fdot / c_eq and the motor turns at N_p N_g alpha that speed. Power is positive from the
// battery towards the load; at every sample
//   P_dc = f v + sum of losses + d/dt (kinetic + magnetic + elastic energy).
#include <vector>

#include "hdmm/emla/inverter.hpp"
#include "hdmm/emla/pmsm.hpp"
#include "hdmm/emla/stages.hpp"

namespace hdmm::emla {

// Samples outside the operating envelope, with the reason.
enum EnvelopeFlag : unsigned {
  kCurrentLimit = 1u << 0,       // |i| above the peak current
  kVoltageLimit = 1u << 1,       // |v| above V_dc / sqrt(3) even with full field weakening
  kSpeedLimit = 1u << 2,         // motor speed above its maximum
  kOutsideContinuous = 1u << 3,  // |i| above the rated (continuous) current
  kSelfLocking = 1u << 4,        // the load pulls against a self-locking screw
};

template <class S>
struct LoadPoint {
  S force_N = S(0), speed_m_s = S(0), accel_m_s2 = S(0);
  S force_rate_N_s = S(0), force_accel_N_s2 = S(0);  // fdot, fddot (elastic deflection)
};

struct EvaluationOptions {
  bool regeneration_to_battery = true;  // false: a brake resistor dissipates regeneration
};

template <class S>
struct EmlaSample {
  S load_power_W = S(0);
  S nut_speed_m_s = S(0);
  S motor_speed_rad_s = S(0), motor_accel_rad_s2 = S(0);
  S motor_torque_N_m = S(0);  // electromagnetic
  S i_d_A = S(0), i_q_A = S(0), v_d_V = S(0), v_q_V = S(0);
  S current_A = S(0), voltage_V = S(0);  // peak phase magnitudes
  S line_voltage_rms_V = S(0), line_current_rms_A = S(0), power_factor = S(1);
  S terminal_power_W = S(0), dc_power_W = S(0), battery_power_W = S(0), brake_power_W = S(0);
  // Losses, W (each >= 0).
  S screw_loss_W = S(0), gearbox_loss_W = S(0), planetary_loss_W = S(0);
  S motor_friction_loss_W = S(0), iron_loss_W = S(0), copper_loss_W = S(0);
  S inverter_conduction_loss_W = S(0), inverter_switching_loss_W = S(0);
  // Rates of stored energy, W.
  S kinetic_rate_W = S(0), magnetic_rate_W = S(0), elastic_rate_W = S(0);
  RegimeOf<S> regime = regimeWhere<S>(MaskOf<S>{});
  FlagsOf<S> flags{};

  S totalLoss_W() const {
    return screw_loss_W + gearbox_loss_W + planetary_loss_W + motor_friction_loss_W + iron_loss_W +
           copper_loss_W + inverter_conduction_loss_W + inverter_switching_loss_W;
  }
  S storedRate_W() const { return kinetic_rate_W + magnetic_rate_W + elastic_rate_W; }
};

// Constants of the hot loop, derived once from the parameters (the series compliance and the
// voltage limit would otherwise cost divisions and a square root per sample).
struct DrivetrainConstants {
  explicit DrivetrainConstants(const EmlaParams& p);
  double compliance_m_N;   // 1 / c_eq
  double voltage_limit_V;  // V_dc / sqrt(3)
  TransmissionFactors screw, gearbox, planetary;
  InverterCoefficients inverter;
};

// Mechanical chain and current references of one sample (no di/dt yet), written into s in
// place (an EmlaSample of the payload lanes is kilobytes: no temporary in the hot loop).
template <class S>
void mechanicalSide(const EmlaParams& p, const DrivetrainConstants& constants,
                    const LoadPoint<S>& load, EmlaSample<S>& s);
template <class S>
EmlaSample<S> mechanicalSide(const EmlaParams& p, const DrivetrainConstants& constants,
                             const LoadPoint<S>& load) {
  EmlaSample<S> s;
  mechanicalSide(p, constants, load, s);
  return s;
}
template <class S>
EmlaSample<S> mechanicalSide(const EmlaParams& p, const LoadPoint<S>& load) {
  return mechanicalSide(p, DrivetrainConstants(p), load);
}
// Voltages, electrical powers and losses, given the current derivatives.
template <class S>
void electricalSide(const EmlaParams& p, const DrivetrainConstants& constants,
                    const EvaluationOptions& o, const S& did_dt, const S& diq_dt, EmlaSample<S>& s);
template <class S>
void electricalSide(const EmlaParams& p, const EvaluationOptions& o, const S& did_dt,
                    const S& diq_dt, EmlaSample<S>& s) {
  electricalSide(p, DrivetrainConstants(p), o, did_dt, diq_dt, s);
}

// Steady state (a = 0, fdot = 0, di/dt = 0): the operating point of the efficiency map.
template <class S>
EmlaSample<S> steadyState(const EmlaParams& p, const S& force_N, const S& speed_m_s,
                          const EvaluationOptions& o = {});

// Derivative of a series sampled at a uniform step dt: central differences inside, one-sided
// at the ends. The streaming evaluators use the same two formulas sample by sample; they take
// the reciprocal 1/dt, derived once.
template <class S>
S centralRate(const S& before, const S& after, double inv_dt_1_s) {
  return (after - before) * (0.5 * inv_dt_1_s);
}
template <class S>
S oneSidedRate(const S& first, const S& second, double inv_dt_1_s) {
  return (second - first) * inv_dt_1_s;
}
// In place: d takes the size of x (no allocation when it has it already).
template <class S>
void sampledRate(const std::vector<S>& x, double dt, std::vector<S>& d) {
  const std::size_t n = x.size();
  const double inv_dt = 1.0 / dt;
  if (n < 2) {
    d.assign(n, S(0));
    return;
  }
  d.resize(n);  // every entry is written below: no pass of zeros first
  for (std::size_t k = 1; k + 1 < n; ++k) d[k] = centralRate(x[k - 1], x[k + 1], inv_dt);
  d[0] = oneSidedRate(x[0], x[1], inv_dt);
  d[n - 1] = oneSidedRate(x[n - 2], x[n - 1], inv_dt);
}
template <class S>
std::vector<S> sampledRate(const std::vector<S>& x, double dt) {
  std::vector<S> d;
  sampledRate(x, dt, d);
  return d;
}

// A sampled duty cycle at a uniform step: fdot, fddot and di/dt by sampledRate.
template <class S>
std::vector<EmlaSample<S>> evaluateSeries(const EmlaParams& p, const EvaluationOptions& o,
                                          double dt_s, const std::vector<S>& force_N,
                                          const std::vector<S>& speed_m_s,
                                          const std::vector<S>& accel_m_s2);

}  // namespace hdmm::emla

#include "hdmm/emla/drivetrain.hxx"
