// Definitions of the templates declared in inverter.hpp (included from it), in
// the header so that the hot loops inline the whole chain.
#pragma once

#include <numbers>

namespace hdmm::emla {

template <class S>
InverterLoss<S> inverterLoss(const InverterParams& p, double dc_bus_V, const S& i) {
  constexpr double pi = std::numbers::pi;
  InverterLoss<S> l;
  // Coefficients first: the sample's current then meets only multiplications.
  l.conduction = (6.0 * p.on_state_voltage_V / pi) * i + (1.5 * p.on_state_resistance_ohm) * i * i;
  l.switching = (6.0 * p.switching_frequency_Hz * p.switching_energy_J *
                 (dc_bus_V / p.reference_voltage_V) / (pi * p.reference_current_A)) *
                i;
  return l;
}

}  // namespace hdmm::emla
