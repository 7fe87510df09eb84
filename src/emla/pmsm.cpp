#include "hdmm/emla/pmsm.hpp"

#include <cmath>
#include <limits>

namespace hdmm::emla::detail {
namespace {

// MTPA i_d for a given i_q, written without cancellation:
//   i_d = (-Psi + sqrt(Psi^2 + 4 dL^2 i_q^2)) / (2 dL) = 2 dL i_q^2 / (Psi + sqrt(...)).
double mtpaIdForIq(const MotorParams& m, double iq) {
  const double dL = deltaL(m), psi = m.pm_flux_linkage_Wb;
  return 2 * dL * iq * iq / (psi + std::sqrt(psi * psi + 4 * dL * dL * iq * iq));
}

}  // namespace

void mtpaCurrents(const MotorParams& m, double tau, double& id, double& iq) {
  const double kt = 1.5 * m.pole_pairs, dL = deltaL(m), psi = m.pm_flux_linkage_Wb;
  // Solve tau(i_q, i_d(i_q)) = tau by Newton (monotone in i_q).
  for (int it = 0; it < 50; ++it) {
    id = mtpaIdForIq(m, iq);
    const double f = kt * iq * (psi + dL * id) - tau;
    const double did = 2 * dL * iq / std::sqrt(psi * psi + 4 * dL * dL * iq * iq);
    const double df = kt * ((psi + dL * id) + iq * dL * did);
    const double step = f / df;
    iq -= step;
    if (std::abs(step) < 1e-15 * (1 + std::abs(iq))) break;
  }
  id = mtpaIdForIq(m, iq);
}

bool weakenField(const MotorParams& m, double tau, double we, double v2max, double& id,
                 double& iq) {
  // Lower i_d at constant torque until |v| = V_max (bisection).
  const double kt = 1.5 * m.pole_pairs, dL = deltaL(m), psi = m.pm_flux_linkage_Wb;
  const auto iqOf = [&](double d) { return tau / (kt * (psi + dL * d)); };
  double hi = id, lo = -m.peak_current_A;
  bool limited = false;
  if (steadyVoltage2(m, lo, iqOf(lo), we) > v2max) {
    limited = true;
    id = lo;
  } else {
    for (int it = 0; it < 200 && hi - lo > 1e-13 * m.peak_current_A; ++it) {
      const double mid = 0.5 * (lo + hi);
      (steadyVoltage2(m, mid, iqOf(mid), we) > v2max ? hi : lo) = mid;
    }
    id = lo;
  }
  iq = iqOf(id);
  return limited;
}

}  // namespace hdmm::emla::detail

namespace hdmm::emla {

double mtpaDirectCurrent(const MotorParams& m, double current_magnitude_A) {
  if (!detail::salient(m)) return 0;
  const double d = m.q_inductance_H - m.d_inductance_H, psi = m.pm_flux_linkage_Wb;
  return (psi - std::sqrt(psi * psi + 8 * d * d * current_magnitude_A * current_magnitude_A)) /
         (4 * d);
}

double noLoadSpeedLimit_rad_s(const MotorParams& m, double v_max) {
  const double I = m.peak_current_A, R = m.stator_resistance_ohm;
  const double flux = m.pm_flux_linkage_Wb - m.d_inductance_H * I;
  if (flux <= 0 || v_max <= R * I) return std::numeric_limits<double>::infinity();
  return std::sqrt(v_max * v_max - R * R * I * I) / flux / m.pole_pairs;
}

}  // namespace hdmm::emla
