#pragma once
// The paper's metrics Psi per actuator (Section III), as time series and summary scalars,
// templated so that dual numbers carry d/dm_TCP through them:
//   psi1 = v f                    delivered power at the load side, W
//   psi2 = f                      linear force, N
//   psi3 = int P_battery dt       energy from the full EMLA model, J (cumulative)
//   psi4 = P_load / P_terminal    efficiency (the paper's), and P_load / P_dc at the battery;
//                                 in the generating quadrant the inverse ratio. Undefined where
//                                 |P_load| is below the threshold (not a division by zero),
//                                 and where P_terminal flows the other way while motoring.
#include <vector>

#include "hdmm/emla/drivetrain.hpp"

namespace hdmm::study {

template <class S>
struct MetricSample {
  S power_W = S(0), force_N = S(0);
  S battery_power_W = S(0), energy_J = S(0);  // energy: cumulative to this sample
  S efficiency_terminal = S(0), efficiency_dc = S(0);
  MaskOf<S> efficiency_defined{};
  MaskOf<S> generating{};  // power flows from the load
};

template <class S>
struct MetricSummary {
  S peak_force_N = S(0), rms_force_N = S(0);
  S peak_speed_m_s = S(0), peak_power_W = S(0);
  S energy_J = S(0);                         // per cycle, at the battery
  S mean_efficiency_dc = S(0);               // weighted by |load energy| over defined samples
  RealOf<S> share_outside_continuous = 0.0;  // of the time; a step function of the payload
  IntsOf<S> peak_force_sample = 0;
};

struct MetricOptions {
  // |P_load| below max(threshold_W, fraction x peak |P_load| of the cycle): efficiency
  // undefined. Near zero load power the ratio is dominated by stored-energy rates and losses.
  double efficiency_threshold_W = 1.0;
  double efficiency_threshold_fraction = 0.02;
};

// The efficiency threshold of a cycle whose peak |P_load| is peak_load_power_W (per lane for
// the payload lanes).
template <class R>
R efficiencyThreshold_W(const MetricOptions& options, const R& peak_load_power_W) {
  using std::max;
  return max(R(options.efficiency_threshold_W),
             R(options.efficiency_threshold_fraction * peak_load_power_W));
}

// The metrics of one sample from its EMLA sample; `previous` is the sample before (for the
// cumulative energy, trapezoidal rule), null at the first. The speed V is a double (the payload
// lanes share the sample's speed) or RealOf<S> (the sample lanes, one sample per lane).
template <class S, class V>
MetricSample<S> metricSample(const emla::EmlaSample<S>& emla, const S& force_N, const V& speed_m_s,
                             const RealOf<S>& threshold_W, double dt_s,
                             const MetricSample<S>* previous);

// The summary, accumulated sample by sample (streaming: O(1) memory per cycle).
template <class S>
class SummaryAccumulator {
 public:
  void add(const MetricSample<S>& m, const FlagsOf<S>& emla_flags, double speed_m_s);
  MetricSummary<S> summary() const;

 private:
  MetricSummary<S> s_;
  S sum_f2_ = S(0), weighted_ = S(0), weight_ = S(0);
  std::size_t samples_ = 0;
  IntsOf<S> outside_ = 0;
};

// Lane l of a summary of the payload lanes.
MetricSummary<Dual> lane(const MetricSummary<LaneDual>& s, int l);

template <class S>
std::vector<MetricSample<S>> metricSeries(const std::vector<emla::EmlaSample<S>>& emla,
                                          const std::vector<S>& force_N,
                                          const std::vector<double>& speed_m_s, double dt_s,
                                          const MetricOptions& options = {});

template <class S>
MetricSummary<S> summarize(const std::vector<MetricSample<S>>& series,
                           const std::vector<emla::EmlaSample<S>>& emla,
                           const std::vector<double>& speed_m_s);

}  // namespace hdmm::study

#include "hdmm/study/metrics.hxx"
