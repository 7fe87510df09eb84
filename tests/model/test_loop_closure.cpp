// Closed-form loop closure against the law of cosines, the pin geometry of the assembled
// mechanism, and central finite differences of its derivatives.
#include <gtest/gtest.h>

#include "hdmm/kinematics/forward_kinematics.hpp"
#include "reference_machine.hpp"

namespace hdmm {
namespace {

class LoopClosure : public ::testing::Test {
 protected:
  Model model = test::referenceModel();
  Data<double> data{model};
  std::mt19937 rng{7};
};

// Law of cosines in the original lift form: l^2 = L1^2 + L11^2 + 2 L1 L11 cos(q1) (the source's
// relation), to 1e-12 m.
TEST_F(LoopClosure, LiftAndTiltLengthsFollowTheSourceLawOfCosines) {
  const double L1 = 1.0071227324212, L11 = 0.37610632101293;
  const double L2 = 1.132185817991, L21 = 0.30901132665325;
  for (int i = 0; i < 200; ++i) {
    const VectorA<double> q = test::randomStrokes(model, rng);
    forwardKinematics(model, data, q);
    ASSERT_TRUE(data.loops_closed);
    const double q1 = data.y[model.actuators[0].joint], q2 = data.y[model.actuators[1].joint];
    EXPECT_NEAR(q[0] + 0.83, std::sqrt(L1 * L1 + L11 * L11 + 2 * L1 * L11 * std::cos(q1)), 1e-12);
    EXPECT_NEAR(q[1] + 0.83, std::sqrt(L2 * L2 + L21 * L21 + 2 * L2 * L21 * std::cos(q2)), 1e-12);
  }
}

// The assembled loop closes: the pin-to-pin distance in space is the actuator length, the
// barrel's x axis points from the base pin to the rod-end pin, and the rod frame lies
// rod_frame_offset before the rod-end pin, all to 1e-12 m.
TEST_F(LoopClosure, AssembledPinsCoincide) {
  const int tc1 = model.frameIndex("Tc1"), base = model.frameIndex("base");
  const int tc2 = model.frameIndex("Tc2"), bc2 = model.frameIndex("Bc2");
  const std::array<std::pair<int, int>, 2> pins{{{base, tc1}, {bc2, tc2}}};
  for (int i = 0; i < 200; ++i) {
    const VectorA<double> q = test::randomStrokes(model, rng);
    forwardKinematics(model, data, q);
    for (int a = 0; a < 2; ++a) {
      const Actuator& act = model.actuators[a];
      const Eigen::Vector3d A = framePose(model, data, pins[a].first).p;
      const Eigen::Vector3d B = framePose(model, data, pins[a].second).p;
      EXPECT_NEAR((B - A).norm(), q[a] + act.offset_m, 1e-12);
      const SE3d& barrel = data.oMi[act.barrel_joint];
      EXPECT_LT((barrel.p - A).norm(), 1e-12);
      EXPECT_LT((barrel.R.col(0) - (B - A).normalized()).norm(), 1e-12);
      const SE3d& rod = data.oMi[act.rod_joint];
      EXPECT_LT((rod.act(Eigen::Vector3d(act.rod_frame_offset_m, 0, 0)) - B).norm(), 1e-12);
    }
  }
}

// First and second derivatives of theta(l) and gamma(l) against central differences of the
// value and of the first derivative (h = 1e-6 m: truncation h^2 f'''/6 < 1e-9 relative even
// near the lift's dead centre, rounding ~1e-10), to 1e-7 relative.
TEST_F(LoopClosure, DerivativesMatchCentralDifferences) {
  for (int a = 0; a < 2; ++a) {
    const LoopTriangle& t = model.actuators[a].triangle;
    const double x0 = model.actuators[a].offset_m;
    for (double q = 0.02; q < 0.54; q += 0.01) {
      const double l = q + x0, h = 1e-6;
      bool ok = true;
      for (auto f : {&linkAngle<double>, &barrelAngle<double>}) {
        const Jet<double> c = f(t, l, ok), p = f(t, l + h, ok), m = f(t, l - h, ok);
        ASSERT_TRUE(ok);
        EXPECT_NEAR(c.d1, (p.value - m.value) / (2 * h), 1e-7 * std::max(1.0, std::abs(c.d1)));
        EXPECT_NEAR(c.d2, (p.d1 - m.d1) / (2 * h), 1e-7 * std::max(1.0, std::abs(c.d2)));
      }
    }
  }
}

// Beyond the triangle inequality the loop cannot close, and the kinematics say so.
TEST_F(LoopClosure, ImpossibleStrokeIsFlagged) {
  VectorA<double> q(3);
  q << 0.58, 0.2, 0.3;  // lift pins 1.41 m apart > L1 + L11 = 1.383 m
  forwardKinematics(model, data, q);
  EXPECT_FALSE(data.loops_closed);
  EXPECT_EQ(data.open_loop_actuator, 0);
}

// cos_y and sin_y come from the triangle (law of cosines, sin from sqrt(1 - cos^2)), not from
// y: they must be the cos and sin of the y the acos gives, to rounding (1e-14 on unit values).
TEST_F(LoopClosure, TriangleCosineAndSineAreThoseOfTheAngle) {
  double worst = 0;
  for (int n = 0; n < 500; ++n) {
    const VectorA<double> q = test::randomStrokes(model, rng);
    const VectorA<double> qd = test::randomVector(3, rng, 0.3);
    closeLoops(model, data, q, qd, qd);
    ASSERT_TRUE(data.loops_closed);
    for (int j = 1; j < model.nbodies(); ++j) {
      if (model.joints[j].type != JointType::Revolute) continue;
      worst = std::max({worst, std::abs(data.cos_y[j] - std::cos(data.y[j])),
                        std::abs(data.sin_y[j] - std::sin(data.y[j]))});
    }
  }
  EXPECT_LT(worst, 1e-14);
}

}  // namespace
}  // namespace hdmm
