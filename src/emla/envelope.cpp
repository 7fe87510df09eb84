#include "hdmm/emla/envelope.hpp"

#include <cmath>

namespace hdmm::emla {

void EnvelopeAccumulator::add(const EmlaSample<double>& s) {
  add(s.current_A, s.voltage_V, s.motor_speed_rad_s, s.flags);
}

void EnvelopeAccumulator::add(double i, double v, double w, unsigned flags) {
  u_.peak_current_A = std::max(u_.peak_current_A, i);
  u_.peak_voltage_V = std::max(u_.peak_voltage_V, v);
  u_.peak_motor_speed_rad_s = std::max(u_.peak_motor_speed_rad_s, std::abs(w));
  sum_i2_ += i * i;
  if (flags & (kCurrentLimit | kVoltageLimit | kSpeedLimit)) ++u_.samples_outside_peak;
  if (flags & kOutsideContinuous) ++u_.samples_outside_continuous;
  if (flags & kSelfLocking) ++u_.samples_self_locking;
  ++samples_;
}

EnvelopeUse EnvelopeAccumulator::use(const EmlaParams& p) const {
  EnvelopeUse u = u_;
  if (samples_ > 0) u.rms_current_A = std::sqrt(sum_i2_ / static_cast<double>(samples_));
  u.peak_current_use = u.peak_current_A / p.motor.peak_current_A;
  u.rms_current_use = u.rms_current_A / p.motor.rated_current_A;
  u.voltage_use = u.peak_voltage_V / p.voltageLimit_V();
  u.speed_use = u.peak_motor_speed_rad_s / p.motor.max_speed_rad_s;
  return u;
}

EnvelopeUse envelopeUse(const EmlaParams& p, const std::vector<EmlaSample<double>>& series) {
  EnvelopeAccumulator acc;
  for (const EmlaSample<double>& s : series) acc.add(s);
  return acc.use(p);
}

}  // namespace hdmm::emla
