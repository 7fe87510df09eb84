// A whole-machine candidate (the reference crane with the small catalogue's parts) against the
// direct route: a model holding the candidate's bodies, a full RNEA at every sample and the EMLA
// chain on the stored series (study::runActuatorsDirect), an independent path through the
// dynamics; and the coupling of the actuators through their own weight.
#include <gtest/gtest.h>

#include "hdmm/io/catalogue_config.hpp"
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

TEST(Candidate, RejectsAChoiceOutsideTheCatalogue) {
  std::vector<PartChoice> bad = kReference;
  bad[2].screw = 3;
  EXPECT_THROW(evaluateCandidate(problem(), small(), bad), std::invalid_argument);
  EXPECT_THROW(evaluateCandidate(problem(), small(), {{0, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace hdmm::selection
