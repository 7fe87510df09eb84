// Invariants of the spatial algebra (SE3, exp/log, adjoints, brackets, spatial inertia) on random
// inputs, for double and for hdmm::Dual. For Dual every input carries a random derivative seed,
// so each identity is checked on the values AND on the first derivatives along a random
// direction (an identity that holds on a curve holds for its derivative too).
//
// Tolerances: inputs are O(1) (translations and linear velocities up to 2, angles up to 3 rad,
// masses up to 100 kg); each checked entry is a short sum of products of such numbers, so
// rounding is ~1e-14 (relative to the entries' scale). The tolerances below are 1e-12 unless a
// test says otherwise, while a convention error (sign, transpose, wrong frame) is O(1).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>

#include "hdmm/spatial/exp.hpp"
#include "hdmm/spatial/inertia.hpp"
#include "hdmm/spatial/se3.hpp"
#include "hdmm/spatial/sincos.hpp"
#include "hdmm/spatial/twist.hpp"

namespace hdmm {
namespace {

constexpr int kSamples = 1000;
constexpr double kTol = 1e-12;

double val(double x) { return x; }
double val(const Dual& x) { return x.value(); }
double der(double) { return 0.0; }
double der(const Dual& x) { return x.derivatives().size() > 0 ? x.derivatives()(0) : 0.0; }

// Largest entry of |a - b| over values and derivatives, relative to max(1, largest |entry| of b).
template <class A, class B>
double relDiff(const Eigen::MatrixBase<A>& a_in, const Eigen::MatrixBase<B>& b_in) {
  const auto a = a_in.eval();
  const auto b = b_in.eval();
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  double diff = 0, scale = 1;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      diff = std::max(
          {diff, std::abs(val(a(i, j)) - val(b(i, j))), std::abs(der(a(i, j)) - der(b(i, j)))});
      scale = std::max({scale, std::abs(val(b(i, j))), std::abs(der(b(i, j)))});
    }
  return diff / scale;
}

template <class S>
double relDiffScalar(const S& a, const S& b) {
  Eigen::Matrix<S, 1, 1> ma, mb;
  ma(0) = a;
  mb(0) = b;
  return relDiff(ma, mb);
}

// Random inputs; for Dual each scalar gets a random derivative seed in [-1, 1].
template <class S>
class Random {
 public:
  explicit Random(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  S scalar(double lo, double hi) {
    const double v = uniform(lo, hi);
    if constexpr (std::is_same_v<S, double>) {
      return v;
    } else {
      return Dual(v, Eigen::Matrix<double, 1, 1>(uniform(-1, 1)));
    }
  }
  Vector3<S> vec3(double r) { return Vector3<S>(scalar(-r, r), scalar(-r, r), scalar(-r, r)); }
  Vector3<double> unitVector() {
    Vector3<double> u;
    do {
      u = Vector3<double>(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    } while (u.norm() < 0.1 || u.norm() > 1);
    return u.normalized();
  }
  Vector6<S> vec6(double r) {
    Vector6<S> out;
    out << vec3(r), vec3(r);
    return out;
  }
  // A twist [v; w] with |v| components up to 2 and rotation angle |w| in [angle_lo, angle_hi].
  Vector6<S> twist(double angle_lo, double angle_hi) {
    Vector6<S> out;
    out << vec3(2.0), unitVector().template cast<S>() * scalar(angle_lo, angle_hi);
    return out;
  }
  // A pose from a random unit quaternion (independent of expTwist) and a translation up to 2.
  SE3<S> pose() {
    Eigen::Quaternion<S> q(scalar(-1, 1), scalar(-1, 1), scalar(-1, 1), scalar(-1, 1));
    while (val(q.norm()) < 0.1)
      q = Eigen::Quaternion<S>(scalar(-1, 1), scalar(-1, 1), scalar(-1, 1), scalar(-1, 1));
    q.normalize();
    return SE3<S>{q.toRotationMatrix(), vec3(2.0)};
  }
  // A physically valid body: mass in [1, 100] kg, COM within 1 m, and I_C = m R (tr(J) 1 - J) R^T
  // with J a diagonal of second moments in [0.01, 0.5] m^2 (so the triangle inequality holds).
  SpatialInertia<S> inertia() {
    const S m = scalar(1, 100);
    const Vector3<S> J(scalar(0.01, 0.5), scalar(0.01, 0.5), scalar(0.01, 0.5));
    const Matrix3<S> R = pose().R;
    const Matrix3<S> I_C =
        m * R * ((J.sum() * Matrix3<S>::Identity()).eval() - Matrix3<S>(J.asDiagonal())) *
        R.transpose();
    return SpatialInertia<S>::fromMassComInertia(m, vec3(1.0), I_C);
  }

 private:
  std::mt19937_64 rng_;
};

template <class S>
class SpatialTyped : public ::testing::Test {};
using Scalars = ::testing::Types<double, Dual>;
TYPED_TEST_SUITE(SpatialTyped, Scalars);

// log(exp(V)) = V for rotation angles in [1e-2, 3] rad, and exp(log(X)) = X for poses from
// random quaternions (angle <= 3 rad). Independent route: the round trip itself (exp and log are
// separate closed forms). Tolerance 1e-11 (values and Dual derivatives). The edges of the
// angle range are covered by ExpLogRoundTripAtTheEdges below.
TYPED_TEST(SpatialTyped, ExpLogRoundTrip) {
  using S = TypeParam;
  Random<S> rnd(1);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Vector6<S> V = rnd.twist(1e-2, 3.0);
    worst = std::max(worst, relDiff(logSE3<S>(expTwist<S>(V)), V));
    SE3<S> X = rnd.pose();
    while (std::acos(std::min(1.0, (val(X.R.trace()) - 1) / 2)) > 3.0) X = rnd.pose();
    const SE3<S> Y = expTwist<S>(logSE3<S>(X));
    worst = std::max({worst, relDiff(Y.R, X.R), relDiff(Y.p, X.p)});
  }
  EXPECT_LT(worst, 1e-11);
}

// The round trip at the edges of the angle range, where acos-based logs lose digits: angles
// from 0 to pi exactly, to 1e-12 on exp(log(X)) = X, and log(exp(V)) = V to 1e-9 below pi (the
// axis is ill-conditioned only at pi itself, where log picks one of the two opposite axes).
// For Dual: d/dt log(exp(V t)) at t = 0 is V, also at the identity.
TEST(Spatial, ExpLogRoundTripAtTheEdges) {
  const Vector3<double> axis = Vector3<double>(0.3, -0.5, 0.8).normalized();
  const Vector3<double> v(0.4, 0.1, -0.7);
  for (double th : {0.0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-3, 1.0, 3.0, 3.1, 3.13, 3.1415926,
                    std::numbers::pi - 1e-9, std::numbers::pi}) {
    Vector6<double> V;
    V << v, axis * th;
    const SE3<double> X = expTwist<double>(V);
    const SE3<double> Y = expTwist<double>(logSE3<double>(X));
    EXPECT_LT((Y.R - X.R).norm() + (Y.p - X.p).norm(), 1e-12) << "theta " << th;
    if (th < std::numbers::pi - 1e-6) {
      EXPECT_LT((logSE3<double>(X) - V).norm(), 1e-9) << "theta " << th;
    }
  }
  Vector6<Dual> Vt;
  const Vector6<double> dir = (Vector6<double>() << v, axis).finished();
  for (int i = 0; i < 6; ++i) Vt[i] = Dual(0.0, Eigen::Matrix<double, 1, 1>(dir[i]));
  const Vector6<Dual> L = logSE3<Dual>(expTwist<Dual>(Vt));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(L[i].derivatives()[0], dir[i], 1e-14);
}

// expJoint(S, y) = expTwist(S y) for revolute screws through a random point ([-w x r; w]),
// prismatic screws ([k; 0]) and general screws with pitch ([v; w], v random), y in [-3, 3].
// Independent route: expTwist's general formula (normalising by |S y|) against expJoint's
// unit-screw formula. Tolerance 1e-12.
TYPED_TEST(SpatialTyped, ExpJointEqualsExpTwistOfScrewTimesY) {
  using S = TypeParam;
  Random<S> rnd(2);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Vector3<double> w = rnd.unitVector();
    Vector3<double> r, v;
    for (int i = 0; i < 3; ++i) r[i] = rnd.uniform(-2, 2), v[i] = rnd.uniform(-2, 2);
    Vector6<double> revolute, prismatic, helical;
    revolute << -w.cross(r), w;
    prismatic << w, Vector3<double>::Zero();
    helical << v, w;
    const S y = rnd.scalar(-3, 3);
    for (const Vector6<double>& screw : {revolute, prismatic, helical}) {
      const SE3<S> A = expJoint<S>(screw, y);
      const SE3<S> B = expTwist<S>((screw.cast<S>() * y).eval());
      worst = std::max({worst, relDiff(A.R, B.R), relDiff(A.p, B.p)});
    }
  }
  EXPECT_LT(worst, kTol);
}

// d/dy expJoint(S, y) = X [S] (body-frame derivative): dR/dy = R [w], dp/dy = R v, from Dual
// with y seeded 1. Independent route: the ODE defining the exponential, not its closed form.
// Tolerance 1e-12.
TEST(SpatialDual, ExpJointDerivativeIsBodyScrew) {
  Random<double> rnd(3);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    Vector6<double> screw;
    const Vector3<double> w = rnd.unitVector();
    screw << Vector3<double>(rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)), w;
    if (n % 3 == 1) screw.head<3>() = -w.cross(screw.head<3>());  // revolute, off the origin
    if (n % 3 == 2) screw << w, Vector3<double>::Zero();          // prismatic
    const double y0 = rnd.uniform(-3, 3);
    const SE3<Dual> X = expJoint<Dual>(screw, Dual(y0, Eigen::Matrix<double, 1, 1>(1.0)));
    Matrix3<double> R, dR;
    Vector3<double> dp;
    for (int i = 0; i < 3; ++i) {
      dp[i] = der(X.p[i]);
      for (int j = 0; j < 3; ++j) R(i, j) = val(X.R(i, j)), dR(i, j) = der(X.R(i, j));
    }
    const Vector3<double> sw = screw.tail<3>();
    worst = std::max({worst, relDiff(dR, R * skew<double>(sw)), relDiff(dp, R * screw.head<3>())});
  }
  EXPECT_LT(worst, kTol);
}

