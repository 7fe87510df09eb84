#pragma once
// The mechanical stages of the drivetrain, each a pure function of its operating point. Given
// the output side (speed, acceleration, torque or force) a stage returns its input side and
// its own power balance:
//   P_in = P_out + loss + dE_kin/dt,   loss >= 0.
// Forward power flow (P_out > 0: the motor drives the load) transmits through 1/eta_f,
// backward (the load back-drives the motor) through eta_b:
//   forward:  tau_in N = tau_out / eta_f        backward: tau_in N = tau_out eta_b.
// A self-locking screw (eta_b <= 0) cannot be back-driven: the motor must drive the motion
// even when the load pulls, and the sample is flagged.
#include "hdmm/emla/params.hpp"
#include "hdmm/scalar/lanes.hpp"
#include "hdmm/spatial/types.hpp"

namespace hdmm::emla {

template <class S>
struct Shaft {
  S speed = S(0), accel = S(0), torque = S(0);  // rad/s, rad/s^2, N m (or m/s, m/s^2, N)
};

template <class S>
struct StageFlow {
  Shaft<S> in;
  S power_in = S(0), power_out = S(0);
  S transmission_loss = S(0), viscous_loss = S(0), kinetic_rate = S(0);
  MaskOf<S> backdriven{}, self_locked{};
  S loss() const { return transmission_loss + viscous_loss; }
};

// The torque factors of an ideal ratio N with its efficiencies, derived once (no division per
// sample): tau_in = tau_out x forward (motoring), x back (back-driven), x held (holding).
struct TransmissionFactors {
  TransmissionFactors(double ratio, double efficiency_forward, double efficiency_backward);
  explicit TransmissionFactors(const GearParams& g);
  explicit TransmissionFactors(const ScrewParams& s);  // ratio alpha = 2 pi / lead
  double ratio, forward, back, held;
  bool self_locking;  // eta_b <= 0: the load cannot back-drive the stage
};

// Rotary gear stage: out is the slower shaft.
template <class S>
StageFlow<S> gearStage(const GearParams& p, const TransmissionFactors& t, const Shaft<S>& out);
template <class S>
StageFlow<S> gearStage(const GearParams& p, const Shaft<S>& out) {
  return gearStage(p, TransmissionFactors(p), out);
}

// Screw: out is the nut's linear motion (m/s) and force (N) towards the load, in is the
// screw shaft. The translating mass and linear viscous friction act on the nut.
template <class S>
StageFlow<S> screwStage(const ScrewParams& p, const TransmissionFactors& t, const Shaft<S>& out);
template <class S>
StageFlow<S> screwStage(const ScrewParams& p, const Shaft<S>& out) {
  return screwStage(p, TransmissionFactors(p), out);
}

}  // namespace hdmm::emla

#include "hdmm/emla/stages.hxx"
