// A whole-machine candidate (the reference crane with the small catalogue's parts) against the
// direct route: a model holding the candidate's bodies, a full RNEA at every sample and the EMLA
// chain on the stored series (study::runActuatorsDirect), an independent path through the
// dynamics; and the coupling of the actuators through their own weight, the telescope's EMLA in
// the boom included.
#include <gtest/gtest.h>

#include <random>

#include "hdmm/dynamics/actuator_loads.hpp"
#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/select/candidate.hpp"
#include "select/small_catalogue.hpp"
#include "study/reference_study.hpp"

namespace hdmm::selection {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

const Catalogue& small() { return test::smallCatalogue(); }

const SelectionProblem& problem() {
  static const SelectionProblem p =
      selectionProblem(ref().in.model, ref().motion, ref().in.emlas, 200.0, 10000.0);
  return p;
}

// The reference design: 19 N m motor, NPT035 i = 3, 30 x 10 roller screw on the lift; the 12 N m
// motor on the tilt; the 0.6 N m motor, NPT005 i = 5 and 32 x 10 ball screw on the telescope.
const std::vector<PartChoice> kReference = {{0, 0, 0}, {1, 0, 0}, {2, 1, 1}};

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

TEST(Candidate, EqualsTheDirectRouteWithItsBodies) {
  const CandidateEvaluation c = evaluateCandidate(problem(), small(), kReference);
  Model model = ref().in.model;
  std::vector<emla::EmlaParams> emlas;
  for (std::size_t i = 0; i < c.actuators.size(); ++i) {
    const Actuator& act = model.actuators[i];
    if (act.kind == ActuatorKind::Linear) {
      model.inertias[act.barrel_joint] = c.actuators[i].bodies.barrel;
      model.inertias[act.rod_joint] = c.actuators[i].bodies.rod;
    } else {  // the telescope's parts added to the boom and its extension
      const DirectParts d = directParts(problem().slots[i], c.actuators[i].bodies);
      model.inertias[model.joints[act.joint].parent] =
          model.inertias[model.joints[act.joint].parent] + d.host;
      model.inertias[act.joint] = model.inertias[act.joint] + d.moving;
    }
    emlas.push_back(c.actuators[i].emla);
  }
  const auto direct = study::runActuatorsDirect<double>(
      model, ref().motion, emlas, 200.0, problem().emla_options, problem().metric_options);
  double energy = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(emlas[i].name);
    const auto& s = c.actuators[i].summary;
    const auto& d = direct[i].summary;
    EXPECT_LT(relative(s.energy_J, d.energy_J), 1e-12);
    EXPECT_LT(relative(s.peak_force_N, d.peak_force_N), 1e-12);
    EXPECT_LT(relative(s.rms_force_N, d.rms_force_N), 1e-12);
    EXPECT_LT(relative(s.peak_power_W, d.peak_power_W), 1e-12);
    energy += d.energy_J;
  }
  EXPECT_LT(relative(c.energy_J, energy), 1e-12);
  double peak_dc = 0;
  for (std::size_t k = 0; k < direct[0].emla.size(); ++k)
    peak_dc = std::max(peak_dc, direct[0].emla[k].dc_power_W + direct[1].emla[k].dc_power_W +
                                    direct[2].emla[k].dc_power_W);
  EXPECT_LT(relative(c.peak_dc_power_W, peak_dc), 1e-12);
  EXPECT_FALSE(c.binding.empty());
}

// The tilt EMLA rides on the lift link: a heavier tilt motor raises the lift's RMS force, while
// the lift's barrel pivots on the base, so a heavier lift motor leaves the tilt's forces as they
// are (to rounding).
TEST(Candidate, TheTiltEmlaLoadsTheLiftAndNotTheOtherWay) {
  Catalogue heavy = small();
  heavy.motors.push_back(heavy.motors[1]);
  heavy.motors.back().mass_kg += 20;
  heavy.motors.push_back(heavy.motors[0]);
  heavy.motors.back().mass_kg += 20;
  const CandidateEvaluation base = evaluateCandidate(problem(), heavy, kReference);
  std::vector<PartChoice> tilt_heavy = kReference, lift_heavy = kReference;
  tilt_heavy[1].motor = 3;
  lift_heavy[0].motor = 4;
  const CandidateEvaluation t = evaluateCandidate(problem(), heavy, tilt_heavy);
  const CandidateEvaluation l = evaluateCandidate(problem(), heavy, lift_heavy);
  EXPECT_GT(relative(t.actuators[0].summary.rms_force_N, base.actuators[0].summary.rms_force_N),
            1e-3);
  EXPECT_LT(relative(l.actuators[1].summary.rms_force_N, base.actuators[1].summary.rms_force_N),
            1e-12);
  EXPECT_NEAR(t.mass_kg - base.mass_kg, 20, 1e-9);
}