// Ad(X1 X2) = Ad(X1) Ad(X2), and Ad(X) Ad(X^-1) = 1. Independent route: the 6x6 matrices
// multiplied out against the SE3 product and inverse. Tolerance 1e-12.
TYPED_TEST(SpatialTyped, AdjointOfProductIsProductOfAdjoints) {
  using S = TypeParam;
  Random<S> rnd(4);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const SE3<S> X1 = rnd.pose(), X2 = rnd.pose();
    worst = std::max(worst, relDiff((X1 * X2).Ad(), X1.Ad() * X2.Ad()));
    worst = std::max(worst, relDiff(X1.Ad() * X1.inverse().Ad(), Matrix6<S>::Identity()));
  }
  EXPECT_LT(worst, kTol);
}

// The action functions against the matrices: actMotion = Ad V, actInvMotion = Ad(X^-1) V,
// actForce = Ad(X^-1)^T F (= Ad^-T F), actInvForce = Ad^T F; act/actInv on points against the
// homogeneous matrix. Independent route: Ad() and homogeneous() as 6x6 / 4x4 matrices.
// Tolerance 1e-12.
TYPED_TEST(SpatialTyped, ActionsMatchAdjointMatrices) {
  using S = TypeParam;
  Random<S> rnd(5);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const SE3<S> X = rnd.pose();
    const Vector6<S> V = rnd.vec6(2.0), F = rnd.vec6(2.0);
    const Matrix6<S> Ad = X.Ad(), AdInv = X.inverse().Ad();
    worst = std::max(worst, relDiff(X.actMotion(V), Ad * V));
    worst = std::max(worst, relDiff(X.actInvMotion(V), AdInv * V));
    worst = std::max(worst, relDiff(X.actForce(F), AdInv.transpose() * F));
    worst = std::max(worst, relDiff(X.actInvForce(F), Ad.transpose() * F));
    const Vector3<S> x = rnd.vec3(2.0);
    Eigen::Matrix<S, 4, 1> xh;
    xh << x, S(1);
    worst = std::max(worst, relDiff(X.act(x), (X.homogeneous() * xh).template head<3>()));
    worst = std::max(worst, relDiff(X.actInv(X.act(x)), x));
  }
  EXPECT_LT(worst, kTol);
}

