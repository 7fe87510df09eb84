#pragma once
// TCP Jacobian J (TCP linear velocity per actuator velocity) and its time derivative, as in
// Algorithm 1, lines 14-25, of the seed paper, with the loop closure folded into the screws:
//   Js[:,j]       = Ad_{X_W,j} S_j                                        (line 17)
//   dAd_{X_W,j}   = dAd_{X_W,parent} Ad_{X_parent,j} + Ad_{X_W,j} ad_{S_j} yd_j   (line 18)
//   Jsdot[:,j]    = dAd_{X_W,j} S_j                                       (line 19)
// evaluated as Jsdot[:,j] = ad_{V_parent(j)} Js[:,j], V the spatial twist in W (the recursion
// applied to S_j: 6-vectors instead of 6x6 matrices).
// A stroke q_a moves tree joint j at the rate dy_j/dq_a, so the actuator column is
//   Js[:,a] = sum_j Js[:,j] dy_j,  Jsdot[:,a] = sum_j (Jsdot[:,j] dy_j + Js[:,j] ddy_j qd_a).
// Shift to the TCP point r (lines 21-24), for [v; w] twists:
//   J = [I, -[r]] Js,   Jdot = [0, -[J qd]] Js + [I, -[r]] Jsdot.
#include "hdmm/model/data.hpp"

namespace hdmm {

// Needs forwardKinematics (poses and loop closure at the current qd) first.
template <class S>
void tcpJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd);

// The poses of the TCP's support path (Model::tcp_support: liMi, oMi from y, cos_y, sin_y) and
// tcpJacobian in one pass: all that the inverse kinematics needs. Needs only the loop closure
// of the support path at qd (closeLoops); the other bodies keep stale poses.
template <class S>
void placeTcpSupportWithJacobian(const Model& model, Data<S>& data, const VectorA<S>& qd);

}  // namespace hdmm