// Every 100th sample of the reference motion (252 samples over the whole duty).
const IkResult& shortMotion() {
  static const IkResult m = [] {
    IkResult r = ref().motion;
    std::vector<IkSample> s;
    for (std::size_t k = 0; k < r.samples.size(); k += 100) s.push_back(r.samples[k]);
    r.samples = std::move(s);
    return r;
  }();
  return m;
}

// The model holding a candidate's bodies: the linear actuators' barrels and rods in place of the
// model's, the direct actuator's parts added to the boom's and the extension's inertia.
Model modelWithParts(const SelectionProblem& P, const std::vector<EmlaBodies>& bodies) {
  Model m = *P.model;
  for (std::size_t i = 0; i < P.slots.size(); ++i) {
    const Actuator& act = m.actuators[i];
    if (act.kind == ActuatorKind::Linear) {
      m.inertias[act.barrel_joint] = bodies[i].barrel;
      m.inertias[act.rod_joint] = bodies[i].rod;
    } else {
      const DirectParts d = directParts(P.slots[i], bodies[i]);
      const int host = m.joints[act.joint].parent;
      m.inertias[host] = m.inertias[host] + d.host;
      m.inertias[act.joint] = m.inertias[act.joint] + d.moving;
    }
  }
  return m;
}

// The check: f0 + m f1 + Y pi with pi the candidate's parts (the telescope's added to
// the boom and its extension) against a full RNEA of the model holding them, for 100 random
// candidates of the small catalogue at payloads 0..300 kg on the whole duty: 1e-9 of the peak.
TEST(Candidate, RegressorLoadsEqualFullRneaWithEveryActuatorsParts) {
  const SelectionProblem P =
      selectionProblem(ref().in.model, shortMotion(), ref().in.emlas, 200.0, 10000.0);
  ASSERT_GE(P.slots[2].host_body, 0);
  ASSERT_GE(P.slots[2].moving_body, 0);
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::size_t> motor(0, small().motors.size() - 1),
      gearhead(0, small().gearheads.size() - 1), screw(0, small().screws.size() - 1);
  std::uniform_real_distribution<double> payload(0, 300);
  for (int c = 0; c < 100; ++c) {
    SCOPED_TRACE("candidate " + std::to_string(c));
    std::vector<EmlaBodies> bodies;
    std::vector<InertialParameters> pi(P.regressor.bodies.size(), InertialParameters::Zero());
    for (const ActuatorSlot& slot : P.slots) {
      const EmlaParts parts{&small().motors[motor(rng)], &small().gearheads[gearhead(rng)],
                            &small().screws[screw(rng)]};
      bodies.push_back(slotBodies(slot, partsGeometry(parts)));
      setSlotParameters(slot, bodies.back(), pi);
    }
    const double m = payload(rng);
    const study::AffineLoads L = loadsWithBodies(P.regressor, pi);
    const auto direct = actuatorLoads(modelWithParts(P, bodies), shortMotion(), m);
    for (std::size_t a = 0; a < 3; ++a) {
      double peak = 0, worst = 0;
      for (std::size_t k = 0; k < direct.size(); ++k) {
        const double f = direct[k][static_cast<Eigen::Index>(a)];
        peak = std::max(peak, std::abs(f));
        worst = std::max(worst, std::abs(L.f0_N[a][k] + m * L.f1_N_kg[a][k] - f));
      }
      EXPECT_LT(worst, 1e-9 * peak) << "actuator " << a << ", peak " << peak << " N";
    }
  }
}

