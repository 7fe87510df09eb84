#include "hdmm/emla/inverter.hpp"

#include <numbers>

namespace hdmm::emla {

InverterCoefficients::InverterCoefficients(const InverterParams& p, double dc_bus_V)
    : conduction_W_A(6.0 * p.on_state_voltage_V / std::numbers::pi),
      conduction_W_A2(1.5 * p.on_state_resistance_ohm),
      switching_W_A(6.0 * p.switching_frequency_Hz * p.switching_energy_J *
                    (dc_bus_V / p.reference_voltage_V) /
                    (std::numbers::pi * p.reference_current_A)) {}

}  // namespace hdmm::emla
