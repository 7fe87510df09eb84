#pragma once
// Joint transform X_{parent,i}(y) = placement_i exp([S_i] y) and the joint's motion S_i y,
// specialised for the screws machines are built from: a revolute about a coordinate axis e_k
// of the joint frame, through its origin (S = [0; e_k]), and a prismatic along one
// (S = [e_k; 0]). Then
//   revolute:  R = R_p Rot_k(y)  (two columns of R_p rotated, no 3x3 product),  p = p_p
//   prismatic: R = R_p,  p = p_p + y R_p e_k
// Every other screw takes the general product placement * expJoint(S, y).
#include <cmath>
#include <type_traits>

#include "hdmm/model/model.hpp"
#include "hdmm/spatial/exp.hpp"
#include "hdmm/spatial/sincos.hpp"
#include "hdmm/spatial/vec3.hpp"

namespace hdmm {

// Index of the single unit entry of a unit coordinate screw (0..2: prismatic along e_k,
// 3..5: revolute about e_{k-3} through the origin), or -1 for any other screw.
inline int unitScrewIndex(const Vector6<double>& screw) {
  int k = -1;
  for (int i = 0; i < 6; ++i) {
    if (screw[i] == 0.0) continue;
    if (screw[i] != 1.0 || k >= 0) return -1;
    k = i;
  }
  return k;
}

// Calls f(std::integral_constant<int, K>) with K = k for a unit coordinate screw and -1
// otherwise, so that the joint's own code is compiled with its axis known.
template <class F>
decltype(auto) withScrewKind(int k, F&& f) {
  switch (k) {
    case 0:
      return f(std::integral_constant<int, 0>{});
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    case 5:
      return f(std::integral_constant<int, 5>{});
    default:
      return f(std::integral_constant<int, -1>{});
  }
}

// A unit-screw joint whose placement keeps its axis: a revolute about e_k whose placement
// rotation is a rotation about e_k too (R = Rot_k(phi + y): e_k's row and column of R exactly
// [0 0 1] in some order), or a prismatic without placement rotation (R = I). Most machine joints
// are built so; their transforms then skip the products with R's exact zeros and ones.
inline bool axisAligned(const Joint& joint, int k) {
  const Matrix3<double>& P = joint.placement.R;
  if (k >= 3) {
    const int ax = k - 3;
    for (int i = 0; i < 3; ++i)
      if (P(ax, i) != (i == ax ? 1.0 : 0.0) || P(i, ax) != (i == ax ? 1.0 : 0.0)) return false;
    return true;
  }
  return k >= 0 && P == Matrix3<double>::Identity();
}

// R x, or R^T x with kTranspose, for the R of joint kind K, axis-aligned or not.
template <int K, bool kAligned, bool kTranspose, class S, class M, class X>
HDMM_ALWAYS_INLINE Vec3<S> jointRotate(const M& R, const X& x) {
  if constexpr (kAligned && K >= 3) {
    constexpr int ax = K - 3, a = (ax + 1) % 3, b = (ax + 2) % 3;
    const auto at = [&](int r, int c) { return kTranspose ? R(c, r) : R(r, c); };
    Vec3<S> out;
    out[ax] = x[ax];
    out[a] = at(a, a) * x[a] + at(a, b) * x[b];
    out[b] = at(b, a) * x[a] + at(b, b) * x[b];
    return out;
  } else if constexpr (kAligned && K >= 0) {
    return {{x[0], x[1], x[2]}};
  } else if constexpr (kTranspose) {
    return v3::rotateT<S>(R, x);
  } else {
    return v3::rotate<S>(R, x);
  }
}

// A pose in local arrays, R(r, c) = R[r][c], for the hot loops: they build one, read it and
// store it to an SE3 once. An SE3 temporary lands on the stack instead, and its mixed-width
// stores and loads defeat store-to-load forwarding: that stall cost more than the products.
template <class S>
struct LocalPose {
  S R[3][3], p[3];
  HDMM_ALWAYS_INLINE const S& operator()(int r, int c) const { return R[r][c]; }
  HDMM_ALWAYS_INLINE static LocalPose load(const SE3<S>& X) {
    LocalPose out;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out.R[r][c] = X.R(r, c);
      out.p[r] = X.p[r];
    }
    return out;
  }
  HDMM_ALWAYS_INLINE void store(SE3<S>& out) const {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out.R(r, c) = R[r][c];
      out.p[r] = p[r];
    }
  }
};

