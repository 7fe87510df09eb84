// The sweep's fast path (affine loads, streamed EMLA) against the direct route (RNEA at the
// payload, EMLA on the stored series) to 1e-12 relative; its independence of the thread
// count, bit for bit; and its memory: payloads whose series are not kept cost O(1) each.
#include <gtest/gtest.h>

#include <cstring>

#include "hdmm/io/study_config.hpp"
#include "hdmm/study/sweep.hpp"
#include "study/reference_study.hpp"
#include "support/heap_counter.hpp"

namespace hdmm::study {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

SweepOptions grid(std::vector<double> payloads, int threads) {
  SweepOptions o = ref().in.sweep;
  o.payloads_kg = std::move(payloads);
  o.series_payloads_kg.clear();
  o.threads = threads;
  return o;
}

// |a - b| <= 1e-12 max(|a|, |b|), or both below `floor` in magnitude (a derivative that is
// zero up to rounding).
void expectRelative(double a, double b, double floor, const std::string& what) {
  EXPECT_LE(std::abs(a - b), std::max(1e-12 * std::max(std::abs(a), std::abs(b)), floor))
      << what << ": " << a << " vs " << b;
}

TEST(Sweep, FastPathMatchesTheDirectRouteTo1e12) {
  const test::ReferenceStudy& r = ref();
  for (double m : {0.0, 73.5, 200.0}) {
    const auto direct =
        runActuatorsDirect<Dual>(r.in.model, r.motion, r.in.emlas, seededPayload<Dual>(m),
                                 r.in.sweep.emla, r.in.sweep.metrics);
    const SweepResult fast = runSweep(r.in.emlas, r.loads, grid({m}, 1));
    ASSERT_EQ(fast.points.size(), 1u);
    for (std::size_t a = 0; a < r.in.emlas.size(); ++a) {
      const MetricSummary<Dual>& d = direct[a].summary;
      const ActuatorPoint& f = fast.points[0].actuators[a];
      const std::string at = r.in.emlas[a].name + " at " + std::to_string(m) + " kg ";
      const auto both = [&](const char* name, const Dual& x, double v, double dv) {
        expectRelative(x.value(), v, 0.0, at + name);
        expectRelative(x.derivatives()[0], dv, 1e-12 * std::abs(x.value()), at + "d " + name);
      };
      both("peak force", d.peak_force_N, f.value.peak_force_N, f.exact_per_kg.peak_force_N);
      both("rms force", d.rms_force_N, f.value.rms_force_N, f.exact_per_kg.rms_force_N);
      both("peak power", d.peak_power_W, f.value.peak_power_W, f.exact_per_kg.peak_power_W);
      both("energy", d.energy_J, f.value.energy_J, f.exact_per_kg.energy_J);
      both("mean efficiency", d.mean_efficiency_dc, f.value.mean_efficiency_dc,
           f.exact_per_kg.mean_efficiency_dc);
      EXPECT_EQ(d.share_outside_continuous, f.value.share_outside_continuous) << at;
      std::vector<emla::EmlaSample<double>> plain;
      for (const auto& s : direct[a].emla) {
        emla::EmlaSample<double> p;
        p.current_A = s.current_A.value();
        p.voltage_V = s.voltage_V.value();
        p.motor_speed_rad_s = s.motor_speed_rad_s.value();
        p.flags = s.flags;
        plain.push_back(p);
      }
      const emla::EnvelopeUse u = emla::envelopeUse(r.in.emlas[a], plain);
      expectRelative(u.peak_current_A, f.envelope.peak_current_A, 0.0, at + "peak current");
      expectRelative(u.rms_current_A, f.envelope.rms_current_A, 0.0, at + "rms current");
      expectRelative(u.peak_voltage_V, f.envelope.peak_voltage_V, 0.0, at + "peak voltage");
      EXPECT_EQ(u.samples_outside_peak, f.envelope.samples_outside_peak) << at;
    }
  }
}

// Every sample of the streamed run against the stored direct series: battery power and
// current to 1e-12 of their peaks.
TEST(Sweep, StreamedSamplesMatchTheDirectSeries) {
  const test::ReferenceStudy& r = ref();
  const double m = 150;
  const auto direct = runActuatorsDirect<double>(r.in.model, r.motion, r.in.emlas, m);
  for (std::size_t a = 0; a < r.in.emlas.size(); ++a) {
    ActuatorStream<double> s(r.in.emlas[a], r.loads, a, m);
    double peak_p = 0, peak_i = 0, worst_p = 0, worst_i = 0;
    while (s.next()) {
      const emla::EmlaSample<double>& d = direct[a].emla[s.sample()];
      peak_p = std::max(peak_p, std::abs(d.battery_power_W));
      peak_i = std::max(peak_i, d.current_A);
      worst_p = std::max(worst_p, std::abs(d.battery_power_W - s.emla().battery_power_W));
      worst_i = std::max(worst_i, std::abs(d.current_A - s.emla().current_A));
      ASSERT_EQ(d.flags, s.emla().flags) << "sample " << s.sample();
    }
    EXPECT_EQ(s.sample() + 1, direct[a].emla.size());
    EXPECT_LE(worst_p, 1e-12 * peak_p) << r.in.emlas[a].name;
    EXPECT_LE(worst_i, 1e-12 * peak_i) << r.in.emlas[a].name;
  }
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectIdentical(const Scalars& a, const Scalars& b, const std::string& what) {
  EXPECT_TRUE(std::memcmp(&a, &b, sizeof a) == 0) << what;
}

// Payloads in lanes (kLanes per stream, the last unit part-filled) against the same payloads
// streamed one by one (as payloads whose series are kept are): every summary, its exact
// derivative, the envelope use and the map energies to 1e-12 relative; the finite-difference
// checks, computed the same way on both, identical.
TEST(Sweep, LanesMatchOnePayloadStreams) {
  if (!kLanesInSweep) GTEST_SKIP() << "this build streams every payload alone (no AVX-512)";
  SweepOptions o = grid({}, 1);
  for (int i = 0; i < kLanes + 3; ++i) o.payloads_kg.push_back(11.1 * i);
  const SweepResult in_lanes = runSweep(ref().in.emlas, ref().loads, o);
  o.series_payloads_kg = o.payloads_kg;
  const SweepResult alone = runSweep(ref().in.emlas, ref().loads, o);
  ASSERT_EQ(in_lanes.points.size(), o.payloads_kg.size());
  ASSERT_EQ(alone.series.size(), o.payloads_kg.size());
  ASSERT_TRUE(in_lanes.series.empty());
  const auto scalars = [](const Scalars& x, const Scalars& y, double floor, const std::string& at) {
    expectRelative(x.peak_force_N, y.peak_force_N, floor, at + " peak force");
    expectRelative(x.rms_force_N, y.rms_force_N, floor, at + " rms force");
    expectRelative(x.peak_speed_m_s, y.peak_speed_m_s, floor, at + " peak speed");
    expectRelative(x.peak_power_W, y.peak_power_W, floor, at + " peak power");
    expectRelative(x.energy_J, y.energy_J, floor, at + " energy");
    expectRelative(x.mean_efficiency_dc, y.mean_efficiency_dc, floor, at + " mean efficiency");
    expectRelative(x.share_outside_continuous, y.share_outside_continuous, 0.0, at + " share");
  };
  for (std::size_t i = 0; i < o.payloads_kg.size(); ++i)
    for (std::size_t a = 0; a < ref().in.emlas.size(); ++a) {
      const ActuatorPoint &x = in_lanes.points[i].actuators[a], &y = alone.points[i].actuators[a];
      const std::string at =
          "payload " + std::to_string(o.payloads_kg[i]) + " actuator " + ref().in.emlas[a].name;
      scalars(x.value, y.value, 0.0, at);
      scalars(x.exact_per_kg, y.exact_per_kg, 1e-12 * std::abs(y.value.energy_J), at + " d/dm");
      expectIdentical(x.central_per_kg, y.central_per_kg, at);
      expectIdentical(x.paper_per_kg, y.paper_per_kg, at);
      EXPECT_EQ(x.switching_samples, y.switching_samples) << at;
      EXPECT_EQ(x.smooth, y.smooth) << at;
      expectRelative(x.envelope.peak_current_A, y.envelope.peak_current_A, 0.0, at + " peak i");
      expectRelative(x.envelope.rms_current_A, y.envelope.rms_current_A, 0.0, at + " rms i");
      expectRelative(x.envelope.peak_voltage_V, y.envelope.peak_voltage_V, 0.0, at + " peak v");
      EXPECT_EQ(x.envelope.samples_outside_peak, y.envelope.samples_outside_peak) << at;
      EXPECT_EQ(x.envelope.samples_outside_continuous, y.envelope.samples_outside_continuous);
      expectRelative(x.energy_paper_eta_map_J, y.energy_paper_eta_map_J, 0.0, at + " eta map");
      expectRelative(x.energy_power_map_J, y.energy_power_map_J, 0.0, at + " power map");
    }
}

TEST(Sweep, ResultsAreBitIdenticalOnOneAndTwoThreads) {
  SweepOptions o = grid({}, 1);
  for (int i = 0; i <= 10; ++i) o.payloads_kg.push_back(20.0 * i);
  o.series_payloads_kg = {0, 100, 200};
  const SweepResult one = runSweep(ref().in.emlas, ref().loads, o);
  o.threads = 2;
  const SweepResult two = runSweep(ref().in.emlas, ref().loads, o);
  ASSERT_EQ(one.points.size(), two.points.size());
  ASSERT_EQ(one.series.size(), 3u);
  ASSERT_EQ(two.series.size(), 3u);
  EXPECT_EQ(one.warnings, two.warnings);
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    EXPECT_TRUE(sameBits(one.points[i].machine_energy_J, two.points[i].machine_energy_J));
    for (std::size_t a = 0; a < one.points[i].actuators.size(); ++a) {
      const ActuatorPoint &x = one.points[i].actuators[a], &y = two.points[i].actuators[a];
      const std::string at = "payload " + std::to_string(i) + " actuator " + std::to_string(a);
      expectIdentical(x.value, y.value, at);
      expectIdentical(x.exact_per_kg, y.exact_per_kg, at);
      expectIdentical(x.central_per_kg, y.central_per_kg, at);
      expectIdentical(x.paper_per_kg, y.paper_per_kg, at);
      EXPECT_EQ(x.switching_samples, y.switching_samples) << at;
      EXPECT_TRUE(sameBits(x.energy_power_map_J, y.energy_power_map_J)) << at;
    }
  }
  for (std::size_t i = 0; i < one.series.size(); ++i)
    for (std::size_t a = 0; a < one.series[i].actuators.size(); ++a) {
      const SeriesActuator &x = one.series[i].actuators[a], &y = two.series[i].actuators[a];
      ASSERT_EQ(x.value.size(), y.value.size());
      for (std::size_t k = 0; k < x.value.size(); ++k) {
        ASSERT_TRUE(sameBits(x.value[k].battery_power_W, y.value[k].battery_power_W));
        ASSERT_TRUE(sameBits(x.per_kg[k].energy_J, y.per_kg[k].energy_J));
      }
    }
}

// Peak heap of a sweep: 8 and 56 summary-only payloads (two kept series in both). The
// difference is the 48 extra payload points and nothing that grows with the samples (one
// time series of one quantity per extra payload would be 48 x 200 kB here).
TEST(Sweep, SummaryOnlyPayloadsCostConstantMemory) {
  const auto peak = [](int payloads) {
    SweepOptions o = grid({}, 2);
    o.finite_difference_checks = false;
    for (int i = 0; i < payloads; ++i) o.payloads_kg.push_back(200.0 * i / (payloads - 1));
    o.series_payloads_kg = {0, 200};
    bench::HeapCounter heap;
    const SweepResult r = runSweep(ref().in.emlas, ref().loads, o);
    EXPECT_EQ(r.series.size(), 2u);
    return heap.peakBytes();
  };
  const std::size_t small = peak(8), large = peak(56);
  const std::size_t per_point = sizeof(PayloadPoint) + 3 * sizeof(ActuatorPoint) + 64;
  const std::size_t samples_bytes = ref().loads.samples() * sizeof(double);
  std::printf("peak heap: 8 payloads %zu B, 56 payloads %zu B (%zu B per payload point)\n", small,
              large, per_point);
  // The points themselves plus the outcome slots (twice: gathered, then moved), well under
  // one time series of one quantity (samples x 8 B).
  EXPECT_LE(large, small + 48 * 3 * per_point);
  EXPECT_LT(48 * 3 * per_point, samples_bytes * 10);
}

}  // namespace
}  // namespace hdmm::study
