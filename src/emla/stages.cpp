#include "hdmm/emla/stages.hpp"

#include <numbers>

namespace hdmm::emla {

// Forward: tau_in N = tau_out / eta_f; backward: tau_in N = tau_out eta_b; holding takes the
// back-driving factor, zero for a self-locking stage.
TransmissionFactors::TransmissionFactors(double N, double eta_f, double eta_b)
    : ratio(N),
      forward(1.0 / (N * eta_f)),
      back(eta_b / N),
      held((eta_b > 0 ? eta_b : 0.0) / N),
      self_locking(eta_b <= 0) {}

TransmissionFactors::TransmissionFactors(const GearParams& g)
    : TransmissionFactors(g.ratio, g.efficiency_forward, g.efficiency_backward) {}

TransmissionFactors::TransmissionFactors(const ScrewParams& s)
    : TransmissionFactors(2 * std::numbers::pi / s.lead_m, s.efficiency_forward,
                          s.efficiency_backward) {}

}  // namespace hdmm::emla
