#include "hdmm/study/metrics.hpp"

#include <cmath>

namespace hdmm::study {
namespace {
template <class S>
S absolute(const S& x) {
  return value(x) < 0 ? S(-x) : x;
}
}  // namespace

double efficiencyThreshold_W(const MetricOptions& o, double peak) {
  return std::max(o.efficiency_threshold_W, o.efficiency_threshold_fraction * peak);
}

template <class S>
MetricSample<S> metricSample(const emla::EmlaSample<S>& e, const S& force, double speed,
                             double threshold, double dt, const MetricSample<S>* previous) {
  MetricSample<S> m;
  m.force_N = force;
  m.power_W = force * speed;
  m.battery_power_W = e.battery_power_W;
  if (previous)
    m.energy_J = previous->energy_J + 0.5 * dt * (previous->battery_power_W + e.battery_power_W);
  const double p = value(m.power_W);
  m.generating = p < 0;
  m.efficiency_defined =
      std::abs(p) >= threshold &&
      (m.generating || (value(e.terminal_power_W) > 0 && value(e.dc_power_W) > 0));
  if (!m.efficiency_defined) return m;
  // Motoring: delivered / drawn. Generating: returned / delivered by the load, 0 when
  // nothing comes back (braking: the losses exceed the returned power).
  if (!m.generating) {
    m.efficiency_terminal = m.power_W / e.terminal_power_W;
    m.efficiency_dc = m.power_W / e.dc_power_W;
  } else {
    m.efficiency_terminal =
        value(e.terminal_power_W) < 0 ? S(e.terminal_power_W / m.power_W) : S(0);
    m.efficiency_dc = value(e.dc_power_W) < 0 ? S(e.dc_power_W / m.power_W) : S(0);
  }
  return m;
}

template <class S>
void SummaryAccumulator<S>::add(const MetricSample<S>& m, unsigned flags, double speed) {
  const S f = absolute(m.force_N), p = absolute(m.power_W);
  if (value(f) > value(s_.peak_force_N)) {
    s_.peak_force_N = f;
    s_.peak_force_sample = samples_;
  }
  if (value(p) > value(s_.peak_power_W)) s_.peak_power_W = p;
  s_.peak_speed_m_s = S(std::max(value(s_.peak_speed_m_s), std::abs(speed)));
  sum_f2_ += m.force_N * m.force_N;
  if (m.efficiency_defined) {
    weighted_ += m.efficiency_dc * p;
    weight_ += p;
  }
  if (flags & emla::kOutsideContinuous) ++outside_;
  s_.energy_J = m.energy_J;
  ++samples_;
}

template <class S>
MetricSummary<S> SummaryAccumulator<S>::summary() const {
  using std::sqrt;
  MetricSummary<S> s = s_;
  if (samples_ == 0) return s;
  const double n = static_cast<double>(samples_);
  s.rms_force_N = sqrt(sum_f2_ / n);
  s.mean_efficiency_dc = value(weight_) > 0 ? S(weighted_ / weight_) : S(0);
  s.share_outside_continuous = static_cast<double>(outside_) / n;
  return s;
}

template <class S>
std::vector<MetricSample<S>> metricSeries(const std::vector<emla::EmlaSample<S>>& emla,
                                          const std::vector<S>& force,
                                          const std::vector<double>& speed, double dt,
                                          const MetricOptions& o) {
  std::vector<MetricSample<S>> out;
  out.reserve(emla.size());
  double peak = 0;
  for (std::size_t k = 0; k < emla.size(); ++k)
    peak = std::max(peak, std::abs(value(force[k]) * speed[k]));
  const double threshold = efficiencyThreshold_W(o, peak);
  for (std::size_t k = 0; k < emla.size(); ++k)
    out.push_back(
        metricSample(emla[k], force[k], speed[k], threshold, dt, k > 0 ? &out[k - 1] : nullptr));
  return out;
}

template <class S>
MetricSummary<S> summarize(const std::vector<MetricSample<S>>& series,
                           const std::vector<emla::EmlaSample<S>>& emla,
                           const std::vector<double>& speed) {
  SummaryAccumulator<S> acc;
  for (std::size_t k = 0; k < series.size(); ++k) acc.add(series[k], emla[k].flags, speed[k]);
  return acc.summary();
}

template class SummaryAccumulator<double>;
template class SummaryAccumulator<Dual>;
template MetricSample<double> metricSample(const emla::EmlaSample<double>&, const double&, double,
                                           double, double, const MetricSample<double>*);
template MetricSample<Dual> metricSample(const emla::EmlaSample<Dual>&, const Dual&, double, double,
                                         double, const MetricSample<Dual>*);
template std::vector<MetricSample<double>> metricSeries(
    const std::vector<emla::EmlaSample<double>>&, const std::vector<double>&,
    const std::vector<double>&, double, const MetricOptions&);
template std::vector<MetricSample<Dual>> metricSeries(const std::vector<emla::EmlaSample<Dual>>&,
                                                      const std::vector<Dual>&,
                                                      const std::vector<double>&, double,
                                                      const MetricOptions&);
template MetricSummary<double> summarize(const std::vector<MetricSample<double>>&,
                                         const std::vector<emla::EmlaSample<double>>&,
                                         const std::vector<double>&);
template MetricSummary<Dual> summarize(const std::vector<MetricSample<Dual>>&,
                                       const std::vector<emla::EmlaSample<Dual>>&,
                                       const std::vector<double>&);

}  // namespace hdmm::study
