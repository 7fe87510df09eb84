// The regressor of the actuator bodies against a full RNEA with the candidate's bodies (an
// independent route: the model's own inertias, no parameter vectors), for 100 random
// candidates along the reference duty, and the parameter map against its definition.
#include <gtest/gtest.h>

#include <random>

#include "hdmm/dynamics/actuator_loads.hpp"
#include "hdmm/select/body_regressor.hpp"
#include "study/reference_study.hpp"

namespace hdmm::selection {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

// The EMLA bodies of the reference crane: barrel and rod of the lift and the tilt, and the
// telescope's rod and the body carrying its barrel.
std::vector<int> emlaBodies(const Model& m) {
  std::vector<int> bodies;
  for (const Actuator& a : m.actuators)
    if (a.kind == ActuatorKind::Linear) {
      bodies.push_back(a.barrel_joint);
      bodies.push_back(a.rod_joint);
    } else {
      bodies.push_back(m.joints[a.joint].parent);
      bodies.push_back(a.joint);
    }
  return bodies;
}

// A physical random body: mass 2..80 kg, COM within 0.8 m of the frame origin, the inertia of
// a solid cylinder (radius 0.02..0.1 m, length 0.1..1 m) about it, turned by a random rotation.
SpatialInertia<double> randomBody(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double m = 2 + 78 * u(rng), r = 0.02 + 0.08 * u(rng), len = 0.1 + 0.9 * u(rng);
  const Eigen::Vector3d c(0.8 * u(rng), 0.1 * (u(rng) - 0.5), 0.1 * (u(rng) - 0.5));
  const double axial = 0.5 * m * r * r, transverse = m * (3 * r * r + len * len) / 12;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(Eigen::Vector4d::Random().normalized()).toRotationMatrix();
  const Eigen::Matrix3d I_C =
      R * Eigen::Vector3d(axial, transverse, transverse).asDiagonal() * R.transpose();
  return SpatialInertia<double>::fromMassComInertia(m, c, I_C);
}

TEST(InertialParameters, RoundTripAndMomentumAreLinearInThem) {
  std::mt19937 rng(3);
  const SpatialInertia<double> A = randomBody(rng), B = randomBody(rng);
  const InertialParameters pa = toParameters(A), pb = toParameters(B);
  EXPECT_EQ(pa[0], A.mass);
  EXPECT_EQ(pa.segment<3>(1), A.h);
  // I_O as built may differ from its transpose in the last bit; pi holds its upper triangle.
  EXPECT_LT((fromParameters(pa).I_O - A.I_O).norm(), 1e-15 * A.I_O.norm());
  // Momentum of (A + 2.5 B) from the summed parameters: the map is linear (1e-13 relative).
  const Vector6<double> V = Vector6<double>::Random();
  const Vector6<double> direct = A.momentum(V) + 2.5 * B.momentum(V);
  const Vector6<double> summed = fromParameters(pa + 2.5 * pb).momentum(V);
  EXPECT_LT((summed - direct).norm(), 1e-13 * direct.norm());
}

// f0 + m f1 + sum_b Y_b pi_b against the RNEA of the model holding the candidate's bodies, at
// payloads 0..300 kg: 1e-9 of the actuator's peak force. Three candidates at every sample, the
// other 97 at every 20th sample (1,257 samples spread over the whole duty).
TEST(BodyRegressor, ProductsEqualFullRneaForRandomCandidates) {
  const Model& model = ref().in.model;
  const std::vector<int> bodies = emlaBodies(model);
  ASSERT_EQ(bodies.size(), 6u);
  const BodyRegressor R = bodyRegressor(model, ref().motion, bodies);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> payload(0, 300);
  for (int c = 0; c < 100; ++c) {
    SCOPED_TRACE("candidate " + std::to_string(c));
    Model candidate = model;
    std::vector<InertialParameters> pi;
    for (int b : bodies) {
      candidate.inertias[b] = randomBody(rng);
      pi.push_back(toParameters(candidate.inertias[b]));
    }
    const double m = payload(rng);
    const study::AffineLoads L = loadsWithBodies(R, pi);
    const std::size_t stride = c < 3 ? 1 : 20;
    IkResult part;
    for (std::size_t k = 0; k < ref().motion.samples.size(); k += stride)
      part.samples.push_back(ref().motion.samples[k]);
    const auto direct = actuatorLoads(candidate, part, m);
    for (int a = 0; a < model.nq(); ++a) {
      double peak = 0, worst = 0;
      for (std::size_t i = 0; i < direct.size(); ++i) {
        const std::size_t k = i * stride;
        const double f = direct[i][a];
        peak = std::max(peak, std::abs(f));
        const auto ua = static_cast<std::size_t>(a);
        worst = std::max(worst, std::abs(L.f0_N[ua][k] + m * L.f1_N_kg[ua][k] - f));
      }
      EXPECT_LT(worst, 1e-9 * peak) << "actuator " << a << ", peak " << peak << " N";
    }
  }
}

// The model's own bodies as parameters reproduce the model's loads (1e-12 of the peak), and the
// lift's barrel, pivoting on the base, loads the lift alone.
TEST(BodyRegressor, ModelBodiesReproduceTheReferenceLoads) {
  const Model& model = ref().in.model;
  const std::vector<int> bodies = emlaBodies(model);
  const BodyRegressor R = bodyRegressor(model, ref().motion, bodies);
  std::vector<InertialParameters> pi;
  for (int b : bodies) pi.push_back(toParameters(model.inertias[b]));
  const study::AffineLoads L = loadsWithBodies(R, pi);
  for (std::size_t a = 0; a < 3; ++a) {
    double peak = 0, worst = 0, worst_rate = 0, peak_rate = 0;
    for (std::size_t k = 0; k < L.samples(); ++k) {
      peak = std::max(peak, std::abs(ref().loads.f0_N[a][k]));
      worst = std::max(worst, std::abs(L.f0_N[a][k] - ref().loads.f0_N[a][k]));
      peak_rate = std::max(peak_rate, std::abs(ref().loads.f0_rate_N_s[a][k]));
      worst_rate =
          std::max(worst_rate, std::abs(L.f0_rate_N_s[a][k] - ref().loads.f0_rate_N_s[a][k]));
      EXPECT_EQ(L.f1_N_kg[a][k], ref().loads.f1_N_kg[a][k]);
    }
    EXPECT_LT(worst, 1e-12 * peak) << "actuator " << a;
    EXPECT_LT(worst_rate, 1e-9 * peak_rate) << "actuator " << a;
  }
  const int lift = model.actuatorIndex("lift"), tilt = model.actuatorIndex("tilt");
  EXPECT_GT(R.Y[0][static_cast<std::size_t>(lift)].rows(), 0);
  EXPECT_EQ(R.Y[0][static_cast<std::size_t>(tilt)].rows(), 0);
}

// Kept bodies (the links that carry a direct EMLA's parts) keep their model inertia in the base:
// parameters add to it. With extra random bodies on the boom and the telescope's extension, the
// products equal the RNEA of the model holding the sums (1e-9 of the peak, every 20th sample,
// 100 kg), and with no extra they reproduce the model's loads.
TEST(BodyRegressor, KeptBodiesAddTheirParametersToTheModelInertia) {
  const Model& model = ref().in.model;
  const int extension = model.actuators[2].joint, boom = model.joints[extension].parent;
  IkResult part;
  for (std::size_t k = 0; k < ref().motion.samples.size(); k += 20)
    part.samples.push_back(ref().motion.samples[k]);
  const BodyRegressor R = bodyRegressor(model, part, {boom, extension}, {boom, extension});
  EXPECT_EQ(R.kept, (std::vector<int>{boom, extension}));
  std::mt19937 rng(7);
  Model sum = model;
  std::vector<InertialParameters> pi;
  for (int b : {boom, extension}) {
    const SpatialInertia<double> extra = randomBody(rng);
    sum.inertias[b] = sum.inertias[b] + extra;
    pi.push_back(toParameters(extra));
  }
  const study::AffineLoads L = loadsWithBodies(R, pi);
  const auto with = actuatorLoads(sum, part, 100.0), without = actuatorLoads(model, part, 100.0);
  for (int a = 0; a < model.nq(); ++a) {
    const auto ua = static_cast<std::size_t>(a);
    double peak = 0, worst = 0, worst_base = 0;
    for (std::size_t k = 0; k < with.size(); ++k) {
      peak = std::max(peak, std::abs(with[k][a]));
      worst = std::max(worst, std::abs(L.f0_N[ua][k] + 100 * L.f1_N_kg[ua][k] - with[k][a]));
      worst_base = std::max(
          worst_base, std::abs(R.base.f0_N[ua][k] + 100 * R.base.f1_N_kg[ua][k] - without[k][a]));
    }
    EXPECT_LT(worst, 1e-9 * peak) << "actuator " << a;
    EXPECT_LT(worst_base, 1e-9 * peak) << "actuator " << a;
  }
  EXPECT_THROW(bodyRegressor(model, part, {boom}, {extension}), std::invalid_argument);
}

TEST(BodyRegressor, RejectsTheBaseAndRepeatedBodies) {
  const Model& model = ref().in.model;
  EXPECT_THROW(bodyRegressor(model, ref().motion, {0}), std::invalid_argument);
  EXPECT_THROW(bodyRegressor(model, ref().motion, {2, 2}), std::invalid_argument);
  EXPECT_THROW(loadsWithBodies(bodyRegressor(model, IkResult{}, {2}), {}), std::invalid_argument);
}

}  // namespace
}  // namespace hdmm::selection
