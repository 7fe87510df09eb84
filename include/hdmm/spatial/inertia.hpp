#pragma once
// Rigid-body spatial inertia about a frame's origin, stored as (m, h = m c, I_O) with
// I_O = I_C - m [c]^2 (parallel axis). Acting on a twist [v; w] it gives the momentum
//   [m v - h × w;  I_O w + h × v]                   (Featherstone, eq. 2.63, [v; w] order)
#include "hdmm/spatial/se3.hpp"

namespace hdmm {

template <class S>
struct SpatialInertia {
  S mass = S(0);
  Vector3<S> h = Vector3<S>::Zero();    // first mass moment m c
  Matrix3<S> I_O = Matrix3<S>::Zero();  // rotational inertia about the frame origin

  // From the mass, the COM c and the inertia tensor I_C about the COM, all in this frame.
  static SpatialInertia fromMassComInertia(const S& m, const Vector3<S>& c, const Matrix3<S>& I_C) {
    const Matrix3<S> cx = skew<S>(c);
    return SpatialInertia{m, m * c, I_C - m * cx * cx};
  }
  // I_O = -m [c]^2 = m (|c|^2 1 - c c^T).
  static SpatialInertia pointMass(const S& m, const Vector3<S>& c) {
    const Vector3<S> h = m * c;
    Matrix3<S> I_O = -(h * c.transpose());
    I_O.diagonal().array() += h.dot(c);
    return SpatialInertia{m, h, I_O};
  }

  Vector3<S> com() const { return h / mass; }

  Vector6<S> momentum(const Vector6<S>& V) const {
    const auto v = V.template head<3>(), w = V.template tail<3>();
    Vector6<S> out;
    out.template head<3>() = mass * v - h.cross(w);
    out.template tail<3>() = I_O * w + h.cross(v);
    return out;
  }

  S kineticEnergy(const Vector6<S>& V) const { return S(0.5) * V.dot(momentum(V)); }

  SpatialInertia operator+(const SpatialInertia& o) const {
    return SpatialInertia{mass + o.mass, h + o.h, I_O + o.I_O};
  }

  // The same body with its inertia expressed in frame A, given X_AB (this is in B).
  SpatialInertia expressedIn(const SE3<S>& X_AB) const {
    if (value(mass) == 0.0) return SpatialInertia{};
    const Vector3<S> c_B = com();
    const Matrix3<S> cx = skew<S>(c_B);
    const Matrix3<S> I_C = I_O + mass * cx * cx;
    return fromMassComInertia(mass, X_AB.act(c_B), X_AB.R * I_C * X_AB.R.transpose());
  }

  Matrix6<S> matrix() const {
    Matrix6<S> M;
    const Matrix3<S> hx = skew<S>(h);
    M.template topLeftCorner<3, 3>() = mass * Matrix3<S>::Identity();
    M.template topRightCorner<3, 3>() = -hx;
    M.template bottomLeftCorner<3, 3>() = hx;
    M.template bottomRightCorner<3, 3>() = I_O;
    return M;
  }

  template <class T>
  SpatialInertia<T> cast() const {
    return SpatialInertia<T>{T(mass), h.template cast<T>(), I_O.template cast<T>()};
  }
};

}  // namespace hdmm
