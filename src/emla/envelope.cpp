#include "hdmm/emla/envelope.hpp"

#include <cmath>

namespace hdmm::emla {

template <class R>
void BasicEnvelopeAccumulator<R>::add(const R& i, const R& v, const R& w, const FlagsOf<R>& flags) {
  using std::abs;
  using std::max;
  peak_current_A_ = max(peak_current_A_, i);
  peak_voltage_V_ = max(peak_voltage_V_, v);
  peak_speed_rad_s_ = max(peak_speed_rad_s_, R(abs(w)));
  sum_i2_ += i * i;
  countIf(outside_peak_, hasFlag(flags, kCurrentLimit | kVoltageLimit | kSpeedLimit));
  countIf(outside_continuous_, hasFlag(flags, kOutsideContinuous));
  countIf(self_locking_, hasFlag(flags, kSelfLocking));
  ++samples_;
}

template <class R>
EnvelopeUse BasicEnvelopeAccumulator<R>::use(const EmlaParams& p, int l) const {
  EnvelopeUse u;
  u.peak_current_A = lane(peak_current_A_, l);
  u.peak_voltage_V = lane(peak_voltage_V_, l);
  u.peak_motor_speed_rad_s = lane(peak_speed_rad_s_, l);
  u.samples_outside_peak = static_cast<std::size_t>(lane(outside_peak_, l));
  u.samples_outside_continuous = static_cast<std::size_t>(lane(outside_continuous_, l));
  u.samples_self_locking = static_cast<std::size_t>(lane(self_locking_, l));
  if (samples_ > 0) u.rms_current_A = std::sqrt(lane(sum_i2_, l) / static_cast<double>(samples_));
  u.peak_current_use = u.peak_current_A / p.motor.peak_current_A;
  u.rms_current_use = u.rms_current_A / p.motor.rated_current_A;
  u.voltage_use = u.peak_voltage_V / p.voltageLimit_V();
  u.speed_use = u.peak_motor_speed_rad_s / p.motor.max_speed_rad_s;
  return u;
}

template class BasicEnvelopeAccumulator<double>;
template class BasicEnvelopeAccumulator<Lanes>;

EnvelopeUse envelopeUse(const EmlaParams& p, const std::vector<EmlaSample<double>>& series) {
  EnvelopeAccumulator acc;
  for (const EmlaSample<double>& s : series) acc.add(s);
  return acc.use(p);
}

}  // namespace hdmm::emla
