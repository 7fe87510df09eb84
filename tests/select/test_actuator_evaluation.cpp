// One actuator evaluated on its own (evaluateActuator) against the same actuator in a full
// evaluation of the machine (evaluateCandidate): given the other actuators' bodies, every number
// is the full evaluation's, to the bit; and the premise of the exhaustive search's reduction by
// bodies: tilt parts that differ only in the gearhead's ratio or the screw's lead give the tilt
// the same bodies, so the lift the same evaluation.
#include <gtest/gtest.h>

#include "hdmm/select/actuator_evaluation.hpp"
#include "select/small_catalogue.hpp"
#include "study/reference_study.hpp"

namespace hdmm::selection {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

// Every 250th sample of the 1 kHz reference motion, the EMLAs sized for its strokes.
const SelectionProblem& problem() {
  static const IkResult motion = [] {
    IkResult r = ref().motion;
    std::vector<IkSample> s;
    for (std::size_t k = 0; k < r.samples.size(); k += 250) s.push_back(r.samples[k]);
    r.samples = std::move(s);
    return r;
  }();
  static const SelectionProblem p = [] {
    SelectionProblem q = selectionProblem(ref().in.model, motion, ref().in.emlas, 150.0, 1000.0);
    sizeForDutyStrokes(q);
    return q;
  }();
  return p;
}

std::vector<EmlaParts> partsOf(const Catalogue& c, const std::vector<PartChoice>& choice) {
  std::vector<EmlaParts> parts;
  for (const PartChoice& p : choice)
    parts.push_back({&c.motors[p.motor], &c.gearheads[p.gearhead], &c.screws[p.screw]});
  return parts;
}

void expectSame(const ActuatorEvaluation& a, const ActuatorEvaluation& b) {
  EXPECT_EQ(a.summary.energy_J, b.summary.energy_J);
  EXPECT_EQ(a.summary.rms_force_N, b.summary.rms_force_N);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.price_EUR, b.price_EUR);
  EXPECT_EQ(a.pass(), b.pass());
  const std::vector<CheckValue> ca = checksOf(a), cb = checksOf(b);
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t i = 0; i < ca.size(); ++i) {
    SCOPED_TRACE(ca[i].name);
    EXPECT_EQ(ca[i].utilisation_percent, cb[i].utilisation_percent);
    EXPECT_EQ(ca[i].pass, cb[i].pass);
  }
}

TEST(ActuatorEvaluation, EqualsTheFullEvaluationToTheBit) {
  const Catalogue& cat = test::smallCatalogue();
  const std::vector<std::vector<PartChoice>> designs = {{{0, 0, 0}, {1, 0, 0}, {2, 1, 1}},
                                                        {{2, 2, 2}, {0, 1, 2}, {1, 0, 1}}};
  ActuatorWorkspace w;
  for (const auto& design : designs) {
    const std::vector<EmlaParts> parts = partsOf(cat, design);
    const CandidateEvaluation full = evaluateCandidate(problem(), parts);
    std::vector<InertialParameters> pi(problem().regressor.bodies.size(),
                                       InertialParameters::Zero());
    for (std::size_t a = 0; a < parts.size(); ++a) setSlotParameters(problem(), a, parts[a], pi);
    double binding_u = 0;
    for (std::size_t a = 0; a < parts.size(); ++a) {
      SCOPED_TRACE(a);
      const SingleActuatorEvaluation one = evaluateActuator(problem(), a, parts[a], pi, w);
      expectSame(one.evaluation, full.actuators[a]);
      binding_u = std::max(binding_u, one.binding_utilisation_percent);
      if (one.binding_utilisation_percent == full.binding_utilisation_percent) {
        EXPECT_EQ(one.binding, full.binding);
      }
    }
    // The machine's binding is the highest of its actuators'.
    EXPECT_EQ(binding_u, full.binding_utilisation_percent);
  }
}

TEST(ActuatorEvaluation, TheLiftSeesOnlyTheTiltsBodies) {
  Catalogue cat = test::smallCatalogue();
  // A gearhead of another ratio and a screw of another lead, the same sizes and masses.
  cat.gearheads.push_back(cat.gearheads[0]);
  cat.gearheads.back().gear.ratio *= 1.5;
  cat.screws.push_back(cat.screws[0]);
  cat.screws.back().lead_m *= 2;
  const PartChoice lift = {0, 0, 0};
  const std::vector<PartChoice> tilts = {{1, 0, 0}, {1, 3, 0}, {1, 0, 3}, {1, 3, 3}};
  std::vector<CandidateEvaluation> full;
  for (const PartChoice& t : tilts)
    full.push_back(evaluateCandidate(problem(), cat, {lift, t, lift}));
  for (std::size_t i = 1; i < tilts.size(); ++i) {
    SCOPED_TRACE(i);
    expectSame(full[i].actuators[0], full[0].actuators[0]);
    // The tilt itself is another EMLA: a different energy.
    EXPECT_NE(full[i].actuators[1].summary.energy_J, full[0].actuators[1].summary.energy_J);
  }
  // Another motor on the tilt: other bodies, another lift force.
  const CandidateEvaluation other = evaluateCandidate(problem(), cat, {lift, {2, 0, 0}, lift});
  EXPECT_NE(other.actuators[0].summary.rms_force_N, full[0].actuators[0].summary.rms_force_N);
}

TEST(ActuatorEvaluation, RejectsBadArguments) {
  const Catalogue& cat = test::smallCatalogue();
  const std::vector<EmlaParts> parts = partsOf(cat, {{0, 0, 0}});
  std::vector<InertialParameters> pi(problem().regressor.bodies.size(), InertialParameters::Zero());
  ActuatorWorkspace w;
  EXPECT_THROW(evaluateActuator(problem(), 3, parts[0], pi, w), std::invalid_argument);
  EXPECT_THROW(evaluateActuator(problem(), 0, {}, pi, w), std::invalid_argument);
  pi.pop_back();
  EXPECT_THROW(evaluateActuator(problem(), 0, parts[0], pi, w), std::invalid_argument);
}

}  // namespace
}  // namespace hdmm::selection
