// The optimised recursions against the generic ones they replaced, on the reference machine with
// actuator bodies (a branching tree of 7 bodies): the RNEA in body frames against the world-frame
// RNEA (gravity through X_{W,i}, 6x6 inertias), rnea<Dual> with derivative-free kinematics against
// the all-Dual recursion, and the TCP Jacobian derivative against the 6x6 dAd recursion of the
// paper (Algorithm 1, line 18), and the RNEA on the CLIK sample's loop closure against rnea<Dual>
// closing the loops itself, and the axis-aligned joint transforms and coordinate-axis screws
// against the general code.
// Same physics, other rounding: tolerance 1e-12 relative.
#include <gtest/gtest.h>

#include <algorithm>

#include "hdmm/dynamics/rnea.hpp"
#include "hdmm/io/trajectory_config.hpp"
#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/kinematics/inverse_differential_kinematics.hpp"
#include "hdmm/kinematics/jacobian.hpp"
#include "hdmm/model/loop_closure.hpp"
#include "hdmm/spatial/twist.hpp"
#include "reference_machine.hpp"

namespace hdmm {
namespace {

constexpr double kTol = 1e-12;
constexpr int kSamples = 300;

double relDiff(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1.0); }

// Strokes within the joint limits, rates and accelerations of the sizes the spiral reaches.
struct State {
  VectorA<double> q, qd, qdd;
};
State randomState(const Model& model, std::mt19937& rng) {
  State s{test::randomStrokes(model, rng), test::randomVector(3, rng, 0.3), {}};
  s.qdd = test::randomVector(3, rng, 2.0);
  return s;
}

// The previous treeRnea: world poses from forwardKinematics, gravity as a_i - X_{W,i}^-1 g,
// wrenches from the 6x6 inertia matrix.
std::vector<double> worldFrameRnea(const Model& model, Data<double>& data, const VectorA<double>& q,
                                   const VectorA<double>& qd, const VectorA<double>& qdd,
                                   double payload) {
  forwardKinematics(model, data, q, qd, qdd);
  Vector6<double> a0 = Vector6<double>::Zero();
  a0.head<3>() = -model.gravity_W;
  std::vector<Vector6<double>> f(model.nbodies());
  for (int i = 1; i < model.nbodies(); ++i) {
    SpatialInertia<double> I = model.inertias[i];
    if (i == model.tcp().body) I = I + payloadInertia(model, payload);
    const Matrix6<double> M = I.matrix();
    const Vector6<double> a = data.a[i] + data.oMi[i].actInvMotion(a0);
    f[i] = M * a + forceCross<double>(data.v[i], M * data.v[i]);
  }
  std::vector<double> tau(model.nbodies(), 0.0);
  for (int i = model.nbodies() - 1; i > 0; --i) {
    const Joint& j = model.joints[i];
    tau[i] = j.screw.dot(f[i]);
    if (j.parent > 0) f[j.parent] += data.liMi[i].Ad().transpose().inverse() * f[i];
  }
  return tau;
}

TEST(FastPaths, BodyFrameRneaEqualsWorldFrameRnea) {
  const Model model = test::referenceModel();
  ASSERT_GT(model.nbodies(), 4);  // with actuator bodies
  Data<double> data(model), ref(model);
  std::mt19937 rng(17);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const auto [q, qd, qdd] = randomState(model, rng);
    rnea(model, data, q, qd, qdd, 150.0);
    const std::vector<double> tau = worldFrameRnea(model, ref, q, qd, qdd, 150.0);
    for (int i = 1; i < model.nbodies(); ++i) worst = std::max(worst, relDiff(data.tau[i], tau[i]));
  }
  EXPECT_LT(worst, kTol);
}

TEST(FastPaths, PayloadDualRneaEqualsAllDualRnea) {
  const Model model = test::referenceModel();
  Data<Dual> fast(model), generic(model);
  std::mt19937 rng(19);
  const VectorA<double> none = VectorA<double>::Zero(3);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const VectorA<Dual> q = test::withRate(test::randomStrokes(model, rng), none);
    const VectorA<Dual> qd = test::withRate(test::randomVector(3, rng, 0.3), none);
    const VectorA<Dual> qdd = test::withRate(test::randomVector(3, rng, 2.0), none);
    const Dual payload(120.0, Eigen::Matrix<double, 1, 1>(1.0));
    rnea(model, fast, q, qd, qdd, payload);  // derivative-free kinematics: the double path
    closeLoops(model, generic, q, qd, qdd);  // the all-Dual recursion
    treeRnea(model, generic, payload);
    projectToActuators(model, generic);
    for (int a = 0; a < 3; ++a) {
      const Dual& f = fast.actuator_force[a];
      const Dual& g = generic.actuator_force[a];
      worst = std::max(
          {worst, relDiff(f.value(), g.value()), relDiff(f.derivatives()[0], g.derivatives()[0])});
    }
  }
  EXPECT_LT(worst, kTol);
}

