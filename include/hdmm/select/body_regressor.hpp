#pragma once
// Actuator loads that are exact products in the inertial parameters of chosen bodies (the EMLA
// barrels and rods, and the links that carry a direct EMLA's parts), so that a selection can try
// many actuators on one motion without an RNEA per candidate.
//
// The inverse dynamics are linear in every body's inertial parameters pi_b (Atkeson et al. 1986;
// gravity enters as the base acceleration, so it is linear too) and in the payload mass m:
//   f_a(t_k) = f0_a(t_k) + m f1_a(t_k) + sum_b Y_ab(t_k) pi_b,
// where f0 and f1 are the loads with the chosen bodies massless (or, for the bodies kept, with
// their model inertia: the links that carry a direct EMLA's parts, whose parameters then add to
// the link's) and Y_ab(t_k), a row of 10, is the load on actuator a per unit of each parameter of
// body b. Column j of Y_ab is the load of an RNEA
// in which body b alone has the inertia of the j-th unit parameter vector and every other body,
// the payload included, is massless: the same code as every other load, so that the products
// equal a full RNEA with the candidate's bodies to rounding.
#include <Eigen/Core>
#include <vector>

#include "hdmm/select/inertial_parameters.hpp"
#include "hdmm/study/affine_loads.hpp"
#include "hdmm/support/cancellation.hpp"

namespace hdmm::selection {

using RegressorRows = Eigen::Matrix<double, Eigen::Dynamic, 10>;  // samples x 10

struct BodyRegressor {
  std::vector<int> bodies;  // tree bodies, in the order of Y and of the parameters
  std::vector<int> kept;    // those of them whose model inertia the base keeps
  study::AffineLoads base;  // the loads with the other bodies massless
  // Y[i][a]: row k is d f_a(t_k) / d pi_{bodies[i]}; empty where body i never loads actuator a.
  std::vector<std::vector<RegressorRows>> Y;
  // Per actuator, the columns of Y that are not identically zero, side by side (a planar motion
  // leaves most of the ten at zero), and the body and parameter each belongs to: the products
  // of loadsWithBodies are one matrix-vector product per actuator over these columns alone.
  struct Columns {
    Eigen::MatrixXd Y;                        // samples x columns
    std::vector<std::pair<int, int>> source;  // (position in bodies, parameter 0..9)
  };
  std::vector<Columns> columns;  // one per actuator
};

// The regressor of `bodies` (distinct tree bodies, none the base) along `motion`. The base loads
// keep the model inertia of the bodies also in `kept` (parameters then add to it) and hold the
// other bodies massless (parameters replace them). `check` is called every 1,000 samples.
BodyRegressor bodyRegressor(const Model& model, const IkResult& motion,
                            const std::vector<int>& bodies, const std::vector<int>& kept = {},
                            const CancellationCheck& check = {});

// The loads with body bodies[i] of parameters pi[i] (added to its model inertia if kept): the
// base loads with f0 (and its sampled rates) replaced by f0 + sum_i Y[i] pi[i]; f1, the payload's
// term, is unchanged.
study::AffineLoads loadsWithBodies(const BodyRegressor& regressor,
                                   const std::vector<InertialParameters>& pi);

// The same in place: `loads` is a copy of regressor.base (or an earlier result of this call);
// only the f0 series of the actuators that the bodies load are rewritten.
void loadsWithBodies(const BodyRegressor& regressor, const std::vector<InertialParameters>& pi,
                     study::AffineLoads& loads);

// One actuator's part of it, in two steps, so that checks that read only the force can run
// before the rates are needed: its f0 series (false, and nothing written, when no body loads
// it), then the sampled rates of that f0.
bool actuatorLoadWithBodies(const BodyRegressor& regressor,
                            const std::vector<InertialParameters>& pi, std::size_t actuator,
                            study::AffineLoads& loads);
void actuatorLoadRates(std::size_t actuator, study::AffineLoads& loads);

}  // namespace hdmm::selection
