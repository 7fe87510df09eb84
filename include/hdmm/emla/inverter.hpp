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

template <class S>
InverterLoss<S> inverterLoss(const InverterParams& p, double dc_bus_V, const S& current_peak_A);

}  // namespace hdmm::emla

#include "hdmm/emla/inverter.hxx"
