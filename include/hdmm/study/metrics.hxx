// Definitions of the per-sample templates declared in metrics.hpp (included from it), in the
// header so that the streaming evaluators inline them.
#pragma once

#include <algorithm>
#include <cmath>

namespace hdmm::study {

namespace detail {
template <class S>
S absolute(const S& x) {
  return select(value(x) < 0.0, S(-x), x);
}
}  // namespace detail

template <class S, class V>
MetricSample<S> metricSample(const emla::EmlaSample<S>& e, const S& force, const V& speed,
                             const RealOf<S>& threshold, double dt,
                             const MetricSample<S>* previous) {
  using std::abs;
  MetricSample<S> m;
  m.force_N = force;
  m.power_W = force * speed;
  m.battery_power_W = e.battery_power_W;
  if (previous)
    m.energy_J = previous->energy_J + 0.5 * dt * (previous->battery_power_W + e.battery_power_W);
  const RealOf<S> p = value(m.power_W);
  m.generating = p < 0.0;
  m.efficiency_defined =
      abs(p) >= threshold &&
      (m.generating || (value(e.terminal_power_W) > 0.0 && value(e.dc_power_W) > 0.0));
  // Motoring: delivered / drawn. Generating: returned / delivered by the load, 0 when
  // nothing comes back (braking: the losses exceed the returned power). The quadrant selects
  // numerator and denominator, so that one division serves both (and the payload lanes).
  const MaskOf<S>& gen = m.generating;
  const S eta_t =
      select(gen, e.terminal_power_W, m.power_W) / select(gen, m.power_W, e.terminal_power_W);
  const S eta_dc = select(gen, e.dc_power_W, m.power_W) / select(gen, m.power_W, e.dc_power_W);
  const MaskOf<S> returns_t = !m.generating || value(e.terminal_power_W) < 0.0;
  const MaskOf<S> returns_dc = !m.generating || value(e.dc_power_W) < 0.0;
  m.efficiency_terminal = select(m.efficiency_defined && returns_t, eta_t, S(0));
  m.efficiency_dc = select(m.efficiency_defined && returns_dc, eta_dc, S(0));
  return m;
}

template <class S>
void SummaryAccumulator<S>::add(const MetricSample<S>& m, const FlagsOf<S>& flags, double speed) {
  using std::max;
  const S f = detail::absolute(m.force_N), p = detail::absolute(m.power_W);
  const MaskOf<S> higher = value(f) > value(s_.peak_force_N);
  s_.peak_force_N = select(higher, f, s_.peak_force_N);
  s_.peak_force_sample = select(higher, IntsOf<S>(samples_), s_.peak_force_sample);
  s_.peak_power_W = select(value(p) > value(s_.peak_power_W), p, s_.peak_power_W);
  s_.peak_speed_m_s = S(max(value(s_.peak_speed_m_s), RealOf<S>(std::abs(speed))));
  sum_f2_ += m.force_N * m.force_N;
  weighted_ += select(m.efficiency_defined, S(m.efficiency_dc * p), S(0));
  weight_ += select(m.efficiency_defined, p, S(0));
  countIf(outside_, hasFlag(flags, emla::kOutsideContinuous));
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
  s.mean_efficiency_dc = select(value(weight_) > 0.0, S(weighted_ / weight_), S(0));
  s.share_outside_continuous = toReal(outside_) / n;
  return s;
}

}  // namespace hdmm::study
