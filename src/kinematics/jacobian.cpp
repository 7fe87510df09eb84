#include "hdmm/kinematics/jacobian.hpp"

#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/model/joint_transform.hpp"
#include "hdmm/spatial/vec3.hpp"

namespace hdmm {

template <class S>
void tcpJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd) {
  const int n = model.nq();
  // The columns are accumulated in local arrays and stored once: stores into Data's matrices
  // inside the loops may alias every operand, and gcc then reloads them all.
  S js[kMaxActuators][6], jsdot[kMaxActuators][6];
  for (int a = 0; a < n; ++a)
    for (int r = 0; r < 6; ++r) js[a][r] = S(0), jsdot[a][r] = S(0);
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
      v = v3::cross<S>(X.p, w);
    } else if (k >= 0) {
      v = X.R.col(k);
      w.setZero();
    } else {
      const Vector6<S> col = X.actMotion(joint.screw.cast<S>());
      v = col.template head<3>(), w = col.template tail<3>();
    }
    const Vector3<S> wVv = v3::cross<S>(wV, v), vVw = v3::cross<S>(vV, w),
                     wdot = v3::cross<S>(wV, w);
    const S yd = data.yd[j];
    const int a = joint.actuator;
    const S dy = data.dy[j];
    const S ddq = data.ddy[j] * qd[a];
    for (int r = 0; r < 3; ++r) {
      vV[r] += v[r] * yd;
      wV[r] += w[r] * yd;
      js[a][r] += v[r] * dy;
      js[a][r + 3] += w[r] * dy;
      jsdot[a][r] += (wVv[r] + vVw[r]) * dy + v[r] * ddq;
      jsdot[a][r + 3] += wdot[r] * dy + w[r] * ddq;
    }
  }
  const Frame& tcp = model.tcp();
  const SE3<S>& X = data.oMi[tcp.body];
  const Vector3<S> Rp = v3::rotate<S>(X.R, tcp.placement.p);
  Vector3<S> p;
  for (int r = 0; r < 3; ++r) p[r] = Rp[r] + X.p[r];
  S J[kMaxActuators][3];
  Vector3<S> rdot = Vector3<S>::Zero();
  for (int a = 0; a < n; ++a) {
    const Vector3<S> rw = v3::cross<S>(p, js[a] + 3);
    for (int r = 0; r < 3; ++r) {
      J[a][r] = js[a][r] - rw[r];
      rdot[r] += J[a][r] * qd[a];
    }
  }
  data.p_WT = p;
  data.Js.resize(6, n);
  data.Jsdot.resize(6, n);
  data.J.resize(3, n);
  data.Jdot.resize(3, n);
  for (int a = 0; a < n; ++a) {
    const Vector3<S> rdw = v3::cross<S>(rdot, js[a] + 3), rwdot = v3::cross<S>(p, jsdot[a] + 3);
    for (int r = 0; r < 3; ++r) {
      data.J(r, a) = J[a][r];
      data.Jdot(r, a) = jsdot[a][r] - rdw[r] - rwdot[r];
    }
    for (int r = 0; r < 6; ++r) data.Js(r, a) = js[a][r], data.Jsdot(r, a) = jsdot[a][r];
  }
}

template void tcpJacobian(const Model&, Data<double>&, const VectorA<double>&);
template void tcpJacobian(const Model&, Data<Dual>&, const VectorA<Dual>&);

}  // namespace hdmm
