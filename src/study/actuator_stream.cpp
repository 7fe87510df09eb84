#include "hdmm/study/actuator_stream.hpp"

#include <cmath>
#include <utility>

namespace hdmm::study {

template <class S>
ActuatorStream<S>::ActuatorStream(const emla::EmlaParams& p, const AffineLoads& L, std::size_t a,
                                  const S& m, const emla::EvaluationOptions& eo,
                                  const MetricOptions& mo)
    : params_(&p),
      constants_(p),
      loads_(&L),
      actuator_(a),
      payload_(m),
      options_(eo),
      n_(L.samples()),
      inv_dt_(1.0 / L.dt_s) {
  // The efficiency threshold depends on the cycle's peak |P_load|: a cheap pass ahead.
  using std::abs;
  using std::max;
  const RealOf<S> mv = value(m);
  RealOf<S> peak = 0.0;
  for (std::size_t k = 0; k < n_; ++k)
    peak = max(peak, abs((L.f0_N[a][k] + mv * L.f1_N_kg[a][k]) * L.speed_m_s[a][k]));
  threshold_W_ = efficiencyThreshold_W(mo, peak);
}

template <class S>
void ActuatorStream<S>::mechanical(std::size_t k, emla::EmlaSample<S>& out) const {
  emla::mechanicalSide(*params_, constants_, loadPoint(*loads_, actuator_, k, payload_), out);
}

template <class S>
bool ActuatorStream<S>::next() {
  if (k_ >= n_) return false;
  const double dt = loads_->dt_s, inv_dt = inv_dt_;
  emla::EmlaSample<S>& here = window_[k_ & 1];
  emla::EmlaSample<S>& ahead = window_[(k_ + 1) & 1];
  if (k_ == 0) {
    mechanical(0, here);
  } else {
    before_id_ = ahead.i_d_A;  // still sample k - 1 until overwritten below
    before_iq_ = ahead.i_q_A;
  }
  if (k_ + 1 < n_) mechanical(k_ + 1, ahead);
  S did(0), diq(0);
  if (n_ > 1) {
    if (k_ == 0) {
      did = emla::oneSidedRate(here.i_d_A, ahead.i_d_A, inv_dt);
      diq = emla::oneSidedRate(here.i_q_A, ahead.i_q_A, inv_dt);
    } else if (k_ + 1 == n_) {
      did = emla::oneSidedRate(before_id_, here.i_d_A, inv_dt);
      diq = emla::oneSidedRate(before_iq_, here.i_q_A, inv_dt);
    } else {
      did = emla::centralRate(before_id_, ahead.i_d_A, inv_dt);
      diq = emla::centralRate(before_iq_, ahead.i_q_A, inv_dt);
    }
  }
  emla::electricalSide(*params_, constants_, options_, did, diq, here);
  const AffineLoads& L = *loads_;
  const S force = L.f0_N[actuator_][k_] + payload_ * L.f1_N_kg[actuator_][k_];
  const double speed = L.speed_m_s[actuator_][k_];
  metric_ = metricSample(here, force, speed, threshold_W_, dt, k_ > 0 ? &metric_ : nullptr);
  summary_.add(metric_, here.flags, speed);
  ++k_;
  return true;
}

template class ActuatorStream<double>;
template class ActuatorStream<Dual>;
template class ActuatorStream<LaneDual>;

}  // namespace hdmm::study