// actForce is the dual of actMotion: the power V.F is invariant under the pair, and actInv*
// inverts act* (both orders). Independent route: the scalar power, with no matrices.
// Tolerance 1e-12 relative to max(1, |V.F|).
TYPED_TEST(SpatialTyped, ActForceIsDualOfActMotionAndInversesInvert) {
  using S = TypeParam;
  Random<S> rnd(6);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const SE3<S> X = rnd.pose();
    const Vector6<S> V = rnd.vec6(2.0), F = rnd.vec6(2.0);
    worst = std::max(worst, relDiffScalar<S>(X.actMotion(V).dot(X.actForce(F)), V.dot(F)));
    worst = std::max(worst, relDiffScalar<S>(X.actInvMotion(V).dot(X.actInvForce(F)), V.dot(F)));
    worst = std::max(worst, relDiff(X.actInvMotion(X.actMotion(V)), V));
    worst = std::max(worst, relDiff(X.actMotion(X.actInvMotion(V)), V));
    worst = std::max(worst, relDiff(X.actInvForce(X.actForce(F)), F));
    worst = std::max(worst, relDiff(X.actForce(X.actInvForce(F)), F));
  }
  EXPECT_LT(worst, kTol);
}

// Brackets: motionCross(V1, V2) = adMatrix(V1) V2; forceCross(V, F) = -adMatrix(V)^T F;
// antisymmetry and [V, V] = 0; the Jacobi identity; the duality (V1 x V2).F = -V2.(V1 x* F);
// and equivariance Ad(X)(V1 x V2) = (Ad(X) V1) x (Ad(X) V2). Independent routes: the matrix
// form, and the Lie-algebra identities that hold only for a correct bracket. Tolerance 1e-12.
TYPED_TEST(SpatialTyped, CrossProductsMatchAdMatrixAndLieAlgebraIdentities) {
  using S = TypeParam;
  Random<S> rnd(7);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Vector6<S> V1 = rnd.vec6(2.0), V2 = rnd.vec6(2.0), V3 = rnd.vec6(2.0), F = rnd.vec6(2.0);
    const auto mc = [](const Vector6<S>& a, const Vector6<S>& b) { return motionCross<S>(a, b); };
    worst = std::max(worst, relDiff(mc(V1, V2), adMatrix<S>(V1) * V2));
    worst = std::max(worst, relDiff(forceCross<S>(V1, F), -(adMatrix<S>(V1).transpose() * F)));
    worst = std::max(worst, relDiff(mc(V1, V2), -mc(V2, V1)));
    worst = std::max(worst, relDiff(mc(V1, V1), Vector6<S>::Zero()));
    const Vector6<S> jacobi = mc(V1, mc(V2, V3)) + mc(V2, mc(V3, V1)) + mc(V3, mc(V1, V2));
    worst = std::max(worst, relDiff(jacobi, Vector6<S>::Zero()));
    worst = std::max(worst, relDiffScalar<S>(mc(V1, V2).dot(F), -V2.dot(forceCross<S>(V1, F))));
    const SE3<S> X = rnd.pose();
    worst = std::max(worst, relDiff(X.actMotion(mc(V1, V2)), mc(X.actMotion(V1), X.actMotion(V2))));
  }
  EXPECT_LT(worst, kTol);
}

