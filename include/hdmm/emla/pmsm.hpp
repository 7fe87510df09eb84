#pragma once
// PMSM in the rotor dq frame, amplitude-invariant Park transform (peak phase quantities); the
// paper's equation (dq0voltage):
//   v_d = R i_d + L_d di_d/dt - w_e L_q i_q
//   v_q = R i_q + L_q di_q/dt + w_e (L_d i_d + Psi)
//   tau = 3/2 n_p (Psi i_q + (L_d - L_q) i_d i_q),      w_e = n_p w_m
// Current references: i_d = 0 when L_d = L_q; MTPA otherwise,
//   Psi i_d + (L_d - L_q)(i_d^2 - i_q^2) = 0   (d tau / d current angle = 0 at fixed |i|);
// field weakening once the steady-state |v| would exceed V_max = V_dc / sqrt(3) (SVPWM):
// i_d is lowered, at the same torque, until |v| = V_max.
// Roots are found in double; for dual numbers one Newton step on the same equations carries
// the exact derivatives (implicit function theorem).
#include "hdmm/emla/params.hpp"
#include "hdmm/scalar/lanes.hpp"
#include "hdmm/spatial/types.hpp"

namespace hdmm::emla {

enum class CurrentRegime { Mtpa, FieldWeakening };
// The regime per sample; per lane (the enum's values) for the payload lanes.
template <class S>
using RegimeOf = std::conditional_t<kIsLanes<S>, LaneInts, CurrentRegime>;
template <class S>
RegimeOf<S> regimeWhere(const MaskOf<S>& field_weakening) {
  if constexpr (kIsLanes<S>)
    return select(field_weakening, LaneInts(static_cast<int>(CurrentRegime::FieldWeakening)),
                  LaneInts(static_cast<int>(CurrentRegime::Mtpa)));
  else
    return field_weakening ? CurrentRegime::FieldWeakening : CurrentRegime::Mtpa;
}

template <class S>
struct DqCurrents {
  S i_d = S(0), i_q = S(0);
  RegimeOf<S> regime = regimeWhere<S>(MaskOf<S>{});
  MaskOf<S> voltage_limited{};  // |v| > V_max even at the largest allowed field weakening
};

template <class S>
S pmsmTorque(const MotorParams& m, const S& i_d, const S& i_q);

// Steady-state voltages (di/dt = 0) at electrical speed w_e.
template <class S>
void steadyVoltage(const MotorParams& m, const S& i_d, const S& i_q, const S& w_e, S& v_d, S& v_q);

// Currents that produce `torque` at mechanical speed w_m within the voltage limit v_max.
template <class S>
DqCurrents<S> currentReference(const MotorParams& m, const S& torque, const S& w_m, double v_max);

// MTPA current angle (from the q axis towards negative d) for a current magnitude |i|, in
// closed form: i_d = (Psi - sqrt(Psi^2 + 8 (L_q - L_d)^2 |i|^2)) / (4 (L_q - L_d)).
double mtpaDirectCurrent(const MotorParams& m, double current_magnitude_A);

// Highest mechanical speed at zero torque with full field weakening (|i| = I_peak on -d):
//   w_e = sqrt(V^2 - (R I)^2) / (Psi - L_d I), infinite when L_d I >= Psi.
double noLoadSpeedLimit_rad_s(const MotorParams& m, double v_max);

}  // namespace hdmm::emla

#include "hdmm/emla/pmsm.hxx"
