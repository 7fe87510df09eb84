// The exhaustive search against brute force: every design of the product of the per-actuator
// options (motor x gearhead x screw of the small catalogue, on the reference crane) evaluated
// with evaluateCandidate, its feasible designs filtered with nonDominated. The motion is the
// reference spiral sampled every 0.25 s (the whole cycle, 101 samples) so that the brute force
// stays fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <tuple>

#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/select/exhaustive_search.hpp"
#include "select/small_catalogue.hpp"
#include "study/reference_study.hpp"

namespace hdmm::selection {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

const Catalogue& small() { return test::smallCatalogue(); }

// Every 250th sample of the 1 kHz reference motion.
const IkResult& shortMotion() {
  static const IkResult m = [] {
    IkResult r = ref().motion;
    std::vector<IkSample> s;
    for (std::size_t k = 0; k < r.samples.size(); k += 250) s.push_back(r.samples[k]);
    r.samples = std::move(s);
    return r;
  }();
  return m;
}

std::size_t optionsPerActuator(const Catalogue& c) {
  return c.motors.size() * c.gearheads.size() * c.screws.size();
}

PartChoice decodeOption(const Catalogue& c, std::size_t i) {
  const std::size_t g = c.gearheads.size(), s = c.screws.size();
  return {i / (g * s), (i / s) % g, i % s};
}

bool choiceLess(const std::vector<PartChoice>& a, const std::vector<PartChoice>& b) {
  const auto key = [](const PartChoice& c) { return std::tuple(c.motor, c.gearhead, c.screw); };
  return std::lexicographical_compare(
      a.begin(), a.end(), b.begin(), b.end(),
      [&key](const PartChoice& x, const PartChoice& y) { return key(x) < key(y); });
}

bool sameChoice(const std::vector<PartChoice>& a, const std::vector<PartChoice>& b) {
  return !choiceLess(a, b) && !choiceLess(b, a);
}

// One design of the brute force.
struct Brute {
  std::vector<PartChoice> choice;
  bool feasible = false;
  std::vector<double> values;  // every objective of kObjectives
  double binding_u = 0;
  std::string binding;
};

// The options left by screening, per actuator (from screenOption).
std::vector<std::vector<std::size_t>> screenedOptions(const SelectionProblem& p,
                                                      const Catalogue& c) {
  std::vector<std::vector<std::size_t>> out(p.slots.size());
  for (std::size_t a = 0; a < p.slots.size(); ++a)
    for (std::size_t i = 0; i < optionsPerActuator(c); ++i)
      if (screenOption(p, c, static_cast<int>(a), decodeOption(c, i)).pass) out[a].push_back(i);
  return out;
}

// Every design of the product of `options`, actuator 0's option the outermost loop (the
// lexicographic order of the choices).
std::vector<Brute> bruteForce(const SelectionProblem& p, const Catalogue& c,
                              const std::vector<std::vector<std::size_t>>& options) {
  const std::size_t n = p.slots.size();
  std::vector<Brute> all;
  std::vector<std::size_t> idx(n, 0);
  const std::vector<Objective> every(std::begin(kObjectives), std::end(kObjectives));
  while (true) {
    Brute b;
    for (std::size_t a = 0; a < n; ++a) b.choice.push_back(decodeOption(c, options[a][idx[a]]));
    const CandidateEvaluation e = evaluateCandidate(p, c, b.choice);
    b.feasible = e.feasible();
    b.values = objectiveValues(e, every);
    b.binding_u = e.binding_utilisation_percent;
    b.binding = e.binding;
    all.push_back(std::move(b));
    std::size_t a = n;
    while (a > 0 && ++idx[a - 1] == options[a - 1].size()) idx[--a] = 0;
    if (a == 0) break;
  }
  return all;
}

// The problem of the front tests: 100 kg and a 100 h screw life on the short motion, where the
// small catalogue has feasible designs (at 200 kg and 10,000 h none).
const SelectionProblem& problem() {
  static const SelectionProblem p =
      selectionProblem(ref().in.model, shortMotion(), ref().in.emlas, 100.0, 100.0);
  return p;
}

// The brute force over the screened options of the small catalogue (the screening itself is
// checked against full evaluations in ScreeningRejectsOnlyOptionsThatFailInEveryMachine).
const std::vector<Brute>& brute() {
  static const std::vector<Brute> b =
      bruteForce(problem(), small(), screenedOptions(problem(), small()));
  return b;
}

std::vector<double> pick(const std::vector<double>& every,
                         const std::vector<Objective>& objectives) {
  std::vector<double> v;
  for (const Objective o : objectives)
    v.push_back(every[static_cast<std::size_t>(
        std::find(std::begin(kObjectives), std::end(kObjectives), o) - std::begin(kObjectives))]);
  return v;
}

// The front of `designs`: nonDominated over the feasible ones in their order.
std::vector<const Brute*> frontOf(const std::vector<Brute>& designs,
                                  const std::vector<Objective>& objectives) {
  std::vector<const Brute*> feasible;
  std::vector<std::vector<double>> values;
  for (const Brute& b : designs)
    if (b.feasible) {
      feasible.push_back(&b);
      values.push_back(pick(b.values, objectives));
    }
  std::vector<const Brute*> front;
  for (const std::size_t i : nonDominated(values)) front.push_back(feasible[i]);
  return front;
}

std::vector<const Brute*> bruteFront(const std::vector<Objective>& objectives) {
  return frontOf(brute(), objectives);
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// The same designs (as sets of choices), with the same objectives to 1e-12 relative.
void expectSameFront(const std::vector<Design>& front, const std::vector<const Brute*>& expected,
                     const std::vector<Objective>& objectives) {
  ASSERT_EQ(front.size(), expected.size());
  for (const Brute* b : expected) {
    const auto it = std::find_if(front.begin(), front.end(),
                                 [b](const Design& d) { return sameChoice(d.choice, b->choice); });
    ASSERT_NE(it, front.end());
    const std::vector<double> v = pick(b->values, objectives);
    for (std::size_t j = 0; j < v.size(); ++j) EXPECT_LT(relative(it->objectives[j], v[j]), 1e-12);
    EXPECT_TRUE(it->evaluation.feasible());
  }
}

const std::vector<Objective> kThree = {Objective::Energy, Objective::Mass, Objective::Price};

// The dependency read from the regressor against full evaluations: a 20 kg heavier motor (in
// the barrel) and a 5 kg heavier nut (in the rod) on actuator b change actuator a's RMS force
// exactly when b is among a's loads (the telescope's motor, in the boom, does not load the
// telescope; its nut, in the extension, does).
TEST(ExhaustiveSearch, DependenciesFromTheRegressorMatchTheEvaluations) {
  const auto loads = bodyLoadDependencies(problem());
  ASSERT_EQ(loads.size(), 3u);
  // lift <- lift, tilt, telescope; tilt <- tilt, telescope (its EMLA rides in the boom on the
  // tilt link); telescope <- telescope (its rod in the extension): one group.
  EXPECT_EQ(loads[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(loads[1], (std::vector<int>{1, 2}));
  EXPECT_EQ(loads[2], (std::vector<int>{2}));
  EXPECT_EQ(couplingGroups(problem()), (std::vector<std::vector<int>>{{0, 1, 2}}));

  Catalogue heavy = small();
  heavy.motors.push_back(heavy.motors[0]);
  heavy.motors.back().mass_kg += 20;
  heavy.screws.push_back(heavy.screws[1]);
  heavy.screws.back().nut_mass_kg += 5;
  const std::vector<PartChoice> base = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const CandidateEvaluation e0 = evaluateCandidate(problem(), heavy, base);
  for (int b = 0; b < 3; ++b) {
    std::vector<PartChoice> c = base;
    c[static_cast<std::size_t>(b)].motor = 3;
    c[static_cast<std::size_t>(b)].screw = 3;
    const CandidateEvaluation e = evaluateCandidate(problem(), heavy, c);
    for (std::size_t a = 0; a < 3; ++a) {
      const bool dependent = std::find(loads[a].begin(), loads[a].end(), b) != loads[a].end();
      const double change =
          relative(e.actuators[a].summary.rms_force_N, e0.actuators[a].summary.rms_force_N);
      SCOPED_TRACE(std::to_string(b) + " on " + std::to_string(a));
      if (dependent)
        EXPECT_GT(change, 1e-6);
      else
        EXPECT_LT(change, 1e-14);
    }
  }
}

// A screened-out option fails the same check, at the same utilisation, in full evaluations with
// two different sets of other actuators' parts: it is infeasible in every machine, so screening
// never removes a feasible design (a fortiori one of the front).
TEST(ExhaustiveSearch, ScreeningRejectsOnlyOptionsThatFailInEveryMachine) {
  const std::vector<std::vector<PartChoice>> contexts = {{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                                                         {{2, 1, 1}, {2, 1, 1}, {2, 1, 2}}};
  std::size_t screened_out = 0;
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i < optionsPerActuator(small()); ++i) {
      const PartChoice option = decodeOption(small(), i);
      const ScreenResult r = screenOption(problem(), small(), a, option);
      if (r.pass) continue;
      ++screened_out;
      const std::string check = r.reason.substr(r.reason.find(": ") + 2);
      for (std::vector<PartChoice> c : contexts) {
        c[static_cast<std::size_t>(a)] = option;
        const CandidateEvaluation whole = evaluateCandidate(problem(), small(), c);
        const ActuatorEvaluation& e = whole.actuators[static_cast<std::size_t>(a)];
        SCOPED_TRACE(r.reason);
        EXPECT_FALSE(e.pass());
        if (check == "fit") {
          EXPECT_FALSE(e.fits);
        } else if (check == "speed") {
          EXPECT_FALSE(e.sizing.check(study::Limit::Speed).pass);
          EXPECT_LT(relative(e.sizing.check(study::Limit::Speed).utilisation_percent,
                             r.utilisation_percent),
                    1e-12);
        } else {
          const PartCheck* p = nullptr;
          for (const PartCheck& q : e.gearhead.checks)
            if (check == partLimitName(q.limit)) p = &q;
          for (const PartCheck& q : e.screw.checks)
            if (check == partLimitName(q.limit)) p = &q;
          ASSERT_NE(p, nullptr);
          EXPECT_FALSE(p->pass);
          EXPECT_LT(relative(p->utilisation_percent, r.utilisation_percent), 1e-12);
        }
      }
    }
  EXPECT_GT(screened_out, 0u);
}

TEST(ExhaustiveSearch, FrontAndRankingEqualTheBruteForce) {
  ExhaustiveOptions o;
  o.objectives = kThree;
  o.keep = 5;
  const ExhaustiveResult r = exhaustiveSearch(problem(), small(), o);
  const auto expected = bruteFront(kThree);
  ASSERT_GT(expected.size(), 1u);
  expectSameFront(r.front, expected, kThree);
  // The ranking: the feasible designs sorted by their objectives lexicographically.
  std::vector<const Brute*> feasible;
  for (const Brute& b : brute())
    if (b.feasible) feasible.push_back(&b);
  std::stable_sort(feasible.begin(), feasible.end(), [](const Brute* a, const Brute* b) {
    return pick(a->values, kThree) < pick(b->values, kThree);
  });
  ASSERT_EQ(r.ranked.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_TRUE(sameChoice(r.ranked[i].choice, feasible[i]->choice)) << i;
    EXPECT_LT(relative(r.ranked[i].objectives[0], feasible[i]->values[0]), 1e-12);
  }
  // The one group (the telescope's parts load the lift and the tilt) was enumerated jointly.
  ASSERT_EQ(r.groups.size(), 1u);
  EXPECT_TRUE(r.groups[0].joint);
  EXPECT_EQ(r.groups[0].feasible, static_cast<std::uint64_t>(feasible.size()));
  EXPECT_EQ(r.feasible_designs, static_cast<double>(feasible.size()));
  // The telescope, which nothing else loads, is judged alone first; only its passing options
  // pair.
  EXPECT_EQ(static_cast<double>(r.groups[0].evaluated),
            static_cast<double>(r.screened[2]) + r.groups[0].paired);
}

TEST(ExhaustiveSearch, CountsAddUp) {
  const ExhaustiveResult r = exhaustiveSearch(problem(), small());
  std::uint64_t rejected = 0, pruned = 0, screened = 0, options = 0;
  for (const auto& [reason, count] : r.rejected) {
    EXPECT_NE(reason.find(": "), std::string::npos) << reason;
    rejected += count;
  }
  for (const auto& [reason, count] : r.pruned) pruned += count;
  for (std::size_t a = 0; a < 3; ++a) {
    screened += r.screened[a];
    options += r.options[a];
  }
  EXPECT_EQ(r.feasible + r.passed_alone + rejected, r.evaluated);
  EXPECT_EQ(screened + pruned, options);
  EXPECT_EQ(options, 3u * 27u);
  // Independent count of the screening: the options of each actuator that screenOption passes.
  const auto kept = screenedOptions(problem(), small());
  for (std::size_t a = 0; a < 3; ++a) EXPECT_EQ(r.screened[a], kept[a].size());
  ASSERT_EQ(r.groups.size(), 1u);
  EXPECT_EQ(r.evaluated, r.groups[0].evaluated);
  // The telescope's options that pass, from full evaluations of the whole machine.
  std::uint64_t tele_pass = 0;
  for (const std::size_t i : kept[2])
    tele_pass += evaluateCandidate(problem(), small(),
                                   {decodeOption(small(), kept[0][0]),
                                    decodeOption(small(), kept[1][0]), decodeOption(small(), i)})
                     .actuators[2]
                     .pass();
  EXPECT_EQ(r.passed_alone, tele_pass);
  EXPECT_EQ(r.evaluated, kept[2].size() + kept[0].size() * kept[1].size() * tele_pass);
  // The plan: the same screening and groups, nothing evaluated.
  ExhaustiveOptions o;
  o.plan = ExhaustiveOptions::Plan::Screen;
  const ExhaustiveResult plan = exhaustiveSearch(problem(), small(), o);
  EXPECT_EQ(plan.evaluated, 0u);
  EXPECT_EQ(plan.screened, r.screened);
  EXPECT_EQ(plan.pruned, r.pruned);
  ASSERT_EQ(plan.groups.size(), 1u);
  EXPECT_EQ(plan.groups[0].options,
            static_cast<double>(kept[0].size() * kept[1].size() * kept[2].size()));
  EXPECT_TRUE(plan.front.empty() && !plan.has_closest);
  o.plan = ExhaustiveOptions::Plan::Alone;  // the telescope judged alone, nothing paired
  const ExhaustiveResult alone = exhaustiveSearch(problem(), small(), o);
  EXPECT_EQ(alone.evaluated, kept[2].size());
  EXPECT_EQ(alone.passed_alone, tele_pass);
  EXPECT_EQ(alone.groups.at(0).paired,
            static_cast<double>(kept[0].size() * kept[1].size() * tele_pass));
  EXPECT_TRUE(alone.front.empty() && !alone.has_closest);
}

// Two threads: the same front, ranking, closest and counts as one.
TEST(ExhaustiveSearch, TwoThreadsGiveTheSameResult) {
  ExhaustiveOptions o;
  o.keep = 4;
  const ExhaustiveResult one = exhaustiveSearch(problem(), small(), o);
  o.threads = 2;
  const ExhaustiveResult two = exhaustiveSearch(problem(), small(), o);
  expectSameFront(two.front, bruteFront(kThree), kThree);
  ASSERT_EQ(two.front.size(), one.front.size());
  ASSERT_EQ(two.ranked.size(), one.ranked.size());
  for (std::size_t i = 0; i < one.ranked.size(); ++i)
    EXPECT_TRUE(sameChoice(two.ranked[i].choice, one.ranked[i].choice)) << i;
  EXPECT_TRUE(sameChoice(two.closest.choice, one.closest.choice));
  EXPECT_EQ(two.evaluated, one.evaluated);
  EXPECT_EQ(two.feasible, one.feasible);
  EXPECT_EQ(two.passed_alone, one.passed_alone);
  EXPECT_EQ(two.rejected, one.rejected);
}

// The generic fixed point (forced with joint_limit 0, without the reduction by bodies that
// would choose the context fixed point) reaches the joint enumeration's front and optimum.
TEST(ExhaustiveSearch, FixedPointReachesTheBruteForceFront) {
  ExhaustiveOptions o;
  o.objectives = kThree;
  o.joint_limit = 0;
  o.reduce_by_bodies = false;
  o.keep = 1;  // the contexts are the front and the ranked designs
  const ExhaustiveResult r = exhaustiveSearch(problem(), small(), o);
  ASSERT_EQ(r.groups.size(), 1u);
  EXPECT_FALSE(r.groups[0].joint);
  EXPECT_TRUE(r.groups[0].converged);
  EXPECT_GE(r.groups[0].iterations, 2u);  // it left the lightest options it started from
  expectSameFront(r.front, bruteFront(kThree), kThree);

  o.objectives = {Objective::Energy};
  const ExhaustiveResult e = exhaustiveSearch(problem(), small(), o);
  const Brute* best = nullptr;
  for (const Brute& b : brute())
    if (b.feasible && (!best || b.values[0] < best->values[0])) best = &b;
  ASSERT_NE(best, nullptr);
  ASSERT_FALSE(e.ranked.empty());
  EXPECT_LT(relative(e.ranked[0].objectives[0], best->values[0]), 1e-12);
}

// The context fixed point over the telescope's body classes (forced with joint_limit 0): the
// lift and tilt solved exactly given a few of the telescope's classes, the front's pairs probed
// with the classes of the telescope's own front, until no new class comes on the front. On the
// small catalogue it reaches the brute force's front and optimum.
TEST(ExhaustiveSearch, ContextFixedPointReachesTheBruteForceFront) {
  ExhaustiveOptions o;
  o.objectives = kThree;
  o.joint_limit = 0;
  o.keep = 4;
  const ExhaustiveResult r = exhaustiveSearch(problem(), small(), o);
  ASSERT_EQ(r.groups.size(), 1u);
  const ExhaustiveResult::Group& g = r.groups[0];
  EXPECT_FALSE(g.joint);
  EXPECT_FALSE(r.closest_exact);  // a fixed point, not proven exact
  EXPECT_TRUE(g.converged);
  EXPECT_GE(g.iterations, 1u);
  // The telescope's classes: at most its passing options; fewer solved than there are.
  EXPECT_GE(g.contexts, 1u);
  EXPECT_LE(g.contexts, g.bodies);
  EXPECT_LE(g.bodies, r.passed_alone);
  expectSameFront(r.front, bruteFront(kThree), kThree);
  // The joint optimum: the best design lexicographically (the ranked beyond it are the best of
  // those evaluated, not proven to be the whole space's).
  const Brute* best = nullptr;
  for (const Brute& b : brute())
    if (b.feasible && (!best || pick(b.values, kThree) < pick(best->values, kThree))) best = &b;
  ASSERT_NE(best, nullptr);
  ASSERT_FALSE(r.ranked.empty());
  EXPECT_TRUE(sameChoice(r.ranked[0].choice, best->choice));
  EXPECT_LT(relative(r.ranked[0].objectives[0], best->values[0]), 1e-12);
  // Every evaluation counted once: feasible + passed (or judged) alone + rejected.
  std::uint64_t rejected = 0;
  for (const auto& [reason, n] : r.rejected) rejected += n;
  EXPECT_EQ(r.evaluated, r.feasible + r.passed_alone + rejected);
  // Two threads, and the deviations probing every class: the same front.
  o.threads = 2;
  expectSameFront(exhaustiveSearch(problem(), small(), o).front, bruteFront(kThree), kThree);
  o.probe_every_class = true;
  expectSameFront(exhaustiveSearch(problem(), small(), o).front, bruteFront(kThree), kThree);
}

// The context fixed point with the energy per shift at a payload mix (each part's mix energy
// summed over the three actuators, then the battery's affine map) and the mass: its front is the
// brute force's.
TEST(ExhaustiveSearch, ContextFixedPointWithTheShiftEnergy) {
  SelectionProblem p = problem();
  p.payload_mix = {{40.0, 0.25}, {100.0, 0.75}};
  const std::vector<Brute> designs = bruteForce(p, small(), screenedOptions(p, small()));
  const std::vector<Objective> objectives = {Objective::ShiftEnergy, Objective::Mass};
  ExhaustiveOptions o;
  o.objectives = objectives;
  o.joint_limit = 0;
  const ExhaustiveResult r = exhaustiveSearch(p, small(), o);
  ASSERT_EQ(r.groups.size(), 1u);
  EXPECT_FALSE(r.groups[0].joint);
  EXPECT_GE(r.groups[0].contexts, 1u);
  EXPECT_TRUE(r.groups[0].converged);
  const auto expected = frontOf(designs, objectives);
  ASSERT_GT(expected.size(), 1u);
  expectSameFront(r.front, expected, objectives);
}

// The catalogue of the reduction's tests: the small one with a gearhead of another ratio and a
// screw of another lead (sizes and masses the same), so that tilt options share their bodies.
Catalogue sharedBodiesCatalogue() {
  Catalogue cat = small();
  cat.gearheads.push_back(cat.gearheads[0]);
  cat.gearheads.back().gear.ratio *= 1.1;
  cat.gearheads.back().id += "-r";
  cat.screws.push_back(cat.screws[0]);
  cat.screws.back().lead_m *= 1.2;
  cat.screws.back().id += "-l";
  return cat;
}

// The lift and the tilt only (the first two slots) at the duty's strokes: the telescope, a
// group of its own, would multiply the brute force by its 45 options.
SelectionProblem liftAndTiltAtDutyStrokes() {
  SelectionProblem p = problem();
  sizeForDutyStrokes(p);
  p.slots.resize(2);
  return p;
}

// The energy per shift at a payload mix (a chain per payload, summed over the actuators, then
// the battery's affine map): the reduction compares the parts' mix energies, and its front is
// still the brute force's.
TEST(ExhaustiveSearch, ReductionByBodiesWithTheShiftEnergy) {
  const Catalogue cat = sharedBodiesCatalogue();
  SelectionProblem p = liftAndTiltAtDutyStrokes();
  p.payload_mix = {{40.0, 0.25}, {100.0, 0.75}};
  const std::vector<Brute> designs = bruteForce(p, cat, screenedOptions(p, cat));
  for (const std::vector<Objective>& objectives :
       {std::vector<Objective>{Objective::ShiftEnergy, Objective::Mass},
        std::vector<Objective>{Objective::ShiftEnergy, Objective::Price, Objective::Energy}}) {
    ExhaustiveOptions o;
    o.objectives = objectives;
    const ExhaustiveResult r = exhaustiveSearch(p, cat, o);
    ASSERT_EQ(r.groups.size(), 1u);
    EXPECT_TRUE(r.groups[0].reduced);
    const auto expected = frontOf(designs, objectives);
    ASSERT_GT(expected.size(), 1u);
    expectSameFront(r.front, expected, objectives);
  }
}

// The EMLAs sized for the duty's strokes, on a catalogue where tilt options share their bodies
// (a gearhead of another ratio and a screw of another lead, sizes and masses the same): the lift
// and tilt pairs reduced by the tilt's distinct bodies give the brute force's front, ranking and
// feasible count, and the joint enumeration's closest.
TEST(ExhaustiveSearch, ReductionByBodiesEqualsTheBruteForceAtDutyStrokes) {
  const Catalogue cat = sharedBodiesCatalogue();
  const SelectionProblem p = liftAndTiltAtDutyStrokes();
  const auto kept = screenedOptions(p, cat);
  const std::vector<Brute> designs = bruteForce(p, cat, kept);
  const auto expected = frontOf(designs, kThree);
  ASSERT_GT(expected.size(), 1u);

  ExhaustiveOptions o;
  o.objectives = kThree;
  o.keep = 6;
  const ExhaustiveResult r = exhaustiveSearch(p, cat, o);
  ASSERT_EQ(r.groups.size(), 1u);
  const ExhaustiveResult::Group& g = r.groups[0];
  EXPECT_TRUE(g.reduced && g.joint);
  // The tilt's distinct bodies: at most its distinct (motor, gearhead mass and length, screw
  // diameter, mass per metre and nut), fewer than its options that pass alone.
  std::set<std::tuple<std::size_t, double, double, double, double, double, double>> sizes;
  std::uint64_t tilt_pass = 0;
  for (const std::size_t i : kept[1]) {
    const PartChoice c = decodeOption(cat, i);
    if (!evaluateCandidate(p, cat, {decodeOption(cat, kept[0][0]), c}).actuators[1].pass())
      continue;
    ++tilt_pass;
    const GearheadEntry& gh = cat.gearheads[c.gearhead];
    const ScrewEntry& sc = cat.screws[c.screw];
    sizes.insert({c.motor, gh.mass_kg, gh.length_m, sc.nominal_diameter_m, sc.mass_per_metre_kg_m,
                  sc.nut_mass_kg, sc.nut_length_m});
  }
  EXPECT_EQ(r.passed_alone, tilt_pass);
  EXPECT_LE(g.bodies, sizes.size());
  EXPECT_LT(g.bodies, tilt_pass);
  // The tilt alone, then the lift once per tilt body.
  EXPECT_EQ(r.evaluated, kept[1].size() + kept[0].size() * g.bodies);

  expectSameFront(r.front, expected, kThree);
  std::vector<const Brute*> feasible;
  for (const Brute& b : designs)
    if (b.feasible) feasible.push_back(&b);
  EXPECT_EQ(r.feasible_designs, static_cast<double>(feasible.size()));
  std::stable_sort(feasible.begin(), feasible.end(), [](const Brute* a, const Brute* b) {
    return pick(a->values, kThree) < pick(b->values, kThree);
  });
  ASSERT_EQ(r.ranked.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_TRUE(sameChoice(r.ranked[i].choice, feasible[i]->choice)) << i;
    EXPECT_LT(relative(r.ranked[i].objectives[0], feasible[i]->values[0]), 1e-12);
  }
  // The joint enumeration: the same closest, on two threads too.
  o.reduce_by_bodies = false;
  const ExhaustiveResult joint = exhaustiveSearch(p, cat, o);
  EXPECT_FALSE(joint.groups[0].reduced);
  o.reduce_by_bodies = true;
  o.threads = 2;
  const ExhaustiveResult two = exhaustiveSearch(p, cat, o);
  for (const ExhaustiveResult* x : {&r, &two}) {
    EXPECT_TRUE(sameChoice(x->closest.choice, joint.closest.choice));
    EXPECT_EQ(x->feasible_designs, joint.feasible_designs);
  }
  expectSameFront(two.front, expected, kThree);
}

// The peak DC power couples every actuator: the machine is one group, and the front still
// equals the brute force's.
TEST(ExhaustiveSearch, PeakDcPowerFrontEqualsTheBruteForce) {
  const std::vector<Objective> objectives = {Objective::PeakDcPower, Objective::Price};
  ExhaustiveOptions o;
  o.objectives = objectives;
  const ExhaustiveResult r = exhaustiveSearch(problem(), small(), o);
  ASSERT_EQ(r.groups.size(), 1u);
  EXPECT_EQ(r.groups[0].actuators.size(), 3u);
  expectSameFront(r.front, bruteFront(objectives), objectives);
}

// The designs kept are bounded by `keep`, whatever the number of feasible designs.
TEST(ExhaustiveSearch, KeepsAtMostTheRankedBound) {
  ExhaustiveOptions o;
  o.keep = 2;
  const ExhaustiveResult r = exhaustiveSearch(problem(), small(), o);
  EXPECT_GT(r.feasible, 2u);
  EXPECT_EQ(r.ranked.size(), 2u);
  EXPECT_EQ(r.final_evaluations, r.front.size() + r.ranked.size() + 1);  // + the closest
  expectSameFront(r.front, bruteFront(kThree), kThree);
}

// Nothing feasible (a 1e9 h screw life): the closest design is the one of the lowest binding
// utilisation of every design, screened-out options included (a catalogue of 4 options per
// actuator, 64 designs, brute-forced whole).
TEST(ExhaustiveSearch, NamesTheClosestWhenNothingIsFeasible) {
  Catalogue tiny = small();
  tiny.motors = {small().motors[2]};
  tiny.gearheads = {small().gearheads[0], small().gearheads[1]};
  tiny.screws = {small().screws[1], small().screws[2]};
  const SelectionProblem p =
      selectionProblem(ref().in.model, shortMotion(), ref().in.emlas, 100.0, 1e9);
  const std::vector<std::vector<std::size_t>> all(3, {0, 1, 2, 3});
  const std::vector<Brute> designs = bruteForce(p, tiny, all);
  const Brute* closest = &designs.front();
  for (const Brute& b : designs) {
    EXPECT_FALSE(b.feasible);
    if (b.binding_u < closest->binding_u) closest = &b;
  }
  for (const auto& [screen, threads] :
       {std::pair(true, 1), std::pair(false, 1), std::pair(true, 2)}) {
    ExhaustiveOptions o;
    o.screen = screen;
    o.threads = static_cast<std::size_t>(threads);
    const ExhaustiveResult r = exhaustiveSearch(p, tiny, o);
    SCOPED_TRACE(std::to_string(screen) + " " + std::to_string(threads));
    EXPECT_TRUE(r.front.empty());
    EXPECT_TRUE(r.ranked.empty());
    EXPECT_EQ(r.feasible, 0u);
    EXPECT_EQ(r.feasible_designs, 0.0);
    ASSERT_TRUE(r.has_closest);
    EXPECT_LT(relative(r.closest.evaluation.binding_utilisation_percent, closest->binding_u),
              1e-12);
    EXPECT_EQ(r.closest.evaluation.binding, closest->binding);
    EXPECT_NE(r.closest.evaluation.binding.find("screw L10 life"), std::string::npos);
    EXPECT_TRUE(r.closest_exact);
  }
  // The group as a fixed point (joint_limit 0) where the telescope passes alone but no lift
  // option fits (mounts 0.1 m apart): its closest pass may take any pair, and finds the brute
  // force's closest; the result says that it is a fixed point.
  SelectionProblem q = selectionProblem(ref().in.model, shortMotion(), ref().in.emlas, 100.0, 1e4);
  q.slots[0].pin_length_at_zero_m = 0.1;
  const std::vector<Brute> unfit = bruteForce(q, tiny, all);
  const Brute* nearest = &unfit.front();
  for (const Brute& b : unfit) {
    EXPECT_FALSE(b.feasible);
    if (b.binding_u < nearest->binding_u) nearest = &b;
  }
  ExhaustiveOptions fixed;
  fixed.joint_limit = 0;
  const ExhaustiveResult f = exhaustiveSearch(q, tiny, fixed);
  ASSERT_EQ(f.groups.size(), 1u);
  EXPECT_FALSE(f.groups[0].joint);
  EXPECT_GT(f.passed_alone, 0u);
  ASSERT_TRUE(f.has_closest);
  EXPECT_LT(relative(f.closest.evaluation.binding_utilisation_percent, nearest->binding_u), 1e-12);
  EXPECT_EQ(f.closest.evaluation.binding, nearest->binding);
  EXPECT_FALSE(f.closest_exact);
  // A closest pass cut short says so.
  ExhaustiveOptions cut;
  cut.closest_limit = 0;
  EXPECT_FALSE(exhaustiveSearch(p, tiny, cut).closest_exact);
}

// Nothing feasible at 200 kg and a 10,000 h screw life on the whole small catalogue: the closest
// pass runs over hundreds of combinations, its entries on the workers. Its counts and closest are
// the same on 1, 2 and 3 threads and on repeated runs (they once hung on the threads' timing),
// with closest_limit cutting it too; the counts add up.
TEST(ExhaustiveSearch, TheClosestPassIsTheSameOnAnyThreadsAndRuns) {
  const SelectionProblem p =
      selectionProblem(ref().in.model, shortMotion(), ref().in.emlas, 200.0, 1e4);
  for (const std::uint64_t limit : {std::uint64_t{20000}, std::uint64_t{40}}) {
    ExhaustiveOptions o;
    o.closest_limit = limit;
    const ExhaustiveResult one = exhaustiveSearch(p, small(), o);
    SCOPED_TRACE("closest_limit " + std::to_string(limit));
    ASSERT_TRUE(one.front.empty());
    ASSERT_TRUE(one.has_closest);
    ASSERT_EQ(one.groups.size(), 1u);
    std::uint64_t rejected = 0;
    for (const auto& [reason, count] : one.rejected) rejected += count;
    EXPECT_EQ(one.feasible + one.passed_alone + rejected, one.evaluated);
    EXPECT_EQ(one.evaluated, one.groups[0].evaluated);
    // The pass does run (more than the telescope alone and the seed) and, limited, is cut.
    EXPECT_GT(one.evaluated, one.options[2] + 40);
    EXPECT_EQ(one.closest_exact, limit == 20000);
    for (const std::size_t threads : {2, 2, 2, 3, 2, 2}) {
      o.threads = threads;
      const ExhaustiveResult r = exhaustiveSearch(p, small(), o);
      SCOPED_TRACE(std::to_string(threads) + " threads");
      EXPECT_EQ(r.evaluated, one.evaluated);
      EXPECT_EQ(r.feasible, one.feasible);
      EXPECT_EQ(r.passed_alone, one.passed_alone);
      EXPECT_EQ(r.rejected, one.rejected);
      EXPECT_EQ(r.groups.at(0).evaluated, one.groups[0].evaluated);
      EXPECT_EQ(r.final_evaluations, one.final_evaluations);
      EXPECT_EQ(r.closest_exact, one.closest_exact);
      ASSERT_TRUE(r.has_closest);
      EXPECT_TRUE(sameChoice(r.closest.choice, one.closest.choice));
      EXPECT_EQ(r.closest.evaluation.binding_utilisation_percent,
                one.closest.evaluation.binding_utilisation_percent);
    }
  }
}

TEST(ExhaustiveSearch, RejectsNoObjectivesAndCancels) {
  ExhaustiveOptions o;
  o.objectives.clear();
  EXPECT_THROW(exhaustiveSearch(problem(), small(), o), std::invalid_argument);
  ExhaustiveOptions c;
  int calls = 0;
  c.check = [&calls] {
    if (++calls == 3) throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(exhaustiveSearch(problem(), small(), c), std::runtime_error);
  EXPECT_EQ(calls, 3);
  calls = 0;
  c.threads = 2;  // the check runs on the caller's thread; the other stops with it
  EXPECT_THROW(exhaustiveSearch(problem(), small(), c), std::runtime_error);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace hdmm::selection
