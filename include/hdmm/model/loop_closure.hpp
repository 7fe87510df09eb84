#pragma once
// Closed-form loop closure of a linear actuator pinned across a revolute joint.
// In the plane normal to the joint axis, J (axis), A (base pin) and B (rod-end pin) form a
// triangle with fixed sides r_a = |JA|, r_b = |JB| and the pin-to-pin length l = q + l0:
//   cos psi  = (r_a^2 + r_b^2 - l^2) / (2 r_a r_b)     interior angle at J
//   cos beta = (r_a^2 + l^2 - r_b^2) / (2 r_a l)       interior angle at A
// Each tree coordinate is a scalar function of one stroke; its first and second derivatives
// give the loop-closure Jacobian G = dy/dq and the term d2y/dq2 qdot^2 of ydd = G qdd + ...
// (Featherstone, Rigid Body Dynamics Algorithms, ch. 8).
#include "hdmm/model/data.hpp"

namespace hdmm {

template <class S>
struct Jet {
  S value, d1, d2;           // f(l), f'(l), f''(l)
  S cos = S(1), sin = S(0);  // cos f, sin f for the angles, from the triangle (no acos, sincos)
};

// Valid for |cos| < 1 (a proper triangle); `valid` is cleared otherwise and the result clamped.
template <class S>
Jet<S> linkAngle(const LoopTriangle& tri, const S& l, bool& valid);
template <class S>
Jet<S> barrelAngle(const LoopTriangle& tri, const S& l, bool& valid);
// l(theta) = sqrt(r_a^2 + r_b^2 - 2 r_a r_b cos(sigma (theta - theta_base))), the inverse map.
double pinLength(const LoopTriangle& tri, double theta_rad);

// y, yd, ydd, dy, ddy of every tree joint from the actuator state (q, qd, qdd), and cos_y,
// sin_y of the revolute ones.
template <class S>
void closeLoops(const Model& model, Data<S>& data, const VectorA<S>& q, const VectorA<S>& qd,
                const VectorA<S>& qdd);
// The same for the listed joints only (e.g. Model::tcp_support, what the TCP Jacobian needs);
// loops_closed then reports their loops alone, and the other joints keep their values.
// angles false: y of the loop angles about a coordinate axis is not computed (poses need only
// their cos_y, sin_y; the acos is most of the cost) and keeps its old value.
template <class S>
void closeLoops(const Model& model, Data<S>& data, const std::vector<int>& joints,
                const VectorA<S>& q, const VectorA<S>& qd, const VectorA<S>& qdd,
                bool angles = true);

}  // namespace hdmm
