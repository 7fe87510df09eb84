#include "hdmm/study/sample_lanes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hdmm/scalar/lane_reductions.hpp"
#include "hdmm/study/actuator_stream.hpp"  // HDMM_FLATTEN

namespace hdmm::study {
namespace {

// Lane l of the result: lane l - 1 of v, lane 0 the last of `before` (the block before).
Lanes fromBefore(const Lanes& before, const Lanes& v) {
  Lanes r;
  r.set(0, before[kLanes - 1]);
  for (int l = 1; l < kLanes; ++l) r.set(l, v[l - 1]);
  return r;
}
// Lane l of the result: lane l + 1 of v, the last lane the first of `after` (the next block).
Lanes fromAfter(const Lanes& v, const Lanes& after) {
  Lanes r;
  for (int l = 0; l + 1 < kLanes; ++l) r.set(l, v[l + 1]);
  r.set(kLanes - 1, after[0]);
  return r;
}

struct PeakLanes {  // a ChainPeaks limit, per lane
  LanePeak lanes;
  void add(const Lanes& x, const LaneBlock& b, double available) {
    lanes.add(x, b, available, kBoundTolerance);  // beyondBound, lane by lane
  }
  void finish(LimitCheck& c, double dt) const {
    std::size_t k = 0;
    c.required = lanes.value(k);
    c.required_t_s = static_cast<double>(k) * dt;
    const std::int64_t first = lanes.firstBeyond();
    if (first != kNoSample) c.first_failure_t_s = static_cast<double>(first) * dt;
  }
};

class SampleLanes {
 public:
  SampleLanes(const emla::EmlaParams& p, const AffineLoads& L, std::size_t a, double m,
              const emla::EvaluationOptions& eo, const MetricOptions& mo)
      : p_(p), c_(p), L_(L), a_(a), m_(m), eo_(eo), n_(L.samples()), inv_dt_(1.0 / L.dt_s) {
    // The efficiency threshold, as ActuatorStream's pass ahead: max_k |F_k v_k|.
    Lanes peak = 0.0;
    for (std::size_t k0 = 0; k0 < n_; k0 += kLanes) {
      const Lanes fv = abs((lanesAt(L.f0_N[a], k0) + Lanes(m) * lanesAt(L.f1_N_kg[a], k0)) *
                           lanesAt(L.speed_m_s[a], k0));
      peak = select(fv > peak, fv, peak);  // lanes past the end repeat the last sample
    }
    double largest = 0;
    for (int l = 0; l < kLanes; ++l) largest = std::max(largest, peak[l]);
    threshold_ = efficiencyThreshold_W(mo, largest);
  }

  SampleLanesRun run(std::vector<double>* dc_sum) {
    SampleLanesRun out{MetricSummary<double>{}, ChainPeaks(p_)};
    if (n_ == 0) return out;
    const std::size_t blocks = (n_ + kLanes - 1) / kLanes;
    mechanical(0);
    Lanes before_id = window_[0].i_d_A, before_iq = window_[0].i_q_A;  // lane 7: unused at 0
    for (std::size_t b = 0; b < blocks; ++b) {
      emla::EmlaSample<Lanes>& here = window_[b & 1];
      emla::EmlaSample<Lanes>& ahead = window_[(b + 1) & 1];
      const Lanes id = here.i_d_A, iq = here.i_q_A;
      if (b + 1 < blocks) mechanical(b + 1);
      step(b, here, before_id, before_iq, b + 1 < blocks ? &ahead : nullptr, dc_sum);
      before_id = id;
      before_iq = iq;
    }
    finish(out);
    return out;
  }

 private:
  // Block b's load point and mechanical side into its slot of the window (b & 1); its force and
  // speed are kept beside it for step().
  HDMM_FLATTEN void mechanical(std::size_t b) {
    const std::size_t k0 = b * kLanes;
    const Lanes m(m_);
    force_[b & 1] = lanesAt(L_.f0_N[a_], k0) + m * lanesAt(L_.f1_N_kg[a_], k0);
    speed_[b & 1] = lanesAt(L_.speed_m_s[a_], k0);
    const emla::LoadPoint<Lanes> load{
        force_[b & 1], speed_[b & 1], lanesAt(L_.accel_m_s2[a_], k0),
        lanesAt(L_.f0_rate_N_s[a_], k0) + m * lanesAt(L_.f1_rate_N_s_kg[a_], k0),
        lanesAt(L_.f0_rate2_N_s2[a_], k0) + m * lanesAt(L_.f1_rate2_N_s2_kg[a_], k0)};
    emla::mechanicalSide(p_, c_, load, window_[b & 1]);
  }

