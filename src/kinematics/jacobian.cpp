#include "hdmm/kinematics/jacobian.hpp"

#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/model/joint_transform.hpp"

namespace hdmm {

template <class S>
void tcpJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd) {
  const int n = model.nq();
  data.Js.setZero(6, n);
  data.Jsdot.setZero(6, n);
  // d/dt (Ad_{X_W,j} S_j) = ad_{V_parent} (Ad_{X_W,j} S_j), V_parent the spatial twist of
  // parent(j) in W: the paper's dAd recursion (line 18) applied to S_j, without 6x6 products
  // (its own term Ad ad_{S_j} S_j yd_j vanishes).
  // On 3-vector halves: col = [v; w], V = [vV; wV], coldot = [wV × v + vV × w; wV × w].
  Vector3<S> vV = Vector3<S>::Zero(), wV = Vector3<S>::Zero();  // the parent comes first
  for (int j : model.tcp_support) {
    const Joint& joint = model.joints[j];
    const SE3<S>& X = data.oMi[j];
    Vector3<S> v, w;
    const int k = data.screw_kind[j];
    if (k >= 3) {  // a revolute about the body frame's axis e_c through its origin
      w = X.R.col(k - 3);
      v = X.p.cross(w);
    } else if (k >= 0) {
      v = X.R.col(k);
      w.setZero();
    } else {
      const Vector6<S> col = X.actMotion(joint.screw.cast<S>());
      v = col.template head<3>(), w = col.template tail<3>();
    }
    const Vector3<S> vdot = wV.cross(v) + vV.cross(w), wdot = wV.cross(w);
    const S& yd = data.yd[j];
    vV += v * yd;
    wV += w * yd;
    const int a = joint.actuator;
    const S& dy = data.dy[j];
    const S ddq = data.ddy[j] * qd[a];
    for (int r = 0; r < 3; ++r) {
      data.Js(r, a) += v[r] * dy;
      data.Js(r + 3, a) += w[r] * dy;
      data.Jsdot(r, a) += vdot[r] * dy + v[r] * ddq;
      data.Jsdot(r + 3, a) += wdot[r] * dy + w[r] * ddq;
    }
  }
  data.p_WT = framePose(model, data, model.tcp_frame).p;
  const Vector3<S>& r = data.p_WT;
  for (int a = 0; a < n; ++a) {
    const Vector3<S> w = data.Js.col(a).template tail<3>();
    data.J.col(a) = data.Js.col(a).template head<3>() - r.cross(w);
  }
  const Vector3<S> rdot = data.J * qd;
  for (int a = 0; a < n; ++a) {
    const Vector3<S> w = data.Js.col(a).template tail<3>();
    const Vector3<S> wdot = data.Jsdot.col(a).template tail<3>();
    data.Jdot.col(a) = -rdot.cross(w) + data.Jsdot.col(a).template head<3>() - r.cross(wdot);
  }
}

template void tcpJacobian(const Model&, Data<double>&, const VectorA<double>&);
template void tcpJacobian(const Model&, Data<Dual>&, const VectorA<Dual>&);

}  // namespace hdmm
