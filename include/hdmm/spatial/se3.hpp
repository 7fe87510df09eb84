#pragma once
// Rigid transform X_AB = (R_AB, p_AB_A): the pose of frame B in frame A (Drake notation).
// Twists are [v; w] and wrenches [f; n], both with the linear part first (the paper's
// Algorithm 1, line 22, and Pinocchio). A twist expressed in B maps to A by Ad_X:
//   w_A = R w_B,  v_A = R v_B + p × (R w_B)          (Lynch & Park, eq. 3.83)
// and a wrench by the dual map Ad_X^{-T}:
//   f_A = R f_B,  n_A = R n_B + p × (R f_B).
#include "hdmm/spatial/skew.hpp"

namespace hdmm {

template <class S>
struct SE3 {
  Matrix3<S> R = Matrix3<S>::Identity();
  Vector3<S> p = Vector3<S>::Zero();

  static SE3 Identity() { return SE3{}; }

  SE3 operator*(const SE3& b) const {  // per component, as the actions below
    SE3 out;
    for (int c = 0; c < 3; ++c) rotate(b.R.data() + 3 * c, out.R.data() + 3 * c);
    rotate(b.p.data(), out.p.data());
    for (int r = 0; r < 3; ++r) out.p[r] += p[r];
    return out;
  }
  SE3 inverse() const { return SE3{R.transpose(), -(R.transpose() * p)}; }

  Vector3<S> act(const Vector3<S>& x) const { return R * x + p; }
  Vector3<S> actInv(const Vector3<S>& x) const { return R.transpose() * (x - p); }

  // The four actions below are written per component: they are the inner loops of the
  // recursive algorithms, and Eigen's expressions on 3-blocks of 6-vectors compile poorly.
  Vector6<S> actMotion(const Vector6<S>& V) const {
    Vector6<S> out;
    rotate(V.data() + 3, out.data() + 3);
    rotate(V.data(), out.data());
    addCross(p.data(), out.data() + 3, out.data());
    return out;
  }
  Vector6<S> actInvMotion(const Vector6<S>& V) const {
    Vector6<S> out;
    S u[3] = {V[0], V[1], V[2]};
    subCross(p.data(), V.data() + 3, u);
    rotateInv(V.data() + 3, out.data() + 3);
    rotateInv(u, out.data());
    return out;
  }
  Vector6<S> actForce(const Vector6<S>& F) const {
    Vector6<S> out;
    rotate(F.data(), out.data());
    rotate(F.data() + 3, out.data() + 3);
    addCross(p.data(), out.data(), out.data() + 3);
    return out;
  }
  Vector6<S> actInvForce(const Vector6<S>& F) const {
    Vector6<S> out;
    S u[3] = {F[3], F[4], F[5]};
    subCross(p.data(), F.data(), u);
    rotateInv(F.data(), out.data());
    rotateInv(u, out.data() + 3);
    return out;
  }

  // Ad_X = [R, [p]R; 0, R] (6x6 action on [v; w]).
  Matrix6<S> Ad() const {
    Matrix6<S> m;
    m.template topLeftCorner<3, 3>() = R;
    m.template topRightCorner<3, 3>() = skew<S>(p) * R;
    m.template bottomLeftCorner<3, 3>().setZero();
    m.template bottomRightCorner<3, 3>() = R;
    return m;
  }

  Eigen::Matrix<S, 4, 4> homogeneous() const {
    Eigen::Matrix<S, 4, 4> m = Eigen::Matrix<S, 4, 4>::Identity();
    m.template topLeftCorner<3, 3>() = R;
    m.template topRightCorner<3, 1>() = p;
    return m;
  }

  template <class T>
  SE3<T> cast() const {
    return SE3<T>{R.template cast<T>(), p.template cast<T>()};
  }

 private:
  void rotate(const S* x, S* out) const {  // out = R x
    for (int r = 0; r < 3; ++r) out[r] = R(r, 0) * x[0] + R(r, 1) * x[1] + R(r, 2) * x[2];
  }
  void rotateInv(const S* x, S* out) const {  // out = R^T x
    for (int c = 0; c < 3; ++c) out[c] = R(0, c) * x[0] + R(1, c) * x[1] + R(2, c) * x[2];
  }
  static void addCross(const S* a, const S* b, S* out) {  // out += a × b
    out[0] += a[1] * b[2] - a[2] * b[1];
    out[1] += a[2] * b[0] - a[0] * b[2];
    out[2] += a[0] * b[1] - a[1] * b[0];
  }
  static void subCross(const S* a, const S* b, S* out) {  // out -= a × b
    out[0] -= a[1] * b[2] - a[2] * b[1];
    out[1] -= a[2] * b[0] - a[0] * b[2];
    out[2] -= a[0] * b[1] - a[1] * b[0];
  }
};

using SE3d = SE3<double>;

}  // namespace hdmm
