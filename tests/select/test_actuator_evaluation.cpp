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
  EXPECT_EQ(a.mix_energy_J, b.mix_energy_J);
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
  SelectionProblem mixed = problem();  // and with a payload mix: a chain per payload
  mixed.payload_mix = {{30.0, 0.5}, {150.0, 0.5}};
  for (const SelectionProblem* P : {&problem(), static_cast<const SelectionProblem*>(&mixed)})
    for (const auto& design : designs) {
      const std::vector<EmlaParts> parts = partsOf(cat, design);
      const CandidateEvaluation full = evaluateCandidate(*P, parts);
      std::vector<InertialParameters> pi(problem().regressor.bodies.size(),
                                         InertialParameters::Zero());
      for (std::size_t a = 0; a < parts.size(); ++a) setSlotParameters(problem(), a, parts[a], pi);
      double binding_u = 0;
      for (std::size_t a = 0; a < parts.size(); ++a) {
        SCOPED_TRACE(a);
        const SingleActuatorEvaluation one = evaluateActuator(*P, a, parts[a], pi, w);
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

// Stopped at a failed load check (a 1e9 h screw life no screw reaches): the screw's checks are
// the full evaluation's, it fails, and its binding is a lower bound of the full one's; where
// every load check passes, nothing stops and the evaluation is the full one.
TEST(ActuatorEvaluation, StopsAtAFailedLoadCheck) {
  const Catalogue& cat = test::smallCatalogue();
  const std::vector<EmlaParts> parts = partsOf(cat, {{0, 0, 0}, {1, 0, 0}, {2, 1, 1}});
  std::vector<InertialParameters> pi(problem().regressor.bodies.size(), InertialParameters::Zero());
  for (std::size_t a = 0; a < parts.size(); ++a) setSlotParameters(problem(), a, parts[a], pi);
  ActuatorWorkspace w;
  SelectionProblem endless = problem();
  endless.required_life_h = 1e9;
  const CandidateEvaluation full = evaluateCandidate(endless, parts);
  const SingleActuatorEvaluation stopped = evaluateActuator(endless, 0, parts[0], pi, w, true);
  EXPECT_FALSE(stopped.complete);
  EXPECT_FALSE(stopped.evaluation.pass());
  EXPECT_FALSE(full.actuators[0].screw.pass());
  for (std::size_t i = 0; i < stopped.evaluation.screw.checks.size(); ++i)
    EXPECT_EQ(stopped.evaluation.screw.checks[i].utilisation_percent,
              full.actuators[0].screw.checks[i].utilisation_percent);
  EXPECT_LE(stopped.binding_utilisation_percent, full.binding_utilisation_percent);
  EXPECT_NE(stopped.binding.find("screw L10 life"), std::string::npos);

  const CandidateEvaluation ok = evaluateCandidate(problem(), parts);
  ASSERT_TRUE(ok.actuators[0].gearhead.pass() && ok.actuators[0].screw.pass());
  const SingleActuatorEvaluation on = evaluateActuator(problem(), 0, parts[0], pi, w, true);
  EXPECT_TRUE(on.complete);
  expectSame(on.evaluation, ok.actuators[0]);
}

// The bound of the lift's load checks over the bodies of every tilt option of the small
// catalogue (the telescope's option 0 in every machine, its parts in the boom): each check's
// utilisation on the bound is at most its value in the full evaluation with each tilt option, so an
// option it fails fails with every tilt (the bound prunes only what brute force rejects); with one
// tilt option alone, the bound is that evaluation's to 1e-8 (the margin of 1e-10 on the force).
TEST(ActuatorEvaluation, LoadCheckBoundIsBelowEveryMachine) {
  const Catalogue& cat = test::smallCatalogue();
  const std::size_t G = cat.gearheads.size(), S = cat.screws.size();
  const std::size_t options = cat.motors.size() * G * S;
  const auto choice = [&](std::size_t i) { return PartChoice{i / (G * S), (i / S) % G, i % S}; };
  SelectionProblem p = problem();
  p.required_life_h = 1000;  // where some lift options fail their screw or gearhead
  std::vector<std::vector<InertialParameters>> sets;
  for (std::size_t t = 0; t < options; ++t) {
    std::vector<InertialParameters> pi(p.regressor.bodies.size(), InertialParameters::Zero());
    setSlotParameters(p, 1, partsOf(cat, {choice(t)})[0], pi);
    setSlotParameters(p, 2, partsOf(cat, {choice(0)})[0], pi);  // the telescope's, in the boom
    sets.push_back(pi);
  }
  const OtherBodiesRange range = otherBodiesRange(p, 0, sets);
  ActuatorWorkspace w;
  std::size_t pruned = 0;
  for (std::size_t l = 0; l < options; ++l) {
    const EmlaParts lift = partsOf(cat, {choice(l)})[0];
    const LoadCheckBound bound = loadCheckBound(p, 0, lift, range, w);
    pruned += !bound.pass;
    for (std::size_t t = 0; t < options; ++t) {
      const ActuatorEvaluation e =
          evaluateCandidate(p, cat, {choice(l), choice(t), choice(0)}).actuators[0];
      SCOPED_TRACE(std::to_string(l) + " with " + std::to_string(t));
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_LE(bound.gearhead.checks[c].utilisation_percent,
                  e.gearhead.checks[c].utilisation_percent);
      for (std::size_t c = 0; c < 5; ++c)
        EXPECT_LE(bound.screw.checks[c].utilisation_percent, e.screw.checks[c].utilisation_percent);
      if (!bound.pass) {
        EXPECT_FALSE(e.gearhead.pass() && e.screw.pass());
      }
    }
    // One machine: the range is a point.
    const LoadCheckBound one = loadCheckBound(p, 0, lift, otherBodiesRange(p, 0, {sets[5]}), w);
    const ActuatorEvaluation e =
        evaluateCandidate(p, cat, {choice(l), choice(5), choice(0)}).actuators[0];
    for (std::size_t c = 0; c < 5; ++c)
      EXPECT_NEAR(one.screw.checks[c].utilisation_percent, e.screw.checks[c].utilisation_percent,
                  1e-8 * e.screw.checks[c].utilisation_percent);
    EXPECT_NEAR(one.gearhead.checks[1].utilisation_percent,
                e.gearhead.checks[1].utilisation_percent,
                1e-8 * e.gearhead.checks[1].utilisation_percent);
  }
  EXPECT_GT(pruned, 0u);
  EXPECT_LT(pruned, options);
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
