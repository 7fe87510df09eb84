#pragma once
// Two-level three-phase inverter losses from device parameters, for sinusoidal phase currents
// of peak |i| (six switches, IGBT and diode with the same V_0 and r):
//   conduction: 3 legs x (V_0 mean|i| + r rms(i)^2) = 6 V_0 |i| / pi + 3/2 r |i|^2
//   switching:  6 f_sw E_sw (V_dc / V_ref) (mean current per device |i|/pi) / I_ref
// The averages assume a fundamental frequency well above zero (not stall).
#include "hdmm/emla/params.hpp"
#include "hdmm/spatial/types.hpp"

namespace hdmm::emla {

template <class S>
struct InverterLoss {
  S conduction = S(0), switching = S(0);
  S total() const { return conduction + switching; }
};

// The loss coefficients, derived once: conduction a |i| + b |i|^2, switching c |i|.
struct InverterCoefficients {
  InverterCoefficients(const InverterParams& p, double dc_bus_V);
  double conduction_W_A, conduction_W_A2, switching_W_A;
};

template <class S>
InverterLoss<S> inverterLoss(const InverterCoefficients& c, const S& current_peak_A) {
  InverterLoss<S> l;
  l.conduction =
      c.conduction_W_A * current_peak_A + c.conduction_W_A2 * current_peak_A * current_peak_A;
  l.switching = c.switching_W_A * current_peak_A;
  return l;
}
template <class S>
InverterLoss<S> inverterLoss(const InverterParams& p, double dc_bus_V, const S& current_peak_A) {
  return inverterLoss(InverterCoefficients(p, dc_bus_V), current_peak_A);
}

}  // namespace hdmm::emla
