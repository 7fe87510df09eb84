#pragma once
// How much of its envelope an EMLA uses over a duty cycle: peak quantities against their
// limits, and the RMS current against the rated (continuous) current, the thermal measure.
#include <vector>

#include "hdmm/emla/drivetrain.hpp"

namespace hdmm::emla {

struct EnvelopeUse {
  double peak_current_A = 0, rms_current_A = 0;
  double peak_voltage_V = 0, peak_motor_speed_rad_s = 0;
  double peak_current_use = 0;           // peak |i| / I_peak
  double rms_current_use = 0;            // rms |i| / I_rated
  double voltage_use = 0;                // peak |v| / (V_dc / sqrt 3)
  double speed_use = 0;                  // peak |w_m| / w_max
  std::size_t samples_outside_peak = 0;  // current, voltage or speed limit
  std::size_t samples_outside_continuous = 0;
  std::size_t samples_self_locking = 0;
  bool insidePeak() const { return samples_outside_peak == 0; }
};

// Accumulated sample by sample (streaming); envelopeUse() of a stored series uses it too.
// R is double, or Lanes for the payload lanes (then use() gives one lane).
template <class R>
class BasicEnvelopeAccumulator {
 public:
  template <class S>
  void add(const EmlaSample<S>& s) {
    add(value(s.current_A), value(s.voltage_V), value(s.motor_speed_rad_s), s.flags);
  }
  EnvelopeUse use(const EmlaParams& p, int lane = 0) const;

 private:
  void add(const R& current_A, const R& voltage_V, const R& motor_speed_rad_s,
           const FlagsOf<R>& flags);
  R peak_current_A_ = 0.0, peak_voltage_V_ = 0.0, peak_speed_rad_s_ = 0.0, sum_i2_ = 0.0;
  IntsOf<R> outside_peak_ = 0, outside_continuous_ = 0, self_locking_ = 0;
  std::size_t samples_ = 0;
};
using EnvelopeAccumulator = BasicEnvelopeAccumulator<double>;
extern template class BasicEnvelopeAccumulator<double>;
extern template class BasicEnvelopeAccumulator<Lanes>;

EnvelopeUse envelopeUse(const EmlaParams& p, const std::vector<EmlaSample<double>>& series);

}  // namespace hdmm::emla