// X_{parent,i}(y) of a joint of kind K; c, s = cos y, sin y of a revolute when known (else
// null, and they are computed).
template <int K, class S>
HDMM_ALWAYS_INLINE LocalPose<S> localJointPose(const Joint& joint, const S& y, const S* c,
                                               const S* s) {
  const Matrix3<double>& P = joint.placement.R;
  const Vector3<double>& pp = joint.placement.p;
  LocalPose<S> X;
  if constexpr (K >= 3) {  // R = R_p Rot_ax(y): Rot e_a -> c e_a + s e_b
    constexpr int ax = K - 3, a = (ax + 1) % 3, b = (ax + 2) % 3;
    S cy, sy;
    if (c)
      cy = *c, sy = *s;
    else
      sinCos(y, sy, cy);
    for (int r = 0; r < 3; ++r) {
      X.R[r][ax] = S(P(r, ax));
      X.R[r][a] = cy * P(r, a) + sy * P(r, b);
      X.R[r][b] = cy * P(r, b) - sy * P(r, a);
      X.p[r] = S(pp[r]);
    }
  } else if constexpr (K >= 0) {  // p = p_p + y R_p e_k
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) X.R[r][col] = S(P(r, col));
      X.p[r] = pp[r] + P(r, K) * y;
    }
  } else {
    const SE3<S> G = joint.placement.cast<S>() * expJoint<S>(joint.screw, y);
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) X.R[r][col] = G.R(r, col);
      X.p[r] = G.p[r];
    }
  }
  return X;
}

// A X for X the transform of a joint of kind K, skipping X's exact zeros and ones when it is
// axis-aligned.
template <int K, bool kAligned, class S>
HDMM_ALWAYS_INLINE LocalPose<S> composeJoint(const SE3<S>& A_, const LocalPose<S>& X) {
  const Matrix3<S>& A = A_.R;
  LocalPose<S> out;
  for (int r = 0; r < 3; ++r) {
    out.p[r] = A(r, 0) * X.p[0] + A(r, 1) * X.p[1] + A(r, 2) * X.p[2] + A_.p[r];
    if constexpr (kAligned && K >= 3) {  // X's axis row and column are e_ax
      constexpr int ax = K - 3, a = (ax + 1) % 3, b = (ax + 2) % 3;
      out.R[r][ax] = A(r, ax);
      out.R[r][a] = A(r, a) * X.R[a][a] + A(r, b) * X.R[b][a];
      out.R[r][b] = A(r, a) * X.R[a][b] + A(r, b) * X.R[b][b];
    } else if constexpr (kAligned && K >= 0) {  // R = I
      for (int col = 0; col < 3; ++col) out.R[r][col] = A(r, col);
    } else {
      for (int col = 0; col < 3; ++col)
        out.R[r][col] = A(r, 0) * X.R[0][col] + A(r, 1) * X.R[1][col] + A(r, 2) * X.R[2][col];
    }
  }
  return out;
}

// Calls f(K, std::bool_constant<aligned>) (axisAligned, cached in Data::axis_aligned).
template <class F>
decltype(auto) withJointKind(int k, bool aligned, F&& f) {
  return withScrewKind(
      k, [&](auto K) { return aligned ? f(K, std::true_type{}) : f(K, std::false_type{}); });
}

// out += S y (a twist or acceleration in the joint's frame).
template <int K, class S>
void addJointMotion(const Vector6<double>& screw, const S& y, Vector6<S>& out) {
  if constexpr (K >= 0) {
    out[K] += y;
  } else {
    for (int i = 0; i < 6; ++i) out[i] += screw[i] * y;
  }
}

// out += V × (S y), the bracket of a twist with the joint motion (Coriolis term of a_i):
// [w × v_J + v × w_J; w × w_J] (spatial/twist.hpp).
template <int K, class S>
void addCrossJointMotion(const Vector6<S>& V, const Vector6<double>& screw, const S& y,
                         Vector6<S>& out) {
  if constexpr (K >= 0) {
    // x × (y e_c) = y (x_b e_a - x_a e_b), with (c, a, b) a cyclic order of the axes.
    constexpr int c = K % 3, a = (c + 1) % 3, b = (c + 2) % 3;
    constexpr int from = K >= 3 ? 0 : 3;  // v × w_J for a revolute, w × v_J for a prismatic
    out[a] += y * V[from + b];
    out[b] -= y * V[from + a];
    if constexpr (K >= 3) {
      out[3 + a] += y * V[3 + b];
      out[3 + b] -= y * V[3 + a];
    }
  } else {
    Vector6<S> vJ = Vector6<S>::Zero();
    addJointMotion<K>(screw, y, vJ);
    const Vector3<S> w = V.template tail<3>();
    out.template head<3>() +=
        w.cross(vJ.template head<3>()) + V.template head<3>().cross(vJ.template tail<3>());
    out.template tail<3>() += w.cross(vJ.template tail<3>());
  }
}

// S^T F: the joint force of the wrench F.
template <int K, class S>
S jointForce(const Vector6<double>& screw, const Vector6<S>& F) {
  if constexpr (K >= 0) {
    return F[K];
  } else {
    S out = screw[0] * F[0];
    for (int i = 1; i < 6; ++i) out += screw[i] * F[i];
    return out;
  }
}

template <class S>
S jointForce(const Vector6<double>& screw, const Vector6<S>& F) {
  return withScrewKind(unitScrewIndex(screw), [&](auto K) { return jointForce<K()>(screw, F); });
}

}  // namespace hdmm
