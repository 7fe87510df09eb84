#include "hdmm/dynamics/rnea.hpp"

#include "hdmm/model/joint_transform.hpp"
#include "hdmm/model/loop_closure.hpp"
#include "hdmm/spatial/twist.hpp"

namespace hdmm {
namespace {

// f = I a + v ×* (I v) for I = (m, h, I_O) (spatial/inertia.hpp), on 3-vector halves:
//   I [v; w] = [m v - h × w;  I_O w + h × v],   [v; w] ×* [f; n] = [w × f;  w × n + v × f].
template <class S>
void bodyWrench(const SpatialInertia<S>& I, const Vector3<S>& a, const Vector3<S>& al,
                const Vector3<S>& v, const Vector3<S>& w, Vector6<S>& out) {
  const Vector3<S> pv = I.mass * v - I.h.cross(w), Lv = I.I_O * w + I.h.cross(v);
  out.template head<3>() = I.mass * a - I.h.cross(al) + w.cross(pv);
  out.template tail<3>() = I.I_O * al + I.h.cross(a) + w.cross(Lv) + v.cross(pv);
}

template <class S>
void bodyWrench(const SpatialInertia<S>& I, const Vector6<S>& A, const Vector6<S>& V,
                Vector6<S>& out) {
  bodyWrench<S>(I, A.template head<3>(), A.template tail<3>(), V.template head<3>(),
                V.template tail<3>(), out);
}

// v_i, a_i - g and f_i of body i from its parent's, K = unitScrewIndex of its joint; on
// 3-vector locals, stored once (mixing 3-wide scalar and 2-wide packet access of the same
// 6-vectors stalls store forwarding).
template <int K, class S>
void forwardBody(const Model& model, Data<S>& data, int i, const S& payload_kg) {
  const Joint& j = model.joints[i];
  const SE3<S>& X = data.liMi[i] = jointTransform<K>(j, data.y[i]);
  const Matrix3<S>& R = X.R;
  const Vector6<S>& Vp = data.v[j.parent];
  const Vector6<S>& Ap = data.a_g[j.parent];
  Vector3<S> w = R.transpose() * Vp.template tail<3>();
  Vector3<S> v = R.transpose() * (Vp.template head<3>() - X.p.cross(Vp.template tail<3>()));
  Vector3<S> al = R.transpose() * Ap.template tail<3>();
  Vector3<S> a = R.transpose() * (Ap.template head<3>() - X.p.cross(Ap.template tail<3>()));
  const S& yd = data.yd[i];
  const S& ydd = data.ydd[i];
  if constexpr (K >= 3) {  // revolute about e_c: w += yd e_c, a += v × yd e_c, al += w × yd e_c
    constexpr int c = K - 3, p = (c + 1) % 3, q = (c + 2) % 3;
    w[c] += yd;
    a[p] += yd * v[q];
    a[q] -= yd * v[p];
    al[p] += yd * w[q];
    al[q] -= yd * w[p];
    al[c] += ydd;
  } else if constexpr (K >= 0) {  // prismatic along e_c: v += yd e_c, a += w × yd e_c
    constexpr int c = K, p = (c + 1) % 3, q = (c + 2) % 3;
    v[c] += yd;
    a[p] += yd * w[q];
    a[q] -= yd * w[p];
    a[c] += ydd;
  } else {
    Vector6<S> V, A;
    V << v, w;
    A << a, al;
    addJointMotion<K>(j.screw, yd, V);
    addCrossJointMotion<K>(V, j.screw, yd, A);
    addJointMotion<K>(j.screw, ydd, A);
    v = V.template head<3>(), w = V.template tail<3>();
    a = A.template head<3>(), al = A.template tail<3>();
  }
  for (int r = 0; r < 3; ++r) {
    data.v[i][r] = v[r], data.v[i][r + 3] = w[r];
    data.a_g[i][r] = a[r], data.a_g[i][r + 3] = al[r];
  }
  if (i == model.tcp().body) {
    bodyWrench(model.inertias[i].cast<S>() + payloadInertia(model, payload_kg), a, al, v, w,
               data.f[i]);
  } else if constexpr (std::is_same_v<S, double>) {
    bodyWrench(model.inertias[i], a, al, v, w, data.f[i]);
  } else {
    bodyWrench(model.inertias[i].cast<S>(), a, al, v, w, data.f[i]);
  }
}

// Both passes in local frames, from data.y, yd, ydd: no world poses. Body 0 is the world, so
// gravity enters as its acceleration a_0 = [-g; 0] and reaches body i through the X_{parent,i}.
template <class S>
void rneaPasses(const Model& model, Data<S>& data, const S& payload_kg) {
  data.v[0].setZero();
  data.a_g[0].setZero();
  for (int r = 0; r < 3; ++r) data.a_g[0][r] = S(-model.gravity_W[r]);
  for (int i = 1; i < model.nbodies(); ++i)
    withScrewKind(unitScrewIndex(model.joints[i].screw),
                  [&](auto K) { forwardBody<K()>(model, data, i, payload_kg); });
  for (int i = model.nbodies() - 1; i > 0; --i) {
    const Joint& j = model.joints[i];
    data.tau[i] = jointForce(j.screw, data.f[i]);
    if (j.parent > 0) data.f[j.parent] += data.liMi[i].actForce(data.f[i]);
  }
}

bool derivativeFree(const VectorA<Dual>& x) {
  for (int i = 0; i < x.size(); ++i)
    if (x[i].derivatives()[0] != 0.0) return false;
  return true;
}

// rnea<Dual> when only the payload m carries a derivative: the kinematics run in double, in
// data.plain[0]; tau is affine in m, and d tau/dm comes from the payload's own wrench carried
// down the TCP's support path (the other bodies' wrenches do not depend on m).
void rneaPayloadDual(const Model& model, Data<Dual>& data, const VectorA<Dual>& q,
                     const VectorA<Dual>& qd, const VectorA<Dual>& qdd, const Dual& payload_kg) {
  Data<double>& p = data.plain[0];
  const int n = model.nq();
  VectorA<double> qv(n), qdv(n), qddv(n);
  for (int a = 0; a < n; ++a)
    qv[a] = q[a].value(), qdv[a] = qd[a].value(), qddv[a] = qdd[a].value();
  closeLoops(model, p, qv, qdv, qddv);
  rneaPasses(model, p, payload_kg.value());

  const int tcp_body = model.tcp().body;
  const Eigen::Matrix<double, 1, 1> dm = payload_kg.derivatives();
  Vector6<double> df;
  bodyWrench(payloadInertia(model, dm[0]), p.a_g[tcp_body], p.v[tcp_body], df);
  for (int i = 1; i < model.nbodies(); ++i)
    data.tau[i] = Dual(p.tau[i], Eigen::Matrix<double, 1, 1>::Zero());
  for (int i = tcp_body; i > 0; i = model.joints[i].parent) {
    const Joint& j = model.joints[i];
    data.tau[i].derivatives()[0] = jointForce(j.screw, df);
    df = p.liMi[i].actForce(df);
  }
  const Eigen::Matrix<double, 1, 1> zero = Eigen::Matrix<double, 1, 1>::Zero();
  for (int i = 1; i < model.nbodies(); ++i) {
    data.y[i] = Dual(p.y[i], zero);
    data.yd[i] = Dual(p.yd[i], zero);
    data.ydd[i] = Dual(p.ydd[i], zero);
    data.dy[i] = Dual(p.dy[i], zero);
    data.ddy[i] = Dual(p.ddy[i], zero);
  }
  data.loops_closed = p.loops_closed;
  data.open_loop_actuator = p.open_loop_actuator;
}

}  // namespace

template <class S>
SpatialInertia<S> payloadInertia(const Model& model, const S& payload_kg) {
  const Frame& tcp = model.tcp();
  const Vector3<double> c = tcp.placement.act(model.payload_offset_m);
  return SpatialInertia<S>::pointMass(payload_kg, c.cast<S>());
}

template <class S>
void rnea(const Model& model, Data<S>& data, const VectorA<S>& q, const VectorA<S>& qd,
          const VectorA<S>& qdd, const S& payload_kg) {
  if constexpr (std::is_same_v<S, Dual>) {
    if (derivativeFree(q) && derivativeFree(qd) && derivativeFree(qdd)) {
      rneaPayloadDual(model, data, q, qd, qdd, payload_kg);
      projectToActuators(model, data);
      return;
    }
  }
  closeLoops(model, data, q, qd, qdd);
  treeRnea(model, data, payload_kg);
  projectToActuators(model, data);
}

template <class S>
void treeRnea(const Model& model, Data<S>& data, const S& payload_kg) {
  rneaPasses(model, data, payload_kg);
}

template <class S>
void projectToActuators(const Model& model, Data<S>& data) {
  data.actuator_force.setZero(model.nq());
  for (int j = 1; j < model.nbodies(); ++j)
    data.actuator_force[model.joints[j].actuator] += data.dy[j] * data.tau[j];
}

template SpatialInertia<double> payloadInertia(const Model&, const double&);
template SpatialInertia<Dual> payloadInertia(const Model&, const Dual&);
template void rnea(const Model&, Data<double>&, const VectorA<double>&, const VectorA<double>&,
                   const VectorA<double>&, const double&);
template void rnea(const Model&, Data<Dual>&, const VectorA<Dual>&, const VectorA<Dual>&,
                   const VectorA<Dual>&, const Dual&);
template void treeRnea(const Model&, Data<double>&, const double&);
template void treeRnea(const Model&, Data<Dual>&, const Dual&);
template void projectToActuators(const Model&, Data<double>&);
template void projectToActuators(const Model&, Data<Dual>&);

}  // namespace hdmm
