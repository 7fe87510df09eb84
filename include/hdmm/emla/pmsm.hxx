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

template <class R>
R steadyVoltage2(const MotorParams& m, const R& id, const R& iq, const R& we) {
  R vd, vq;
  steadyVoltage(m, id, iq, we, vd, vq);
  return vd * vd + vq * vq;
}

// The roots of one sample in double: MTPA (salient machines), then field weakening where the
// steady-state |v| would exceed V_max.
inline void referenceRoots(const MotorParams& m, double tau, double we, double v2max, double& id,
                           double& iq, bool& weakening, bool& limited) {
  id = 0;
  iq = tau * (1.0 / (1.5 * m.pole_pairs * m.pm_flux_linkage_Wb));
  if (salient(m)) mtpaCurrents(m, tau, id, iq);
  weakening = steadyVoltage2(m, id, iq, we) > v2max;
  limited = weakening && weakenField(m, tau, we, v2max, id, iq);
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
  using R = RealOf<S>;
  const R tau = value(torque), we = m.pole_pairs * value(w_m);
  const double kt = 1.5 * m.pole_pairs;
  const double dL = detail::deltaL(m), psi = m.pm_flux_linkage_Wb;
  const bool salient = detail::salient(m);
  const double v2max = v_max * v_max;
  DqCurrents<S> out;
  R iq, id;
  MaskOf<S> weakening, limited;
  if constexpr (kIsLanes<S>) {
    // Non-salient and below the voltage limit in closed form in all lanes; the iterative
    // roots lane by lane only where a lane needs them.
    iq = tau * (1.0 / (kt * psi));
    id = 0.0;
    weakening = detail::steadyVoltage2(m, id, iq, we) > v2max;
    if (salient || anyOf(weakening)) {
      for (int l = 0; l < kLanes; ++l) {
        double idl, iql;
        bool wl, ll;
        detail::referenceRoots(m, tau[l], we[l], v2max, idl, iql, wl, ll);
        id.set(l, idl);
        iq.set(l, iql);
        weakening.set(l, wl);
        limited.set(l, ll);
      }
    }
  } else {
    detail::referenceRoots(m, tau, we, v2max, id, iq, weakening, limited);
  }
  out.regime = regimeWhere<S>(weakening);
  out.voltage_limited = limited;
  // One Newton step in S on G(i_d, i_q) = 0 carries the derivatives of the root:
  //   G1 = tau(i_d, i_q) - torque,   G2 = MTPA condition, i_d, |v|^2 - V_max^2 or i_d + I_peak.
  const S Id(id), Iq(iq), We = w_m * double(m.pole_pairs);
  const S g1 = pmsmTorque<S>(m, Id, Iq) - torque;
  const R j11 = kt * iq * dL, j12 = kt * (psi + dL * id);
  S g2 = salient ? S(psi * Id + dL * (Id * Id - Iq * Iq)) : Id;
  R j21 = salient ? R(psi + 2 * dL * id) : R(1.0);
  R j22 = salient ? R(-2 * dL * iq) : R(0.0);
  if (anyOf(weakening)) {
    S vd, vq;
    steadyVoltage<S>(m, Id, Iq, We, vd, vq);
    const double Rs = m.stator_resistance_ohm;
    const R vdv = value(vd), vqv = value(vq);
    const MaskOf<S> on_limit = weakening && !limited;
    g2 = select(on_limit, S(vd * vd + vq * vq - v2max), g2);
    j21 = select(on_limit, R(2 * vdv * Rs + 2 * vqv * we * m.d_inductance_H), j21);
    j22 = select(on_limit, R(-2 * vdv * we * m.q_inductance_H + 2 * vqv * Rs), j22);
    g2 = select(limited, S(Id + m.peak_current_A), g2);
    j21 = select(limited, R(1.0), j21);
    j22 = select(limited, R(0.0), j22);
  }
  const R det = j11 * j22 - j12 * j21;
  const R inv_det = 1.0 / det;
  out.i_d = Id - (j22 * g1 - j12 * g2) * inv_det;
  out.i_q = Iq - (-j21 * g1 + j11 * g2) * inv_det;
  return out;
}

}  // namespace hdmm::emla
