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
