#pragma once
// Forward kinematics of the spanning tree from the actuator state:
//   X_{W,i} = X_{W,parent} * placement_i * exp([S_i] y_i)
//   v_i = X_{parent,i}^{-1} v_parent + S_i yd_i
//   a_i = X_{parent,i}^{-1} a_parent + S_i ydd_i + v_i × S_i yd_i   (Featherstone, eq. 5.7)
// Twists and accelerations are in body coordinates; a_i is the spatial acceleration.
#include "hdmm/model/data.hpp"

namespace hdmm {

// Poses only (loop closure at zero velocity).
template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const VectorA<S>& q);
// Poses, and the loop-closure rates yd at qd (what tcpJacobian needs).
template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const VectorA<S>& q,
                       const VectorA<S>& qd);
// Loop closure (at qd) and poses of the TCP's support path only (Model::tcp_support): all that
// tcpJacobian needs, for the inverse kinematics. The other bodies keep stale poses; their loops
// are closed too (y, loops_closed) with close_all_loops, else loops_closed reports the support
// path's loops alone and the support path's loop angles y are not computed (closeLoops with
// angles false: the poses need only their cos and sin).
template <class S>
void tcpKinematics(const Model& model, Data<S>& data, const VectorA<S>& q, const VectorA<S>& qd,
                   bool close_all_loops = false);
// Poses, twists and spatial accelerations.
template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const VectorA<S>& q, const VectorA<S>& qd,
                       const VectorA<S>& qdd);

// Poses, twists and accelerations from the tree coordinates already in data.y, yd, ydd.
template <class S>
void treeKinematics(const Model& model, Data<S>& data);

// X_{W,frame} after forwardKinematics.
template <class S>
SE3<S> framePose(const Model& model, const Data<S>& data, int frame);

}  // namespace hdmm