  HDMM_FLATTEN void step(std::size_t b, emla::EmlaSample<Lanes>& here, const Lanes& before_id,
                         const Lanes& before_iq, const emla::EmlaSample<Lanes>* ahead,
                         std::vector<double>* dc_sum) {
    const std::size_t k0 = b * kLanes;
    const LaneBlock lb(k0, n_);
    const LaneInts& k = lb.k;
    const LaneMask& valid = lb.valid;
    const Lanes kr = toReal(k);
    Lanes did = 0.0, diq = 0.0;
    if (n_ > 1) {
      const Lanes id = here.i_d_A, iq = here.i_q_A;
      const Lanes after_id = fromAfter(id, ahead ? ahead->i_d_A : id);
      const Lanes after_iq = fromAfter(iq, ahead ? ahead->i_q_A : iq);
      const Lanes prev_id = fromBefore(before_id, id), prev_iq = fromBefore(before_iq, iq);
      did = emla::centralRate(prev_id, after_id, inv_dt_);
      diq = emla::centralRate(prev_iq, after_iq, inv_dt_);
      const LaneMask first = kr == Lanes(0.0);
      did = select(first, emla::oneSidedRate(id, after_id, inv_dt_), did);
      diq = select(first, emla::oneSidedRate(iq, after_iq, inv_dt_), diq);
      const LaneMask last = kr == Lanes(static_cast<double>(n_ - 1));
      did = select(last, emla::oneSidedRate(prev_id, id, inv_dt_), did);
      diq = select(last, emla::oneSidedRate(prev_iq, iq, inv_dt_), diq);
    }
    emla::electricalSide(p_, c_, eo_, did, diq, here);
    const Lanes &force = force_[b & 1], &speed = speed_[b & 1];
    const MetricSample<Lanes> x =
        metricSample<Lanes, Lanes>(here, force, speed, Lanes(threshold_), L_.dt_s, nullptr);

    const Lanes f = abs(x.force_N), pw = abs(x.power_W);
    const LaneMask higher = valid && f > peak_force_;
    peak_force_ = select(higher, f, peak_force_);
    peak_force_at_ = select(higher, k, peak_force_at_);
    peak_power_ = select(valid && pw > peak_power_, pw, peak_power_);
    peak_speed_ = select(valid && abs(speed) > peak_speed_, abs(speed), peak_speed_);
    sum_f2_ += select(valid, x.force_N * x.force_N, Lanes(0.0));
    const LaneMask defined = valid && x.efficiency_defined;
    weighted_ += select(defined, x.efficiency_dc * pw, Lanes(0.0));
    weight_ += select(defined, pw, Lanes(0.0));
    countIf(outside_, valid && hasFlag(here.flags, emla::kOutsideContinuous));
    battery_ += select(valid, here.battery_power_W, Lanes(0.0));
    if (b == 0) first_battery_ = here.battery_power_W[0];
    if (k0 + kLanes >= n_) last_battery_ = here.battery_power_W[static_cast<int>(n_ - 1 - k0)];
    current_.add(here.current_A, lb, p_.motor.peak_current_A);
    voltage_.add(here.voltage_V, lb, c_.voltage_limit_V);
    if (dc_sum) {
      const std::size_t count = std::min<std::size_t>(kLanes, n_ - k0);
      for (std::size_t l = 0; l < count; ++l)
        (*dc_sum)[k0 + l] += here.dc_power_W[static_cast<int>(l)];
    }
  }

  void finish(SampleLanesRun& out) const {
    MetricSummary<double>& s = out.summary;
    const double n = static_cast<double>(n_), dt = L_.dt_s;
    largestLane(peak_force_, peak_force_at_, s.peak_force_N, s.peak_force_sample);
    for (int l = 0; l < kLanes; ++l) {
      s.peak_power_W = std::max(s.peak_power_W, peak_power_[l]);
      s.peak_speed_m_s = std::max(s.peak_speed_m_s, peak_speed_[l]);
    }
    s.rms_force_N = std::sqrt(sumOf(sum_f2_) / n);
    const double weight = sumOf(weight_);
    s.mean_efficiency_dc = weight > 0.0 ? sumOf(weighted_) / weight : 0.0;
    std::int64_t outside = 0;
    for (int l = 0; l < kLanes; ++l) outside += outside_[l];
    s.share_outside_continuous = static_cast<double>(outside) / n;
    s.energy_J = dt * (sumOf(battery_) - 0.5 * (first_battery_ + last_battery_));
    current_.finish(out.peaks.current, dt);
    voltage_.finish(out.peaks.voltage, dt);
  }

  const emla::EmlaParams& p_;
  emla::DrivetrainConstants c_;
  const AffineLoads& L_;
  std::size_t a_;
  double m_;
  emla::EvaluationOptions eo_;
  std::size_t n_;
  double inv_dt_, threshold_ = 0;
  emla::EmlaSample<Lanes> window_[2];
  Lanes force_[2], speed_[2];  // of the window's blocks
  Lanes peak_force_ = 0.0, peak_power_ = 0.0, peak_speed_ = 0.0;
  LaneInts peak_force_at_ = 0;
  Lanes sum_f2_ = 0.0, weighted_ = 0.0, weight_ = 0.0, battery_ = 0.0;
  LaneInts outside_ = 0;
  double first_battery_ = 0, last_battery_ = 0;
  PeakLanes current_, voltage_;
};

}  // namespace

SampleLanesRun runInSampleLanes(const emla::EmlaParams& p, const AffineLoads& L, std::size_t a,
                                double m, const emla::EvaluationOptions& eo,
                                const MetricOptions& mo, std::vector<double>* dc_sum) {
  if (dc_sum && dc_sum->size() != L.samples()) dc_sum->assign(L.samples(), 0.0);
  return SampleLanes(p, L, a, m, eo, mo).run(dc_sum);
}

}  // namespace hdmm::study
