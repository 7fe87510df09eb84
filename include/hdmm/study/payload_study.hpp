#pragma once
// The study of one duty cycle across payloads. The fast path (affine_loads.hpp,
// actuator_stream.hpp) computes the kinematics and both force components once; each payload
// then costs only the EMLA chain and the metrics. With m a dual number seeded with dm = 1,
// every metric carries its exact derivative d/dm_TCP. The direct route, a full RNEA at each
// payload and the EMLA on the stored series, is kept as the reference the fast path is
// tested against.
#include <string>
#include <vector>

#include "hdmm/study/actuator_stream.hpp"

namespace hdmm::study {

template <class S>
struct ActuatorRun {
  std::vector<emla::EmlaSample<S>> emla;
  std::vector<MetricSample<S>> metrics;
  MetricSummary<S> summary;
};

// The fast path with every sample kept.
template <class S>
ActuatorRun<S> runActuator(const emla::EmlaParams& params, const AffineLoads& loads,
                           std::size_t actuator, const S& payload_kg,
                           const emla::EvaluationOptions& emla_options = {},
                           const MetricOptions& metric_options = {});

// Exact derivative run: payload seeded as a dual number with derivative 1.
ActuatorRun<Dual> runActuatorWithSensitivity(const emla::EmlaParams& params,
                                             const AffineLoads& loads, std::size_t actuator,
                                             double payload_kg,
                                             const emla::EvaluationOptions& emla_options = {},
                                             const MetricOptions& metric_options = {});

// The direct route: RNEA at the payload for every sample, then the EMLA on the stored series
// (emla::evaluateSeries, metricSeries, summarize), for every actuator.
template <class S>
std::vector<ActuatorRun<S>> runActuatorsDirect(const Model& model, const IkResult& motion,
                                               const std::vector<emla::EmlaParams>& emlas,
                                               const S& payload_kg,
                                               const emla::EvaluationOptions& emla_options = {},
                                               const MetricOptions& metric_options = {});

// The paper's forward difference (PD_formula) with a user step: empty message when the step
// is resolvable at this payload in double precision, else a one-line explanation (the step is
// lost: m + dm rounds to m, or to a step that differs from dm by more than 1e-6).
std::string finiteDifferenceStepProblem(double payload_kg, double step_kg);

// Central-difference step for payload derivatives: cube root of the machine epsilon scaled by
// the payload (at least 1 kg), balancing truncation and rounding.
double centralDifferenceStep_kg(double payload_kg);

}  // namespace hdmm::study