// By hand at rest: the telescope EMLA (inline layout, every part on the joint axis) adds its
// weight M g at its centre of mass p = o + u x_c, with o the joint's origin, u the axis and x_c
// the parts' centre along it from the base pin (the barrel's, and the rod's at the pin-to-pin
// length l_min + q - q_0). The lift holds it by virtual work: f = -M g . dp/dq_lift, where the
// lift turns everything above it about its joint axis w through J, dp/dtheta = w x (p - J), and
// the lift triangle gives dtheta/dl = sigma l / (r_a r_b sin psi), cos psi = (r_a^2 + r_b^2 -
// l^2) / (2 r_a r_b). The tilt's share: the same about the tilt joint, with its triangle.
TEST(Candidate, TelescopePartsLoadTheLiftAndTiltWithTheirWeightAtRest) {
  IkResult rest;
  IkSample s = ref().motion.samples[7000];
  s.qd_m_s.setZero();
  s.qdd_m_s2.setZero();
  for (int k = 0; k < 3; ++k) {
    s.t_s = 0.001 * k;
    rest.samples.push_back(s);
  }
  SelectionProblem P = selectionProblem(ref().in.model, rest, ref().in.emlas, 0.0, 10000.0);
  ActuatorSlot& slot = P.slots[2];
  slot.body.layout = EmlaLayout::Inline;
  const EmlaParts parts{&small().motors[2], &small().gearheads[1], &small().screws[1]};
  const EmlaBodies b = slotBodies(slot, partsGeometry(parts));
  std::vector<InertialParameters> pi(P.regressor.bodies.size(), InertialParameters::Zero());
  setSlotParameters(slot, b, pi);
  const study::AffineLoads L = loadsWithBodies(P.regressor, pi);

  const Model& model = *P.model;
  const Actuator& tele = model.actuators[2];
  const Joint& joint = model.joints[tele.joint];
  Data<double> data(model);
  forwardKinematics(model, data, s.q_m);
  const SE3d X_joint = data.oMi[joint.parent] * joint.placement;
  const Eigen::Vector3d u = X_joint.R * joint.screw.head<3>();
  const double M = b.mass_kg();
  const double pin = b.min_pin_length_m + s.q_m[2] - slot.stroke_origin_m;
  const double x_c = (b.barrel.h.x() + b.rod.h.x() + b.rod.mass * pin) / M;
  EXPECT_EQ(b.barrel.h.tail<2>().norm(), 0);  // inline: every part on the axis
  EXPECT_EQ(b.rod.h.tail<2>().norm(), 0);
  const Eigen::Vector3d p = X_joint.p + u * x_c;
  for (int a = 0; a < 2; ++a) {
    const Actuator& act = model.actuators[static_cast<std::size_t>(a)];
    const LoopTriangle& t = act.triangle;
    const double l = s.q_m[a] + act.offset_m;
    const double psi =
        std::acos((t.r_a_m * t.r_a_m + t.r_b_m * t.r_b_m - l * l) / (2 * t.r_a_m * t.r_b_m));
    const double dtheta_dl = t.sigma * l / (t.r_a_m * t.r_b_m * std::sin(psi));
    const SE3d& X = data.oMi[act.joint];  // the driven link: its origin on the joint axis
    const Eigen::Vector3d w = X.R * model.joints[act.joint].screw.tail<3>();
    const double expected = -M * model.gravity_W.dot(w.cross(p - X.p)) * dtheta_dl;
    const double extra = L.f0_N[static_cast<std::size_t>(a)][1] -
                         P.regressor.base.f0_N[static_cast<std::size_t>(a)][1];
    SCOPED_TRACE(act.name);
    EXPECT_GT(std::abs(expected), 100);  // tens of kg, a lever of metres
    EXPECT_LT(std::abs(extra - expected), 1e-9 * std::abs(expected));
  }
  // Along the telescope: the parts' weight on the extension's side alone, the rod's.
  const double extension = -b.rod.mass * model.gravity_W.dot(u);
  EXPECT_LT(std::abs(L.f0_N[2][1] - P.regressor.base.f0_N[2][1] - extension),
            1e-9 * std::abs(extension));
}

TEST(Candidate, RejectsAChoiceOutsideTheCatalogue) {
  std::vector<PartChoice> bad = kReference;
  bad[2].screw = 3;
  EXPECT_THROW(evaluateCandidate(problem(), small(), bad), std::invalid_argument);
  EXPECT_THROW(evaluateCandidate(problem(), small(), {{0, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace hdmm::selection