// ad(V) = d/dt Ad(exp(V t)) at t = 0, by central finite differences with h = 1e-5.
// Independent route: numerical differentiation of Ad and expTwist. Tolerance 1e-8: truncation
// h^2 |V|^3 / 6 ~ 1e-9 for |V| <= 4, rounding eps / h ~ 1e-11.
TEST(SpatialDouble, AdMatrixIsFiniteDifferenceDerivativeOfAdjoint) {
  Random<double> rnd(8);
  constexpr double h = 1e-5;
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Vector6<double> V = rnd.twist(0.0, 2.0);
    const Matrix6<double> fd =
        (expTwist<double>((V * h).eval()).Ad() - expTwist<double>((-V * h).eval()).Ad()) / (2 * h);
    worst = std::max(worst, relDiff(fd, adMatrix<double>(V)));
  }
  EXPECT_LT(worst, 1e-8);
}

// The same derivative exactly, with Dual time t seeded 1 at a random t0 in [-1, 1]:
// d/dt Ad(exp(V t)) = Ad(exp(V t0)) ad(V). Independent route: forward-mode AD through expTwist
// and Ad. Tolerance 1e-12.
TEST(SpatialDual, AdMatrixIsExactDerivativeOfAdjoint) {
  Random<double> rnd(9);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Vector6<double> V = rnd.twist(0.0, 2.0);
    const Dual t(rnd.uniform(-1, 1), Eigen::Matrix<double, 1, 1>(1.0));
    const Matrix6<Dual> Ad = expTwist<Dual>((V.cast<Dual>() * t).eval()).Ad();
    Matrix6<double> value, deriv;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) value(i, j) = val(Ad(i, j)), deriv(i, j) = der(Ad(i, j));
    worst = std::max(worst, relDiff(deriv, value * adMatrix<double>(V)));
  }
  EXPECT_LT(worst, kTol);
}

