#include "hdmm/kinematics/forward_kinematics.hpp"

#include "hdmm/model/joint_transform.hpp"
#include "hdmm/model/loop_closure.hpp"
#include "hdmm/spatial/twist.hpp"

namespace hdmm {
namespace {

// kTrig: after closeLoops, whose cos_y and sin_y spare the revolutes their sin and cos.
template <bool kTrig, class S>
void placeBody(const Model& model, Data<S>& data, int i) {
  const Joint& j = model.joints[i];
  withJointKind(data.screw_kind[i], data.axis_aligned[i], [&](auto K, auto aligned) {
    const LocalPose<S> X = localJointPose<K()>(j, data.y[i], kTrig ? &data.cos_y[i] : nullptr,
                                               kTrig ? &data.sin_y[i] : nullptr);
    composeJoint<K(), aligned()>(data.oMi[j.parent], X).store(data.oMi[i]);
    X.store(data.liMi[i]);
  });
}

template <bool kTrig, class S>
void placeBodies(const Model& model, Data<S>& data) {
  for (int i = 1; i < model.nbodies(); ++i) placeBody<kTrig>(model, data, i);
}

template <bool kTrig, class S>
void treeKinematicsImpl(const Model& model, Data<S>& data) {
  placeBodies<kTrig>(model, data);
  data.v[0].setZero();
  data.a[0].setZero();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joints[i];
    withScrewKind(data.screw_kind[i], [&](auto K) {
      data.v[i] = data.liMi[i].actInvMotion(data.v[j.parent]);
      addJointMotion<K()>(j.screw, data.yd[i], data.v[i]);
      data.a[i] = data.liMi[i].actInvMotion(data.a[j.parent]);
      addCrossJointMotion<K()>(data.v[i], j.screw, data.yd[i], data.a[i]);
      addJointMotion<K()>(j.screw, data.ydd[i], data.a[i]);
    });
  }
}

}  // namespace

template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const VectorA<S>& q) {
  const VectorA<S> zero = VectorA<S>::Zero(q.size());
  closeLoops(model, data, q, zero, zero);
  placeBodies<true>(model, data);
}

template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const VectorA<S>& q,
                       const VectorA<S>& qd) {
  closeLoops(model, data, q, qd, VectorA<S>::Zero(q.size()).eval());
  placeBodies<true>(model, data);
}

template <class S>
void forwardKinematics(const Model& model, Data<S>& data, const VectorA<S>& q, const VectorA<S>& qd,
                       const VectorA<S>& qdd) {
  closeLoops(model, data, q, qd, qdd);
  treeKinematicsImpl<true>(model, data);
}

template <class S>
void treeKinematics(const Model& model, Data<S>& data) {
  treeKinematicsImpl<false>(model, data);
}

template <class S>
SE3<S> framePose(const Model& model, const Data<S>& data, int frame) {
  const Frame& f = model.frames[frame];
  return data.oMi[f.body] * f.placement.cast<S>();
}

template void forwardKinematics(const Model&, Data<double>&, const VectorA<double>&);
template void forwardKinematics(const Model&, Data<Dual>&, const VectorA<Dual>&);
template void forwardKinematics(const Model&, Data<double>&, const VectorA<double>&,
                                const VectorA<double>&);
template void forwardKinematics(const Model&, Data<Dual>&, const VectorA<Dual>&,
                                const VectorA<Dual>&);
template void forwardKinematics(const Model&, Data<double>&, const VectorA<double>&,
                                const VectorA<double>&, const VectorA<double>&);
template void forwardKinematics(const Model&, Data<Dual>&, const VectorA<Dual>&,
                                const VectorA<Dual>&, const VectorA<Dual>&);
template void treeKinematics(const Model&, Data<double>&);
template void treeKinematics(const Model&, Data<Dual>&);
template SE3<double> framePose(const Model&, const Data<double>&, int);
template SE3<Dual> framePose(const Model&, const Data<Dual>&, int);

}  // namespace hdmm
