#include "hdmm/study/metrics.hpp"

#include <cmath>

namespace hdmm::study {
MetricSummary<Dual> lane(const MetricSummary<LaneDual>& s, int l) {
  MetricSummary<Dual> d;
  d.peak_force_N = hdmm::lane(s.peak_force_N, l);
  d.rms_force_N = hdmm::lane(s.rms_force_N, l);
  d.peak_speed_m_s = hdmm::lane(s.peak_speed_m_s, l);
  d.peak_power_W = hdmm::lane(s.peak_power_W, l);
  d.energy_J = hdmm::lane(s.energy_J, l);
  d.mean_efficiency_dc = hdmm::lane(s.mean_efficiency_dc, l);
  d.share_outside_continuous = s.share_outside_continuous[l];
  d.peak_force_sample = static_cast<std::size_t>(s.peak_force_sample[l]);
  return d;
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
template class SummaryAccumulator<LaneDual>;
template MetricSample<double> metricSample(const emla::EmlaSample<double>&, const double&,
                                           const double&, const double&, double,
                                           const MetricSample<double>*);
template MetricSample<Dual> metricSample(const emla::EmlaSample<Dual>&, const Dual&, const double&,
                                         const double&, double, const MetricSample<Dual>*);
template MetricSample<LaneDual> metricSample(const emla::EmlaSample<LaneDual>&, const LaneDual&,
                                             const double&, const Lanes&, double,
                                             const MetricSample<LaneDual>*);
template MetricSample<Lanes> metricSample(const emla::EmlaSample<Lanes>&, const Lanes&,
                                          const Lanes&, const Lanes&, double,
                                          const MetricSample<Lanes>*);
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
