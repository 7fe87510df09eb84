// Definitions of the templates declared in stages.hpp (included from it), in
// the header so that the hot loops inline the whole chain.
#pragma once

#include <cmath>
#include <numbers>

namespace hdmm::emla {
namespace detail {

// Torque at the input of an ideal ratio that transmits tau_out at omega_out, with the
// direction-dependent efficiency. Holding (no motion) takes the smaller, back-driving torque.
// Branch-free (every case, then select), so that it runs on payload lanes too.
template <class S>
S transmittedTorque(const TransmissionFactors& t, const S& tau_out, const S& omega_out,
                    MaskOf<S>& backdriven, MaskOf<S>& self_locked) {
  const RealOf<S> p = value(tau_out) * value(omega_out);
  const MaskOf<S> holding = p == 0.0;
  backdriven = p < 0.0 || (holding && value(tau_out) != 0.0);
  self_locked = MaskOf<S>{};
  if (t.self_locking) self_locked = p < 0.0;
  const S forward = tau_out * t.forward, held = tau_out * t.held, back = tau_out * t.back;
  return select(backdriven, select(holding, held, back), forward);
}

}  // namespace detail

template <class S>
StageFlow<S> gearStage(const GearParams& g, const TransmissionFactors& t, const Shaft<S>& out) {
  StageFlow<S> f;
  f.in.speed = out.speed * g.ratio;
  f.in.accel = out.accel * g.ratio;
  const S tau_tr = detail::transmittedTorque(t, out.torque, out.speed, f.backdriven, f.self_locked);
  f.in.torque = tau_tr + g.inertia_kg_m2 * f.in.accel + g.viscous_N_m_s_rad * f.in.speed;
  f.power_out = out.torque * out.speed;
  f.power_in = f.in.torque * f.in.speed;
  f.transmission_loss = tau_tr * f.in.speed - f.power_out;
  f.viscous_loss = g.viscous_N_m_s_rad * f.in.speed * f.in.speed;
  f.kinetic_rate = g.inertia_kg_m2 * f.in.speed * f.in.accel;
  return f;
}

template <class S>
StageFlow<S> screwStage(const ScrewParams& s, const TransmissionFactors& t, const Shaft<S>& out) {
  StageFlow<S> f;
  const double alpha = t.ratio;
  // Nut force: the load's plus the nut's own inertia and linear viscous friction.
  const S nut_force = out.torque + s.translating_mass_kg * out.accel + s.viscous_N_s_m * out.speed;
  f.in.speed = out.speed * alpha;
  f.in.accel = out.accel * alpha;
  const S tau_tr = detail::transmittedTorque(t, nut_force, out.speed, f.backdriven, f.self_locked);
  f.in.torque = tau_tr + s.inertia_kg_m2 * f.in.accel;
  f.power_out = out.torque * out.speed;
  f.power_in = f.in.torque * f.in.speed;
  f.transmission_loss = tau_tr * f.in.speed - nut_force * out.speed;
  f.viscous_loss = s.viscous_N_s_m * out.speed * out.speed;
  f.kinetic_rate =
      s.translating_mass_kg * out.speed * out.accel + s.inertia_kg_m2 * f.in.speed * f.in.accel;
  return f;
}

}  // namespace hdmm::emla
