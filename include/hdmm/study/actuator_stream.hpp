#pragma once
// One actuator over the duty cycle at one payload, evaluated sample by sample without storing
// the series: the EMLA chain, the metrics Psi and their running summary. The current
// derivatives di/dt need the neighbouring samples, so the mechanical side runs one sample
// ahead of the electrical side (a window of three). Memory is O(1) in the number of samples;
// the numbers are those of emla::evaluateSeries and metricSeries on the stored series.
#include <array>

#include "hdmm/emla/envelope.hpp"
#include "hdmm/study/affine_loads.hpp"
#include "hdmm/study/metrics.hpp"

// Flattening under the sanitizers' instrumentation takes the compiler tens of minutes; the
// sanitizer builds check correctness, not speed.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
#define HDMM_FLATTEN
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define HDMM_FLATTEN
#endif
#endif
#ifndef HDMM_FLATTEN
#define HDMM_FLATTEN [[gnu::flatten]]
#endif

namespace hdmm::study {

template <class S>
class ActuatorStream {
 public:
  ActuatorStream(const emla::EmlaParams& params, const AffineLoads& loads, std::size_t actuator,
                 const S& payload_kg, const emla::EvaluationOptions& emla_options = {},
                 const MetricOptions& metric_options = {});

  // Evaluates the next sample; false once every sample has been evaluated. Flattened: the
  // whole chain is inlined into it, so that the lanes stay in registers between the stages.
  HDMM_FLATTEN bool next();

  std::size_t sample() const { return k_ - 1; }  // the sample just evaluated
  std::size_t samples() const { return n_; }
  const emla::EmlaSample<S>& emla() const { return window_[(k_ - 1) & 1]; }
  const MetricSample<S>& metric() const { return metric_; }
  MetricSummary<S> summary() const { return summary_.summary(); }  // of the samples so far

 private:
  void mechanical(std::size_t k, emla::EmlaSample<S>& out) const;

  const emla::EmlaParams* params_;
  emla::DrivetrainConstants constants_;
  const AffineLoads* loads_;
  std::size_t actuator_;
  S payload_;
  emla::EvaluationOptions options_;
  RealOf<S> threshold_W_ = 0.0;
  std::size_t n_ = 0, k_ = 0;
  double inv_dt_;
  // Samples k and k + 1 (the mechanical side only, for k + 1), alternating in place.
  std::array<emla::EmlaSample<S>, 2> window_;
  S before_id_ = S(0), before_iq_ = S(0);  // currents of sample k - 1
  MetricSample<S> metric_;
  SummaryAccumulator<S> summary_;
};

extern template class ActuatorStream<double>;
extern template class ActuatorStream<Dual>;
extern template class ActuatorStream<LaneDual>;

}  // namespace hdmm::study
