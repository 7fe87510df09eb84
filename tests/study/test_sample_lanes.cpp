// The sample lanes (eight consecutive samples per step) against the scalar stream
// (ActuatorStream<double>) and the sizing's own stream of the drive's peaks, an independent
// evaluation of the same chain one sample at a time: every summary scalar to 1e-12 relative and
// every peak's sample exactly, on the reference duty and on short prefixes of it whose lengths
// leave partial blocks (the masked lanes) and the one-sided rates at both ends in one block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hdmm/study/actuator_stream.hpp"
#include "hdmm/study/sample_lanes.hpp"
#include "study/reference_study.hpp"

namespace hdmm::study {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

double relative(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

AffineLoads prefix(const AffineLoads& L, std::size_t n) {
  AffineLoads p = L;
  for (auto* series : {&p.f0_N, &p.f1_N_kg, &p.f0_rate_N_s, &p.f1_rate_N_s_kg, &p.f0_rate2_N_s2,
                       &p.f1_rate2_N_s2_kg, &p.speed_m_s, &p.accel_m_s2})
    for (std::vector<double>& s : *series) s.resize(n);
  return p;
}

void expectSameCheck(const LimitCheck& lanes, const LimitCheck& scalar) {
  EXPECT_LE(relative(lanes.required, scalar.required), 1e-12);
  EXPECT_EQ(lanes.required_t_s, scalar.required_t_s);
  if (std::isnan(scalar.first_failure_t_s))
    EXPECT_TRUE(std::isnan(lanes.first_failure_t_s));
  else
    EXPECT_EQ(lanes.first_failure_t_s, scalar.first_failure_t_s);
}

// The scalar route: the stream for the summary, with the dc power summed, and ChainPeaks fed
// sample by sample (as sizeActuator does).
void expectLanesMatchScalar(const emla::EmlaParams& p, const AffineLoads& L, std::size_t a,
                            double m) {
  const emla::EvaluationOptions eo;
  const MetricOptions mo;
  ActuatorStream<double> stream(p, L, a, m, eo, mo);
  ChainPeaks peaks(p);
  std::vector<double> dc(L.samples(), 1.0);  // a non-zero start: the lanes must add to it
  while (stream.next()) {
    peaks.add(stream.emla(), static_cast<double>(stream.sample()) * L.dt_s);
    dc[stream.sample()] += stream.emla().dc_power_W;
  }
  const MetricSummary<double> s = stream.summary();
  std::vector<double> dc_lanes(L.samples(), 1.0);
  const SampleLanesRun r = runInSampleLanes(p, L, a, m, eo, mo, &dc_lanes);
  const MetricSummary<double>& x = r.summary;
  EXPECT_LE(relative(x.peak_force_N, s.peak_force_N), 1e-12);
  EXPECT_EQ(x.peak_force_sample, s.peak_force_sample);
  EXPECT_LE(relative(x.rms_force_N, s.rms_force_N), 1e-12);
  EXPECT_LE(relative(x.peak_speed_m_s, s.peak_speed_m_s), 1e-12);
  EXPECT_LE(relative(x.peak_power_W, s.peak_power_W), 1e-12);
  EXPECT_LE(std::abs(x.energy_J - s.energy_J), 1e-12 * std::max(1.0, std::abs(s.energy_J)));
  EXPECT_LE(relative(x.mean_efficiency_dc, s.mean_efficiency_dc), 1e-12);
  EXPECT_EQ(x.share_outside_continuous, s.share_outside_continuous);
  expectSameCheck(r.peaks.current, peaks.current);
  expectSameCheck(r.peaks.voltage, peaks.voltage);
  double worst = 0;
  for (std::size_t k = 0; k < dc.size(); ++k)
    worst = std::max(worst, std::abs(dc_lanes[k] - dc[k]) / std::max(1.0, std::abs(dc[k])));
  EXPECT_LE(worst, 1e-12);
}

TEST(SampleLanes, MatchTheScalarStreamOnTheWholeDuty) {
  for (std::size_t a = 0; a < 3; ++a)
    for (const double m : {0.0, 200.0}) {
      SCOPED_TRACE(ref().in.emlas[a].name + " at " + std::to_string(m) + " kg");
      expectLanesMatchScalar(ref().in.emlas[a], ref().loads, a, m);
    }
}

TEST(SampleLanes, MatchOnPartialBlocksAndAtBothEnds) {
  // 1 and 2 samples: both ends in one block; 7, 9, 13: a partial last block; 16: two full.
  for (const std::size_t n : {1u, 2u, 3u, 7u, 8u, 9u, 13u, 16u, 1001u}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const AffineLoads L = prefix(ref().loads, n);
    expectLanesMatchScalar(ref().in.emlas[0], L, 0, 150.0);
  }
}

TEST(SampleLanes, FindTheFirstSampleBeyondTheDrivesBounds) {
  // A drive of 90 % of the lift's peak current and a bus of 40 % of its voltage: both limits
  // fail, first somewhere inside the duty; the lanes must name the scalar stream's sample.
  emla::EmlaParams p = ref().in.emlas[0];
  ActuatorStream<double> probe(p, ref().loads, 0, 200.0);
  double peak = 0;
  while (probe.next()) peak = std::max(peak, probe.emla().current_A);
  p.motor.peak_current_A = 0.9 * peak;
  p.dc_bus_voltage_V *= 0.4;
  expectLanesMatchScalar(p, ref().loads, 0, 200.0);
  const SampleLanesRun r = runInSampleLanes(p, ref().loads, 0, 200.0, {}, {});
  EXPECT_FALSE(std::isnan(r.peaks.current.first_failure_t_s));
  EXPECT_GT(r.peaks.current.first_failure_t_s, 0.0);
  EXPECT_FALSE(std::isnan(r.peaks.voltage.first_failure_t_s));
}

}  // namespace
}  // namespace hdmm::study
