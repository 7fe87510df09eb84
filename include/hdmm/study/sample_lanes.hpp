#pragma once
// One actuator over the duty at one payload with kLanes consecutive samples per step: SIMD lanes
// over the samples, where the sweep's lanes run over payloads. The selection evaluates one
// payload for many designs, so its lanes have to come from the samples. The chain and metric
// templates are the same (on Lanes); what couples samples is rewritten for lanes:
//   di/dt     central differences with the neighbours shifted in from the adjacent blocks,
//             one-sided at the first and last sample (as emla::sampledRate);
//   energy    the trapezoidal sum in closed form, dt (sum_k P_k - (P_0 + P_{n-1}) / 2);
//   peaks     per lane with their first sample, then the largest of the lanes, ties to the
//             earliest sample: the same samples as the scalar stream's first maximum.
// Lanes past the last sample repeat it and are masked out of every result. The numbers equal
// ActuatorStream<double>'s to rounding (its sums are taken in another order), which
// tests/study/test_sample_lanes.cpp checks to 1e-12.
#include <vector>

#include "hdmm/study/sizing.hpp"

namespace hdmm::study {

struct SampleLanesRun {
  MetricSummary<double> summary;
  ChainPeaks peaks;  // the drive's peak current and voltage, as sizeActuator streams them
};

// `dc_power_sum_W`: when not null, each sample's DC power is added to it (size: the samples).
SampleLanesRun runInSampleLanes(const emla::EmlaParams& params, const AffineLoads& loads,
                                std::size_t actuator, double payload_kg,
                                const emla::EvaluationOptions& emla_options,
                                const MetricOptions& metric_options,
                                std::vector<double>* dc_power_sum_W = nullptr);

}  // namespace hdmm::study
