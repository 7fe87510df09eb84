#pragma once
// The load side of a duty cycle, once for every payload. The motion does not depend on the
// payload and the dynamics are linear in its mass, so every actuator force is affine in it,
//   f(m) = f0 + m f1,
// and so are its sampled rates (fdot, fddot by emla::sampledRate, a linear operator). One
// dual-number RNEA pass per sample gives f0 (the value at m = 0) and f1 = df/dm.
#include <type_traits>
#include <vector>

#include "hdmm/emla/drivetrain.hpp"
#include "hdmm/kinematics/inverse_differential_kinematics.hpp"

namespace hdmm::study {

struct AffineLoads {
  // [actuator][sample]
  std::vector<std::vector<double>> f0_N, f1_N_kg;
  std::vector<std::vector<double>> f0_rate_N_s, f1_rate_N_s_kg;      // sampled fdot
  std::vector<std::vector<double>> f0_rate2_N_s2, f1_rate2_N_s2_kg;  // sampled fddot
  std::vector<std::vector<double>> speed_m_s, accel_m_s2;
  double dt_s = 0;
  std::size_t samples() const { return f0_N.empty() ? 0 : f0_N.front().size(); }
};

AffineLoads affineLoads(const Model& model, const IkResult& motion);

// The payload as S: a dual number seeded with dm/dm = 1, so that everything computed from
// it carries d/dm_TCP; a plain double otherwise.
template <class S>
S seededPayload(double payload_kg) {
  if constexpr (std::is_same_v<S, double>)
    return payload_kg;
  else
    return S(payload_kg, typename S::DerType(typename S::Scalar(1.0)));
}

// The load point of actuator a at sample k and payload m.
template <class S>
emla::LoadPoint<S> loadPoint(const AffineLoads& L, std::size_t a, std::size_t k, const S& m) {
  return {L.f0_N[a][k] + m * L.f1_N_kg[a][k], S(L.speed_m_s[a][k]), S(L.accel_m_s2[a][k]),
          L.f0_rate_N_s[a][k] + m * L.f1_rate_N_s_kg[a][k],
          L.f0_rate2_N_s2[a][k] + m * L.f1_rate2_N_s2_kg[a][k]};
}

}  // namespace hdmm::study