// Jsdot by the paper's recursion dAd_j = dAd_parent Ad_{X_parent,j} + Ad_{X_W,j} ad_{S_j} yd_j.
TEST(FastPaths, JacobianDerivativeEqualsSixBySixRecursion) {
  const Model model = test::referenceModel();
  Data<double> data(model);
  std::mt19937 rng(23);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const VectorA<double> q = test::randomStrokes(model, rng);
    const VectorA<double> qd = test::randomVector(3, rng, 0.3);
    forwardKinematics(model, data, q, qd);
    tcpJacobian(model, data, qd);
    Matrix6A<double> Js = Matrix6A<double>::Zero(6, 3), Jsdot = Matrix6A<double>::Zero(6, 3);
    std::vector<Matrix6<double>> dAd(model.nbodies(), Matrix6<double>::Zero());
    for (int j : model.tcp_support) {
      const Joint& joint = model.joints[j];
      const Matrix6<double> Ad_Wj = data.oMi[j].Ad();
      dAd[j] = dAd[joint.parent] * data.liMi[j].Ad() +
               Ad_Wj * adMatrix<double>(joint.screw) * data.yd[j];
      const int a = joint.actuator;
      Js.col(a) += Ad_Wj * joint.screw * data.dy[j];
      Jsdot.col(a) += dAd[j] * joint.screw * data.dy[j] + Ad_Wj * joint.screw * data.ddy[j] * qd[a];
    }
    worst = std::max({worst, (data.Js - Js).norm() / Js.norm(),
                      (data.Jsdot - Jsdot).norm() / std::max(Jsdot.norm(), 1.0)});
  }
  EXPECT_LT(worst, kTol);
}

// The pipeline's RNEA reuses the loops IkStepper::sample closed at (q, qd), including the barrel
// joints' (all loops), and the RK4 stages between samples must not leave stale values behind.
TEST(FastPaths, RneaOnTheStepperLoopClosureEqualsRnea) {
  const Model model = test::referenceModel();
  const auto root = io::YamlReader::fromFile(test::referenceConfigPath());
  const auto trajectory = io::loadTrajectory(root.child("trajectory"));
  const IkOptions options = io::loadIkOptions(root, model);
  IkStepper stepper(model, *trajectory, options);
  ASSERT_TRUE(stepper.start());
  Data<Dual> fast(model), ref(model);
  const Dual payload(80.0, Eigen::Matrix<double, 1, 1>(1.0));
  IkResult res;
  IkSample s;
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    ASSERT_EQ(stepper.sample(s, res), IkStatus::Ok);
    rneaOnClosedLoops(model, fast, stepper.data(), s.qd_m_s, s.qdd_m_s2, payload);
    rnea<Dual>(model, ref, s.q_m.cast<Dual>(), s.qd_m_s.cast<Dual>(), s.qdd_m_s2.cast<Dual>(),
               payload);
    for (int a = 0; a < model.nq(); ++a) {
      const Dual& f = fast.actuator_force[a];
      const Dual& g = ref.actuator_force[a];
      worst = std::max(
          {worst, relDiff(f.value(), g.value()), relDiff(f.derivatives()[0], g.derivatives()[0])});
    }
    for (int k = 0; k < 20; ++k) stepper.advance();  // about 6 s of the spiral in all
  }
  EXPECT_LT(worst, kTol);
}

// Data::axis_aligned selects transforms that skip R's exact zeros and ones, and Data::screw_kind
// the code of a joint about or along a coordinate axis; cleared, the same Data runs the general
// 3x3 products, and with screw_kind -1 also the general screw code (exp of the screw, S^T f,
// the full twist products). The reference machine's revolutes turn about z with placements
// about z, and its rods slide without placement rotation: all but the telescope. The one-pass
// poses and Jacobian of the support path (what the inverse kinematics runs) are checked against
// forwardKinematics and tcpJacobian on the same Data kinds.
TEST(FastPaths, AxisAlignedAndCoordinateScrewsEqualTheGeneralCode) {
  const Model model = test::referenceModel();
  Data<double> fast(model), general(model), screws(model), one_pass(model);
  EXPECT_EQ(std::count(fast.axis_aligned.begin() + 1, fast.axis_aligned.end(), 1),
            model.nbodies() - 2);
  EXPECT_EQ(std::count(fast.screw_kind.begin() + 1, fast.screw_kind.end(), -1), 0);
  std::fill(general.axis_aligned.begin(), general.axis_aligned.end(), 0);
  std::fill(screws.axis_aligned.begin(), screws.axis_aligned.end(), 0);
  std::fill(screws.screw_kind.begin(), screws.screw_kind.end(), -1);
  std::mt19937 rng(29);
  double worst = 0;
  const auto diff = [](const auto& A, const auto& B) {
    return (A - B).cwiseAbs().maxCoeff() / std::max(B.cwiseAbs().maxCoeff(), 1.0);
  };
  for (int n = 0; n < kSamples; ++n) {
    const auto [q, qd, qdd] = randomState(model, rng);
    for (Data<double>* d : {&fast, &general, &screws}) {
      rnea(model, *d, q, qd, qdd, 150.0);
      forwardKinematics(model, *d, q, qd);
      tcpJacobian(model, *d, qd);
    }
    const VectorA<double> zero = VectorA<double>::Zero(q.size());
    closeLoops(model, one_pass, model.tcp_support, q, qd, zero, false);
    placeTcpSupportWithJacobian(model, one_pass, qd);
    for (const Data<double>* d : {&general, &screws}) {
      for (int i = 1; i < model.nbodies(); ++i) {
        worst = std::max(worst, relDiff(fast.tau[i], d->tau[i]));
        worst =
            std::max({worst, diff(fast.oMi[i].R, d->oMi[i].R), diff(fast.oMi[i].p, d->oMi[i].p)});
      }
    }
    for (const Data<double>* d : {&general, &screws, &one_pass}) {
      worst = std::max({worst, diff(d->J, fast.J), diff(d->Jdot, fast.Jdot), diff(d->Js, fast.Js),
                        diff(d->Jsdot, fast.Jsdot), diff(d->p_WT, fast.p_WT)});
    }
    for (int i : model.tcp_support) {
      worst = std::max(
          {worst, diff(one_pass.oMi[i].R, fast.oMi[i].R), diff(one_pass.oMi[i].p, fast.oMi[i].p)});
    }
  }
  EXPECT_LT(worst, kTol);
}

}  // namespace
}  // namespace hdmm
