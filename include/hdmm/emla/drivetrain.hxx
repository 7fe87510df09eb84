// Definitions of the templates declared in drivetrain.hpp (included from it), in the header
// so that the streaming evaluators inline the whole chain.
#pragma once

#include <cmath>

namespace hdmm::emla {
namespace detail {

// sqrt(a^2 + b^2) whose derivative stays finite at zero.
template <class S>
S magnitude(const S& a, const S& b) {
  using std::sqrt;
  const S n2 = a * a + b * b;
  return select(value(n2) > 0.0, S(sqrt(n2)), S(0));
}

template <class S>
S sign(const S& x) {
  return select(value(x) > 0.0, S(1), select(value(x) < 0.0, S(-1), S(0)));
}

}  // namespace detail

template <class S>
void mechanicalSide(const EmlaParams& p, const DrivetrainConstants& k, const LoadPoint<S>& load,
                    EmlaSample<S>& s) {
  s.flags = FlagsOf<S>{};
  const double c = k.compliance_m_N;
  // Series spring: the nut leads the rod by f / c_eq.
  Shaft<S> nut{load.speed_m_s + load.force_rate_N_s * c,
               load.accel_m_s2 + load.force_accel_N_s2 * c, load.force_N};
  s.load_power_W = load.force_N * load.speed_m_s;
  s.elastic_rate_W = load.force_N * load.force_rate_N_s * c;
  s.nut_speed_m_s = nut.speed;
  const StageFlow<S> screw = screwStage(p.screw, k.screw, nut);
  const StageFlow<S> gearbox = gearStage(p.gearbox, k.gearbox, screw.in);
  const StageFlow<S> planetary = gearStage(p.planetary, k.planetary, gearbox.in);
  const MotorParams& m = p.motor;
  const S w = planetary.in.speed, wdot = planetary.in.accel;
  s.motor_speed_rad_s = w;
  s.motor_accel_rad_s2 = wdot;
  // Iron loss c_h |w_e| + c_e w_e^2 as a drag torque on the rotor, P_fe / w (no division:
  // c_h n_p sign(w) + c_e n_p^2 w, zero at standstill).
  const double pp = m.pole_pairs;
  const S sgn = detail::sign(w);
  const S abs_we = pp * w * sgn;
  s.iron_loss_W = m.hysteresis_W_s_rad * abs_we + m.eddy_W_s2_rad2 * abs_we * abs_we;
  const S tau_iron = (m.hysteresis_W_s_rad * pp) * sgn + (m.eddy_W_s2_rad2 * pp * pp) * w;
  s.motor_friction_loss_W = m.viscous_friction_N_m_s_rad * w * w;
  s.motor_torque_N_m = planetary.in.torque + m.rotor_inertia_kg_m2 * wdot +
                       m.viscous_friction_N_m_s_rad * w + tau_iron;
  s.screw_loss_W = screw.loss();
  s.gearbox_loss_W = gearbox.loss();
  s.planetary_loss_W = planetary.loss();
  s.kinetic_rate_W = screw.kinetic_rate + gearbox.kinetic_rate + planetary.kinetic_rate +
                     m.rotor_inertia_kg_m2 * w * wdot;
  setFlag(s.flags, screw.self_locked || gearbox.self_locked || planetary.self_locked, kSelfLocking);
  const DqCurrents<S> i = currentReference(m, s.motor_torque_N_m, w, k.voltage_limit_V);
  s.i_d_A = i.i_d;
  s.i_q_A = i.i_q;
  s.regime = i.regime;
  using std::abs;
  setFlag(s.flags, i.voltage_limited, kVoltageLimit);
  setFlag(s.flags, abs(value(w)) > m.max_speed_rad_s, kSpeedLimit);
}

template <class S>
void electricalSide(const EmlaParams& p, const DrivetrainConstants& k, const EvaluationOptions& o,
                    const S& did, const S& diq, EmlaSample<S>& s) {
  const MotorParams& m = p.motor;
  const S we = s.motor_speed_rad_s * double(m.pole_pairs);
  S vd, vq;
  steadyVoltage(m, s.i_d_A, s.i_q_A, we, vd, vq);
  s.v_d_V = vd + m.d_inductance_H * did;
  s.v_q_V = vq + m.q_inductance_H * diq;
  s.current_A = detail::magnitude(s.i_d_A, s.i_q_A);
  s.voltage_V = detail::magnitude(s.v_d_V, s.v_q_V);
  s.copper_loss_W = 1.5 * m.stator_resistance_ohm * (s.i_d_A * s.i_d_A + s.i_q_A * s.i_q_A);
  s.magnetic_rate_W = 1.5 * (m.d_inductance_H * s.i_d_A * did + m.q_inductance_H * s.i_q_A * diq);
  s.terminal_power_W = 1.5 * (s.v_d_V * s.i_d_A + s.v_q_V * s.i_q_A);
  // Line quantities: V_LL,rms = sqrt(3/2) |v|, I_L,rms = |i| / sqrt(2), and
  // P = sqrt(3) V_LL I_L cos(phi); cos(phi) = 1 where |v| |i| = 0 (then P = 0 too).
  s.line_voltage_rms_V = std::sqrt(1.5) * s.voltage_V;
  s.line_current_rms_A = s.current_A * std::sqrt(0.5);
  const S va = s.voltage_V * s.current_A;
  s.power_factor = select(value(va) > 0.0, S(s.terminal_power_W / (1.5 * va)), S(1));
  const InverterLoss<S> inv = inverterLoss(k.inverter, s.current_A);
  s.inverter_conduction_loss_W = inv.conduction;
  s.inverter_switching_loss_W = inv.switching;
  s.dc_power_W = s.terminal_power_W + inv.total();
  // Regeneration into a brake resistor where it does not go to the battery.
  MaskOf<S> braking{};
  if (!o.regeneration_to_battery) braking = value(s.dc_power_W) < 0.0;
  s.battery_power_W = select(braking, S(0), s.dc_power_W);
  s.brake_power_W = select(braking, S(-s.dc_power_W), S(0));
  setFlag(s.flags, value(s.current_A) > m.peak_current_A * (1 + 1e-9), kCurrentLimit);
  setFlag(s.flags, value(s.current_A) > m.rated_current_A * (1 + 1e-9), kOutsideContinuous);
}

template <class S>
EmlaSample<S> steadyState(const EmlaParams& p, const S& force_N, const S& speed_m_s,
                          const EvaluationOptions& o) {
  LoadPoint<S> load;
  load.force_N = force_N;
  load.speed_m_s = speed_m_s;
  EmlaSample<S> s = mechanicalSide(p, load);
  electricalSide(p, o, S(0), S(0), s);
  return s;
}

template <class S>
std::vector<EmlaSample<S>> evaluateSeries(const EmlaParams& p, const EvaluationOptions& o,
                                          double dt, const std::vector<S>& force,
                                          const std::vector<S>& speed,
                                          const std::vector<S>& accel) {
  const std::size_t n = force.size();
  const std::vector<S> fdot = sampledRate(force, dt), fddot = sampledRate(fdot, dt);
  std::vector<EmlaSample<S>> out;
  out.reserve(n);
  std::vector<S> id(n), iq(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back(mechanicalSide(p, LoadPoint<S>{force[k], speed[k], accel[k], fdot[k], fddot[k]}));
    id[k] = out[k].i_d_A;
    iq[k] = out[k].i_q_A;
  }
  const std::vector<S> did = sampledRate(id, dt), diq = sampledRate(iq, dt);
  for (std::size_t k = 0; k < n; ++k) electricalSide(p, o, did[k], diq[k], out[k]);
  return out;
}

}  // namespace hdmm::emla
