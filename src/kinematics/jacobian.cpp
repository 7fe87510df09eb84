#include "hdmm/kinematics/jacobian.hpp"

#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/spatial/twist.hpp"

namespace hdmm {

template <class S>
void tcpJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd) {
  const int n = model.nq();
  data.Js.setZero(6, n);
  data.Jsdot.setZero(6, n);
  // d/dt (Ad_{X_W,j} S_j) = ad_{V_parent} (Ad_{X_W,j} S_j), V_parent the spatial twist of
  // parent(j) in W: the paper's dAd recursion (line 18) applied to S_j, without 6x6 products
  // (its own term Ad ad_{S_j} S_j yd_j vanishes).
  Vector6<S> V = Vector6<S>::Zero();  // tcp_support is a chain: the parent comes first
  for (int j : model.tcp_support) {
    const Joint& joint = model.joints[j];
    const Vector6<S> col = data.oMi[j].actMotion(joint.screw.cast<S>());
    const Vector6<S> coldot = motionCross<S>(V, col);
    V += col * data.yd[j];
    const int a = joint.actuator;
    data.Js.col(a) += col * data.dy[j];
    data.Jsdot.col(a) += coldot * data.dy[j] + col * (data.ddy[j] * qd[a]);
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
