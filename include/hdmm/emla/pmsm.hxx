// Definitions of the templates declared in pmsm.hpp (included from it), in the header so
// that the hot loops inline them. The double-only root finders are in pmsm.cpp.
#pragma once

#include <algorithm>
#include <cmath>

namespace hdmm::emla {
namespace detail {

inline double deltaL(const MotorParams& m) { return m.d_inductance_H - m.q_inductance_H; }
inline bool salient(const MotorParams& m) {
  return std::abs(deltaL(m)) > 1e-9 * std::max(m.d_inductance_H, m.q_inductance_H);
}
// MTPA currents for a torque (Newton from the i_q guess); salient machines only.
void mtpaCurrents(const MotorParams& m, double torque, double& id, double& iq);
// Field weakening from the MTPA point at constant torque; true when |v| > V_max even at
// i_d = -I_peak (then i_d = -I_peak).
bool weakenField(const MotorParams& m, double torque, double w_e, double v2max, double& id,
                 double& iq);

inline double steadyVoltage2(const MotorParams& m, double id, double iq, double we) {
  double vd, vq;
  steadyVoltage(m, id, iq, we, vd, vq);
  return vd * vd + vq * vq;
}

}  // namespace detail

template <class S>
S pmsmTorque(const MotorParams& m, const S& i_d, const S& i_q) {
  return 1.5 * m.pole_pairs * i_q * (m.pm_flux_linkage_Wb + detail::deltaL(m) * i_d);
}

template <class S>
void steadyVoltage(const MotorParams& m, const S& i_d, const S& i_q, const S& w_e, S& v_d, S& v_q) {
  v_d = m.stator_resistance_ohm * i_d - w_e * m.q_inductance_H * i_q;
  v_q = m.stator_resistance_ohm * i_q + w_e * (m.d_inductance_H * i_d + m.pm_flux_linkage_Wb);
}

template <class S>
DqCurrents<S> currentReference(const MotorParams& m, const S& torque, const S& w_m, double v_max) {
  const double tau = value(torque), we = m.pole_pairs * value(w_m);
  const double kt = 1.5 * m.pole_pairs;
  const double dL = detail::deltaL(m), psi = m.pm_flux_linkage_Wb;
  const bool salient = detail::salient(m);
  DqCurrents<S> out;
  double iq = tau * (1.0 / (kt * psi)), id = 0;
  if (salient) detail::mtpaCurrents(m, tau, id, iq);
  const double v2max = v_max * v_max;
  if (detail::steadyVoltage2(m, id, iq, we) > v2max) {
    out.regime = CurrentRegime::FieldWeakening;
    out.voltage_limited = detail::weakenField(m, tau, we, v2max, id, iq);
  }
  // One Newton step in S on G(i_d, i_q) = 0 carries the derivatives of the root:
  //   G1 = tau(i_d, i_q) - torque,   G2 = MTPA condition, i_d, |v|^2 - V_max^2 or i_d + I_peak.
  const S Id(id), Iq(iq), We = w_m * double(m.pole_pairs);
  const S g1 = pmsmTorque<S>(m, Id, Iq) - torque;
  S g2;
  double j21, j22;
  const double j11 = kt * iq * dL, j12 = kt * (psi + dL * id);
  if (out.regime == CurrentRegime::Mtpa) {
    if (salient) {
      g2 = psi * Id + dL * (Id * Id - Iq * Iq);
      j21 = psi + 2 * dL * id;
      j22 = -2 * dL * iq;
    } else {
      g2 = Id;
      j21 = 1;
      j22 = 0;
    }
  } else if (!out.voltage_limited) {
    S vd, vq;
    steadyVoltage<S>(m, Id, Iq, We, vd, vq);
    g2 = vd * vd + vq * vq - v2max;
    const double R = m.stator_resistance_ohm, vdv = value(vd), vqv = value(vq);
    j21 = 2 * vdv * R + 2 * vqv * we * m.d_inductance_H;
    j22 = -2 * vdv * we * m.q_inductance_H + 2 * vqv * R;
  } else {
    g2 = Id + m.peak_current_A;
    j21 = 1;
    j22 = 0;
  }
  const double det = j11 * j22 - j12 * j21;
  const double inv_det = 1.0 / det;
  out.i_d = Id - (j22 * g1 - j12 * g2) * inv_det;
  out.i_q = Iq - (-j21 * g1 + j11 * g2) * inv_det;
  return out;
}

}  // namespace hdmm::emla