// SpatialInertia: momentum(V) = matrix() V, the matrix is symmetric, and the kinetic energy
// equals 1/2 V^T M V and is positive. Independent route: the 6x6 matrix. Tolerance 1e-12
// relative (momenta reach ~1e3).
TYPED_TEST(SpatialTyped, InertiaMomentumMatrixAndPositiveKineticEnergy) {
  using S = TypeParam;
  Random<S> rnd(10);
  double worst = 0, min_ke_ratio = 1e300;
  for (int n = 0; n < kSamples; ++n) {
    const SpatialInertia<S> I = rnd.inertia();
    const Vector6<S> V = rnd.vec6(2.0);
    const Matrix6<S> M = I.matrix();
    worst = std::max(worst, relDiff(I.momentum(V), M * V));
    worst = std::max(worst, relDiff(M, M.transpose()));
    const S ke = I.kineticEnergy(V);
    worst = std::max(worst, relDiffScalar<S>(ke, S(0.5) * V.dot(M * V)));
    min_ke_ratio = std::min(min_ke_ratio, val(ke) / val(V.squaredNorm()));
  }
  EXPECT_LT(worst, kTol);
  EXPECT_GT(min_ke_ratio, 0.0);
}

// Positive definiteness of matrix() for valid bodies, by its smallest eigenvalue (double only:
// Eigen's eigensolver is not meant for AutoDiff). Independent route: eigen-decomposition.
TEST(SpatialDouble, InertiaMatrixIsPositiveDefinite) {
  Random<double> rnd(11);
  for (int n = 0; n < kSamples; ++n) {
    const Matrix6<double> M = rnd.inertia().matrix();
    const Eigen::SelfAdjointEigenSolver<Matrix6<double>> eig(M);
    ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0) << M;
  }
}

// expressedIn consistency: with I_A = I_B.expressedIn(X_AB) and V_A = X_AB.actMotion(V_B), the
// kinetic energy is the same in both frames, the momentum maps as a wrench
// (I_A V_A = X_AB.actForce(I_B V_B)), mass and COM map as a point, and expressedIn is additive.
// Independent route: actMotion/actForce, never the inertia transform itself. Tolerance 1e-12
// relative (the COM round trip through h / m costs a few ulps more than a product).
TYPED_TEST(SpatialTyped, InertiaExpressedInIsFrameConsistent) {
  using S = TypeParam;
  Random<S> rnd(12);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const SpatialInertia<S> I_B = rnd.inertia(), J_B = rnd.inertia();
    const SE3<S> X_AB = rnd.pose();
    const Vector6<S> V_B = rnd.vec6(2.0);
    const SpatialInertia<S> I_A = I_B.expressedIn(X_AB);
    const Vector6<S> V_A = X_AB.actMotion(V_B);
    worst = std::max(worst, relDiffScalar<S>(I_A.kineticEnergy(V_A), I_B.kineticEnergy(V_B)));
    worst = std::max(worst, relDiff(I_A.momentum(V_A), X_AB.actForce(I_B.momentum(V_B))));
    worst = std::max(worst, relDiffScalar<S>(I_A.mass, I_B.mass));
    worst = std::max(worst, relDiff(I_A.com(), X_AB.act(I_B.com())));
    const SpatialInertia<S> sum_A = (I_B + J_B).expressedIn(X_AB);
    const SpatialInertia<S> parts_A = I_A + J_B.expressedIn(X_AB);
    worst = std::max(worst, relDiff(sum_A.momentum(V_A), parts_A.momentum(V_A)));
  }
  EXPECT_LT(worst, kTol);
}

