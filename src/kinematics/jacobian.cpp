#include "hdmm/kinematics/jacobian.hpp"

#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/model/joint_transform.hpp"
#include "hdmm/spatial/vec3.hpp"

namespace hdmm {
namespace {

// The column sums of the TCP body's spatial Jacobian, in local arrays that are stored once:
// stores into Data's matrices inside the loops may alias every operand, and gcc then reloads
// them all.
template <class S>
struct ColumnSums {
  S js[kMaxActuators][6], jsdot[kMaxActuators][6];
  S vV[3] = {S(0), S(0), S(0)}, wV[3] = {S(0), S(0), S(0)};  // twist of the last joint's body
};

// Adds joint j, of kind K and world pose W, to the columns of its actuator:
//   d/dt (Ad_{X_W,j} S_j) = ad_{V_parent} (Ad_{X_W,j} S_j), V_parent the spatial twist of
// parent(j) in W: the paper's dAd recursion (line 18) applied to S_j, without 6x6 products
// (its own term Ad ad_{S_j} S_j yd_j vanishes).
// On 3-vector halves: col = [v; w], V = [vV; wV], coldot = [wV × v + vV × w; wV × w].
template <int K, class S>
HDMM_ALWAYS_INLINE void addColumn(const Joint& joint, const LocalPose<S>& W, const Data<S>& data,
                                  int j, const VectorA<S>& qd, ColumnSums<S>& sums) {
  S v[3], w[3];
  if constexpr (K >= 3) {  // a revolute about the body frame's axis e_c through its origin
    for (int r = 0; r < 3; ++r) w[r] = W.R[r][K - 3];
    const Vec3<S> pw = v3::cross<S>(W.p, w);
    for (int r = 0; r < 3; ++r) v[r] = pw[r];
  } else if constexpr (K >= 0) {
    for (int r = 0; r < 3; ++r) v[r] = W.R[r][K], w[r] = S(0);
  } else {
    const Vector3<double> sv = joint.screw.head<3>(), sw = joint.screw.tail<3>();
    const Vec3<S> Rsv = v3::rotate<S>(W, sv), Rsw = v3::rotate<S>(W, sw);
    const Vec3<S> pw = v3::cross<S>(W.p, Rsw);
    for (int r = 0; r < 3; ++r) v[r] = Rsv[r] + pw[r], w[r] = Rsw[r];
  }
  S vdot[3], wdot[3];
  const Vec3<S> wVv = v3::cross<S>(sums.wV, v);
  if constexpr (K >= 0 && K < 3) {  // w = 0
    for (int r = 0; r < 3; ++r) vdot[r] = wVv[r], wdot[r] = S(0);
  } else {
    const Vec3<S> vVw = v3::cross<S>(sums.vV, w), wVw = v3::cross<S>(sums.wV, w);
    for (int r = 0; r < 3; ++r) vdot[r] = wVv[r] + vVw[r], wdot[r] = wVw[r];
  }
  const S& yd = data.yd[j];
  const int a = joint.actuator;
  const S& dy = data.dy[j];
  const S ddq = data.ddy[j] * qd[a];
  S* js = sums.js[a];
  S* jsdot = sums.jsdot[a];
  for (int r = 0; r < 3; ++r) {
    sums.vV[r] += v[r] * yd;
    sums.wV[r] += w[r] * yd;
    js[r] += v[r] * dy;
    js[r + 3] += w[r] * dy;
    jsdot[r] += vdot[r] * dy + v[r] * ddq;
    jsdot[r + 3] += wdot[r] * dy + w[r] * ddq;
  }
}

// kPlace: the support path's poses are placed in the same pass (from y, cos_y, sin_y), else
// read from data.oMi.
template <bool kPlace, class S>
void tcpJacobianPass(const Model& model, Data<S>& data, const VectorA<S>& qd) {
  const int n = model.nq();
  ColumnSums<S> sums;
  for (int a = 0; a < n; ++a)
    for (int r = 0; r < 6; ++r) sums.js[a][r] = S(0), sums.jsdot[a][r] = S(0);
  const Frame& tcp = model.tcp();
  // TCP position: the TCP frame's origin on the last body of the path (the parent comes first).
  S p[3] = {S(tcp.placement.p[0]), S(tcp.placement.p[1]), S(tcp.placement.p[2])};
  for (int j : model.tcp_support) {
    const Joint& joint = model.joints[j];
    withJointKind(data.screw_kind[j], data.axis_aligned[j], [&](auto K, auto aligned) {
      LocalPose<S> W;
      if constexpr (kPlace) {
        const LocalPose<S> X =
            localJointPose<K()>(joint, data.y[j], &data.cos_y[j], &data.sin_y[j]);
        W = composeJoint<K(), aligned()>(data.oMi[joint.parent], X);
        X.store(data.liMi[j]);
        W.store(data.oMi[j]);
      } else {
        W = LocalPose<S>::load(data.oMi[j]);
      }
      addColumn<K()>(joint, W, data, j, qd, sums);
      if (j == tcp.body) {
        const Vec3<S> Rp = v3::rotate<S>(W, tcp.placement.p);
        for (int r = 0; r < 3; ++r) p[r] = Rp[r] + W.p[r];
      }
    });
  }
  S J[kMaxActuators][3];
  S rdot[3] = {S(0), S(0), S(0)};
  for (int a = 0; a < n; ++a) {
    const Vec3<S> rw = v3::cross<S>(p, sums.js[a] + 3);
    for (int r = 0; r < 3; ++r) {
      J[a][r] = sums.js[a][r] - rw[r];
      rdot[r] += J[a][r] * qd[a];
    }
  }
  for (int r = 0; r < 3; ++r) data.p_WT[r] = p[r];
  data.Js.resize(6, n);
  data.Jsdot.resize(6, n);
  data.J.resize(3, n);
  data.Jdot.resize(3, n);
  for (int a = 0; a < n; ++a) {
    const Vec3<S> rdw = v3::cross<S>(rdot, sums.js[a] + 3),
                  rwdot = v3::cross<S>(p, sums.jsdot[a] + 3);
    for (int r = 0; r < 3; ++r) {
      data.J(r, a) = J[a][r];
      data.Jdot(r, a) = sums.jsdot[a][r] - rdw[r] - rwdot[r];
    }
    for (int r = 0; r < 6; ++r) data.Js(r, a) = sums.js[a][r], data.Jsdot(r, a) = sums.jsdot[a][r];
  }
}

}  // namespace

template <class S>
void tcpJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd) {
  tcpJacobianPass<false>(model, data, qd);
}

template <class S>
void placeTcpSupportWithJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd) {
  tcpJacobianPass<true>(model, data, qd);
}

template void tcpJacobian(const Model&, Data<double>&, const VectorA<double>&);
template void tcpJacobian(const Model&, Data<Dual>&, const VectorA<Dual>&);
template void placeTcpSupportWithJacobian(const Model&, Data<double>&, const VectorA<double>&);
template void placeTcpSupportWithJacobian(const Model&, Data<Dual>&, const VectorA<Dual>&);

}  // namespace hdmm