// Parallel axis theorem against the closed form I_O = I_C + m (|c|^2 1 - c c^T), for a point
// mass (I_C = 0: pointMass, and a point mass at B's origin expressed in A, whose COM is p_AB)
// and for a general body (fromMassComInertia). Independent route: the closed form written out.
// Tolerance 1e-12 relative.
TYPED_TEST(SpatialTyped, ParallelAxisTheoremClosedForm) {
  using S = TypeParam;
  Random<S> rnd(13);
  const auto steiner = [](const S& m, const Vector3<S>& c) -> Matrix3<S> {
    return m * (c.squaredNorm() * Matrix3<S>::Identity() - c * c.transpose());
  };
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const S m = rnd.scalar(1, 100);
    const Vector3<S> c = rnd.vec3(2.0);
    const SpatialInertia<S> P = SpatialInertia<S>::pointMass(m, c);
    worst = std::max(worst, relDiff(P.I_O, steiner(m, c)));
    worst = std::max(worst, relDiff(P.h, (m * c).eval()));
    const SE3<S> X_AB = rnd.pose();
    const SpatialInertia<S> Q =
        SpatialInertia<S>::pointMass(m, Vector3<S>::Zero()).expressedIn(X_AB);
    worst = std::max(worst, relDiff(Q.I_O, steiner(m, X_AB.p)));
    const SpatialInertia<S> body = rnd.inertia();
    const Vector3<S> cb = body.com();
    const Matrix3<S> I_C = body.I_O - steiner(body.mass, cb);
    const SpatialInertia<S> rebuilt = SpatialInertia<S>::fromMassComInertia(body.mass, cb, I_C);
    worst = std::max(worst, relDiff(rebuilt.I_O, body.I_O));
    // The rotational inertia about the COM is the same tensor wherever the frame origin is.
    const SpatialInertia<S> moved = body.expressedIn(SE3<S>{Matrix3<S>::Identity(), X_AB.p});
    worst = std::max(worst, relDiff((moved.I_O - steiner(moved.mass, moved.com())).eval(), I_C));
  }
  EXPECT_LT(worst, kTol);
}

// d/dm of the momentum for a Dual mass m (seeded 1, everything else constant) equals the
// momentum of the unit mass: for a point mass, for a body plus a point-mass payload (as
// hdmm::rnea adds it), and after expressedIn (which goes through the COM h / m). Independent
// route: linearity in m written out. Tolerance 1e-12 relative.
TEST(SpatialDual, MassDerivativeOfMomentumIsUnitMassMomentum) {
  Random<double> rnd(14);
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Dual m(rnd.uniform(0, 200), Eigen::Matrix<double, 1, 1>(1.0));
    const Vector3<double> c = rnd.vec3(2.0);
    const Vector6<double> V = rnd.vec6(2.0);
    const SpatialInertia<double> body = rnd.inertia();
    const SE3<double> X = rnd.pose();
    const SpatialInertia<Dual> P = SpatialInertia<Dual>::pointMass(m, c.cast<Dual>());
    const Vector6<double> unit = SpatialInertia<double>::pointMass(1.0, c).momentum(V);
    const Vector6<double> unit_A =
        SpatialInertia<double>::pointMass(1.0, X.act(c)).momentum(X.actMotion(V));
    const Vector6<Dual> h1 = P.momentum(V.cast<Dual>());
    const Vector6<Dual> h2 = (body.cast<Dual>() + P).momentum(V.cast<Dual>());
    const Vector6<Dual> h3 =
        (body.cast<Dual>() + P).expressedIn(X.cast<Dual>()).momentum(X.actMotion(V).cast<Dual>());
    Vector6<double> d1, d2, d3;
    for (int i = 0; i < 6; ++i) d1[i] = der(h1[i]), d2[i] = der(h2[i]), d3[i] = der(h3[i]);
    worst = std::max({worst, relDiff(d1, unit), relDiff(d2, unit), relDiff(d3, unit_A)});
  }
  EXPECT_LT(worst, kTol);
}

// The inline sinCos against std::sin and std::cos: within 1 ulp of 1 (2.2e-16) on angles up to
// 100 rad, where it reduces by pi/2 itself, and equal beyond 1e5 rad, where it defers to std.
TEST(SpatialDouble, SinCosMatchesTheStandardLibrary) {
  std::mt19937 rng(31);
  double worst = 0;
  for (double range : {1.0, 4.0, 100.0}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int n = 0; n < 100 * kSamples; ++n) {
      const double x = u(rng);
      double s, c;
      sinCos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
  }
  EXPECT_LE(worst, 0x1p-52);
  for (double x : {1e5, -3e7, 1e300}) {
    double s, c;
    sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
}

TEST(SpatialDual, SinCosCarriesTheDerivative) {
  const Dual x(0.7, Eigen::Matrix<double, 1, 1>(2.0));
  Dual s, c;
  sinCos(x, s, c);
  EXPECT_NEAR(s.derivatives()[0], 2.0 * std::cos(0.7), 1e-15);
  EXPECT_NEAR(c.derivatives()[0], -2.0 * std::sin(0.7), 1e-15);
}

}  // namespace
}  // namespace hdmm
