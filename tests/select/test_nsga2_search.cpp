// NSGA-II over the small catalogue (3 motors x 3 gearheads x 3 screws) for the reference crane
// at 100 kg and a required screw life of 1000 h, on a short motion (every 100th sample of the
// reference duty, so that the brute force is cheap). The lift and the tilt vary over all
// 27 x 27 joint combinations; the telescope keeps its reference parts (a direct actuator: its
// parts do not load the others; the whole product, 27^3, is too dear for a test). The roller
// nuts are taken 2 cm shorter than the fixture's: at its 0.10 m they miss the reference mounts
// by 1 cm and no design would be feasible; so 8 of the 729 are, and the search must find them.
// The exhaustive front comes from an independent route: every joint combination through
// evaluateCandidate and nonDominated.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/select/nsga2_search.hpp"
#include "select/small_catalogue.hpp"
#include "study/reference_study.hpp"

namespace hdmm::selection {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

const Catalogue& small() { return test::smallCatalogue(); }

const Catalogue& fitted() {
  static const Catalogue c = [] {
    Catalogue f = small();
    for (ScrewEntry& s : f.screws)
      if (s.type == ScrewType::Roller) s.nut_length_m -= 0.02;
    return f;
  }();
  return c;
}

const Catalogue& sample() {
  static const Catalogue c =
      io::loadCatalogue(std::string(HDMM_CONFIG_DIR) + "/../catalogues/sample");
  return c;
}

constexpr std::size_t kStride = 100;

const IkResult& shortMotion() {
  static const IkResult m = [] {
    IkResult r = ref().motion;
    r.samples.clear();
    for (std::size_t k = 0; k < ref().motion.samples.size(); k += kStride)
      r.samples.push_back(ref().motion.samples[k]);
    return r;
  }();
  return m;
}

const SelectionProblem& problem() {
  static const SelectionProblem p =
      selectionProblem(ref().in.model, shortMotion(), ref().in.emlas, 100.0, 1000.0);
  return p;
}

const std::vector<Objective> kAll = {Objective::Energy, Objective::Mass, Objective::Price,
                                     Objective::PeakDcPower};
const PartChoice kTelescope = {2, 1, 1};  // the reference telescope parts

// Every lift x tilt combination, the telescope fixed.
struct Exhaustive {
  std::vector<std::vector<PartChoice>> designs;
  std::vector<CandidateEvaluation> evaluations;
  std::vector<std::vector<double>> feasible_objectives;
  std::vector<std::vector<double>> front;  // objectives of the exhaustive Pareto front
};

const Exhaustive& exhaustive() {
  static const Exhaustive e = [] {
    Exhaustive x;
    for (std::size_t lm = 0; lm < 3; ++lm)
      for (std::size_t lg = 0; lg < 3; ++lg)
        for (std::size_t ls = 0; ls < 3; ++ls)
          for (std::size_t tm = 0; tm < 3; ++tm)
            for (std::size_t tg = 0; tg < 3; ++tg)
              for (std::size_t ts = 0; ts < 3; ++ts) {
                std::vector<PartChoice> d = {{lm, lg, ls}, {tm, tg, ts}, kTelescope};
                x.evaluations.push_back(evaluateCandidate(problem(), fitted(), d));
                x.designs.push_back(d);
                if (x.evaluations.back().feasible())
                  x.feasible_objectives.push_back(objectiveValues(x.evaluations.back(), kAll));
              }
    for (const std::size_t i : nonDominated(x.feasible_objectives))
      x.front.push_back(x.feasible_objectives[i]);
    return x;
  }();
  return e;
}

Nsga2Options searchOptions(bool threads) {
  Nsga2Options o;
  o.objectives = kAll;
  o.allowed = {{}, {}, {{kTelescope.motor}, {kTelescope.gearhead}, {kTelescope.screw}}};
  o.population = 32;
  o.generations = 40;
  o.seed = 20261218;
  o.threads = threads;
  return o;
}

const Nsga2Result& serialRun() {
  static const Nsga2Result r = runNsga2(problem(), fitted(), searchOptions(false));
  return r;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

TEST(Nsga2Search, FindsTheExhaustiveFrontWithinOnePercent) {
  const Exhaustive& x = exhaustive();
  ASSERT_EQ(x.designs.size(), 729u);
  ASSERT_EQ(x.feasible_objectives.size(), 8u);
  ASSERT_EQ(x.front.size(), 3u);
  const Nsga2Result& r = serialRun();
  ASSERT_FALSE(r.front.empty());
  for (const std::vector<double>& p : x.front) {
    bool near = false;
    for (const Nsga2Design& d : r.front) {
      bool all = true;
      for (std::size_t i = 0; i < p.size(); ++i)
        all = all && relative(d.objectives[i], p[i]) <= 0.01;
      near = near || all;
    }
    EXPECT_TRUE(near) << "front point energy " << p[0] << " J, mass " << p[1] << " kg, price "
                      << p[2] << " EUR, peak " << p[3] << " W not reached";
  }
  // Each design NSGA-II returns is a feasible joint combination of the brute force, with the
  // same numbers, and no brute-force design dominates it.
  for (const Nsga2Design& d : r.front) {
    ASSERT_EQ(d.actuators.size(), 3u);
    EXPECT_TRUE(d.evaluation.feasible());
    std::vector<PartChoice> c;
    for (const ActuatorDesign& a : d.actuators) c.push_back(a.choice);
    const CandidateEvaluation direct = evaluateCandidate(problem(), fitted(), c);
    EXPECT_EQ(objectiveValues(direct, kAll), d.objectives);
    for (const std::vector<double>& p : x.feasible_objectives)
      EXPECT_FALSE(dominates(p, d.objectives));
  }
  EXPECT_EQ(r.generations, 40u);
  EXPECT_EQ(r.fitness_calls, 32u * 41u);  // the initial population and 40 generations of offspring
  // The cache: at most the 729 distinct designs, the scale reference and the front's evaluations.
  EXPECT_LE(r.evaluations, 729u + 1u + r.front.size());
}

TEST(Nsga2Search, TheSameSeedGivesTheSameFrontSerialOrOnThreads) {
  const Nsga2Result& a = serialRun();
  const Nsga2Result b = runNsga2(problem(), fitted(), searchOptions(true));
  ASSERT_EQ(a.front.size(), b.front.size());
  for (std::size_t i = 0; i < a.front.size(); ++i) {
    EXPECT_EQ(a.front[i].objectives, b.front[i].objectives);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(a.front[i].actuators[k].choice.motor, b.front[i].actuators[k].choice.motor);
      EXPECT_EQ(a.front[i].actuators[k].choice.gearhead, b.front[i].actuators[k].choice.gearhead);
      EXPECT_EQ(a.front[i].actuators[k].choice.screw, b.front[i].actuators[k].choice.screw);
    }
  }
  EXPECT_EQ(a.fitness_calls, b.fitness_calls);
  EXPECT_EQ(a.feasible_in_population, b.feasible_in_population);
}

// The counts too: on threads (batch_fitness, the new vectors of a generation evaluated at once)
// they are those of pagmo's serial calls in turn, run after run, though a generation of the
// 729-design space repeats vectors (a duplicate evaluated twice at once once counted twice).
TEST(Nsga2Search, TheCountsAreTheSameSerialOrOnThreadsRunAfterRun) {
  const Nsga2Result& a = serialRun();
  EXPECT_LT(a.fitness_evaluations, a.fitness_calls);  // cache hits: vectors repeat
  std::size_t rejected = 0;
  for (const auto& [reason, n] : a.rejected) rejected += n;
  EXPECT_EQ(rejected + a.feasible_evaluations, a.fitness_evaluations);
  for (int run = 0; run < 4; ++run) {
    const Nsga2Result b = runNsga2(problem(), fitted(), searchOptions(true));
    SCOPED_TRACE("run " + std::to_string(run));
    EXPECT_EQ(b.fitness_calls, a.fitness_calls);
    EXPECT_EQ(b.evaluations, a.evaluations);
    EXPECT_EQ(b.fitness_evaluations, a.fitness_evaluations);
    EXPECT_EQ(b.feasible_evaluations, a.feasible_evaluations);
    EXPECT_EQ(b.rejected, a.rejected);
    EXPECT_EQ(b.archive_refused, a.archive_refused);
    EXPECT_EQ(b.feasible_in_population, a.feasible_in_population);
    ASSERT_EQ(b.front.size(), a.front.size());
    for (std::size_t i = 0; i < a.front.size(); ++i)
      EXPECT_EQ(b.front[i].objectives, a.front[i].objectives);
  }
  // A cache smaller than a generation: its evictions replayed in turn too.
  Nsga2Options small = searchOptions(false);
  small.cache_size = 5;
  small.generations = 10;
  const Nsga2Result c = runNsga2(problem(), fitted(), small);
  small.threads = true;
  const Nsga2Result d = runNsga2(problem(), fitted(), small);
  EXPECT_EQ(d.fitness_evaluations, c.fitness_evaluations);
  EXPECT_EQ(d.rejected, c.rejected);
  EXPECT_EQ(d.evaluations, c.evaluations);
  EXPECT_GT(c.fitness_evaluations, runNsga2(problem(), fitted(),
                                            [&] {
                                              Nsga2Options o = small;
                                              o.cache_size = 4096;
                                              return o;
                                            }())
                                       .fitness_evaluations);  // the small cache misses more
}

// The archive keeps the front points that the final population's crowding may drop: with the
// same seed (the archive does not change the evolution), every point of a run without it is
// matched or dominated by a point of the run with it. The evaluations are accounted for: each
// feasible, or rejected for its binding check, a name that brute-force designs bind on.
TEST(Nsga2Search, TheArchiveKeepsTheFrontAndTheEvaluationsAreAccounted) {
  Nsga2Options with = searchOptions(false), without = with;
  with.generations = without.generations = 4;
  without.archive_size = 0;
  const Nsga2Result a = runNsga2(problem(), fitted(), with);
  const Nsga2Result b = runNsga2(problem(), fitted(), without);
  EXPECT_GE(a.front.size(), b.front.size());
  for (const Nsga2Design& d : b.front) {
    bool covered = false;
    for (const Nsga2Design& e : a.front)
      covered = covered || e.objectives == d.objectives || dominates(e.objectives, d.objectives);
    EXPECT_TRUE(covered);
  }
  std::size_t rejected = 0;
  for (const auto& [reason, n] : a.rejected) {
    rejected += n;
    bool seen = false;
    for (const CandidateEvaluation& c : exhaustive().evaluations)
      seen = seen || (!c.feasible() && c.binding == reason);
    EXPECT_TRUE(seen) << reason;
  }
  EXPECT_EQ(rejected + a.feasible_evaluations, a.fitness_evaluations);
  EXPECT_GT(a.fitness_evaluations, 0u);
  EXPECT_EQ(a.archive_refused, 0u);
  EXPECT_EQ(a.fitness_evaluations, b.fitness_evaluations);  // the same evolution
}

// The penalty keeps the dominance of the feasible designs and puts every infeasible one behind
// them: the non-dominated set of the penalised fitness of all 729 designs is the exhaustive
// front.
TEST(Nsga2Search, ThePenaltyKeepsTheFeasibleFront) {
  const Exhaustive& x = exhaustive();
  const Nsga2Problem udp(problem(), fitted(), searchOptions(false));
  std::vector<std::vector<double>> penalised;
  double worst_feasible = -1, best_infeasible = 2;
  for (const CandidateEvaluation& c : x.evaluations) {
    penalised.push_back(udp.penalised(c));
    for (const double v : penalised.back())
      if (c.feasible())
        worst_feasible = std::max(worst_feasible, v);
      else
        best_infeasible = std::min(best_infeasible, v);
  }
  EXPECT_LT(worst_feasible, 1.0);
  EXPECT_GE(best_infeasible, 1.0);
  std::vector<std::vector<double>> front;
  for (const std::size_t i : nonDominated(penalised))
    front.push_back(objectiveValues(x.evaluations[i], kAll));
  std::sort(front.begin(), front.end());
  std::vector<std::vector<double>> expected = x.front;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(front, expected);
}

TEST(Nsga2Search, CatalogueValuesOfTheContinuousVariablesGiveTheCatalogueEntries) {
  const std::vector<PartChoice> choice = {{0, 0, 0}, {1, 0, 0}, kTelescope};
  const CandidateEvaluation direct = evaluateCandidate(problem(), small(), choice);
  const DesignParts parts = designParts(small(), catalogueDesign(small(), choice));
  const CandidateEvaluation c = evaluateCandidate(problem(), parts.emlaParts());
  EXPECT_EQ(c.energy_J, direct.energy_J);
  EXPECT_EQ(c.mass_kg, direct.mass_kg);
  EXPECT_EQ(c.price_EUR, direct.price_EUR);
  EXPECT_EQ(c.peak_dc_power_W, direct.peak_dc_power_W);
  EXPECT_EQ(c.binding, direct.binding);
  EXPECT_EQ(c.binding_utilisation_percent, direct.binding_utilisation_percent);
  EXPECT_EQ(parts.gearheads[0].id, small().gearheads[0].id);
}

// The scaled motor against the family laws' own checks (docs/catalogue-sample.md section 2):
// the 19 N m lift motor scaled to 12 N m has J 8.29 kg cm^2, mass 8.54 kg, tau_e 4.8 ms, a stall
// copper loss of 300 W (12/19)^0.675 = 220.0 W (from this motor's 299.8 W: 219.85 W) and an
// iron loss of 55.4 W at 3000 min^-1 (from this motor's 80.1 W: 55.5 W); 95 EUR per N m less.
TEST(Nsga2Search, TheScaledMotorFollowsTheFamilyLaws) {
  const MotorEntry& lift = small().motors[0];
  const emla::MotorParams& p0 = lift.motor;
  const double m0 = 1.5 * p0.pole_pairs * p0.pm_flux_linkage_Wb * p0.rated_current_A;
  ASSERT_NEAR(m0, 19.0, 1e-2);
  const double k = 12.0 / m0;
  const MotorEntry s = scaledMotor(lift, k);
  const emla::MotorParams& p = s.motor;
  EXPECT_NEAR(1.5 * p.pole_pairs * p.pm_flux_linkage_Wb * p.rated_current_A, 12.0, 1e-12);
  EXPECT_NEAR(p.rotor_inertia_kg_m2, 8.29e-4, 0.005e-4);
  EXPECT_NEAR(s.mass_kg, 8.54, 0.005);
  EXPECT_NEAR(p.d_inductance_H / p.stator_resistance_ohm, 4.8e-3, 0.05e-3);
  const double copper0 = 1.5 * p0.stator_resistance_ohm * p0.rated_current_A * p0.rated_current_A;
  EXPECT_NEAR(copper0, 299.79, 0.005);
  // 299.79 W x 220.0 / 300 (the docs' ratio, to its 4 digits)
  EXPECT_NEAR(1.5 * p.stator_resistance_ohm * p.rated_current_A * p.rated_current_A, 219.85, 0.02);
  const double we = 5 * 314.159265;  // 3000 min^-1, 5 pole pairs
  EXPECT_NEAR(p.hysteresis_W_s_rad * we + p.eddy_W_s2_rad2 * we * we, 55.5, 0.05);
  EXPECT_NEAR(s.price_EUR, 2400 - 95 * (19.00015 - 12), 0.001);  // 95 EUR per N m (M-p)
  EXPECT_EQ(p.pm_flux_linkage_Wb, p0.pm_flux_linkage_Wb);        // the same winding
  EXPECT_EQ(p.max_speed_rad_s, p0.max_speed_rad_s);
  EXPECT_EQ(s.drive_max_current_A, lift.drive_max_current_A);
  EXPECT_EQ(s.source.basis, Basis::Derived);
  EXPECT_THROW(scaledMotor(lift, 0), std::invalid_argument);
}

// The sample catalogue's NPT035 frame (ratios 3, 4, 5, 7, 8, 10): at i = 3.5 every number is
// the mean of i = 3 and i = 4 (T2N 102 and 130 N m, J1 4.0e-4 and 2.8e-4 kg m^2).
TEST(Nsga2Search, AGearheadBetweenTwoRatiosOfItsFrame) {
  std::size_t i3 = 0;
  while (sample().gearheads[i3].id != "npt035-i3") ++i3;
  const auto [lo, hi] = frameRatioRange(sample(), i3);
  EXPECT_EQ(lo, 3.0);
  EXPECT_EQ(hi, 10.0);
  const GearheadEntry g = gearheadAtRatio(sample(), i3, 3.5);
  EXPECT_EQ(g.gear.ratio, 3.5);
  EXPECT_NEAR(g.rated_output_torque_N_m, 116.0, 1e-12);
  EXPECT_NEAR(g.gear.inertia_kg_m2, 3.4e-4, 1e-18);
  EXPECT_EQ(g.mass_kg, 9.4);
  EXPECT_EQ(g.source.basis, Basis::Derived);
  EXPECT_THROW(gearheadAtRatio(sample(), i3, 10.5), std::invalid_argument);
  const ScrewEntry& s0 = small().screws[0];
  const ScrewEntry s = screwWithLead(s0, 0.012);
  EXPECT_EQ(s.lead_m, 0.012);
  EXPECT_EQ(s.efficiency_forward, s0.efficiency_forward);
  EXPECT_EQ(s.dynamic_load_rating_N, s0.dynamic_load_rating_N);
}

// The ratio variable u in [0, 1] spans the chosen gearhead's frame log-uniformly: i = 3 (10/3)^u
// for NPT035, 3 to 10; NPT025 at u = 1 is its i = 10; NPT005 (4 to 10) at u = ln(5/4)/ln(10/4)
// is i = 5. The parts are fixed, so the ratios are the only dimensions.
TEST(Nsga2Search, TheRatioVariableSpansTheFrame) {
  auto at = [](const std::string& id) {
    std::size_t i = 0;
    while (sample().gearheads[i].id != id) ++i;
    return i;
  };
  Nsga2Options o;
  o.continuous.gear_ratio = true;
  o.allowed = {
      {{0}, {at("npt035-i3")}, {0}}, {{0}, {at("npt025-i5")}, {0}}, {{0}, {at("npt005-i5")}, {0}}};
  const Nsga2Problem udp(problem(), sample(), o);
  EXPECT_EQ(udp.get_bounds().first, std::vector<double>(3, 0.0));
  EXPECT_EQ(udp.get_bounds().second, std::vector<double>(3, 1.0));
  EXPECT_EQ(udp.get_nix(), 0u);
  const double u5 = std::log(5.0 / 4.0) / std::log(10.0 / 4.0);
  const auto d = udp.decode({0.0, 1.0, u5});
  EXPECT_EQ(d[0].gear_ratio, 3.0);
  EXPECT_EQ(d[1].gear_ratio, 10.0);
  EXPECT_NEAR(d[2].gear_ratio, 5.0, 1e-14);
  EXPECT_NEAR(udp.decode({0.5, 0.0, 0.0})[0].gear_ratio, std::sqrt(30.0), 1e-14);
  EXPECT_THROW(udp.decode({0.5}), std::invalid_argument);
}

// With the continuous variables on, every design kept is feasible, its variables within their
// ranges, and its evaluation that of its parts built again from its values.
TEST(Nsga2Search, ContinuousVariablesStayInTheirRangesAndReproduce) {
  Nsga2Options o = searchOptions(true);
  o.objectives = {Objective::Energy, Objective::Mass};
  o.continuous.gear_ratio = o.continuous.screw_lead = o.continuous.motor_scale = true;
  o.continuous.lead_scale_min = 0.8;
  o.continuous.lead_scale_max = 1.25;
  o.continuous.motor_scale_min = 0.7;
  o.continuous.motor_scale_max = 1.4;
  o.population = 16;
  o.generations = 10;
  const Nsga2Result r = runNsga2(problem(), fitted(), o);
  ASSERT_FALSE(r.front.empty());
  for (const Nsga2Design& d : r.front) {
    for (std::size_t a = 0; a < 2; ++a) {
      const ActuatorDesign& v = d.actuators[a];
      EXPECT_GE(v.motor_scale, 0.7);
      EXPECT_LE(v.motor_scale, 1.4);
      const double lead = fitted().screws[v.choice.screw].lead_m;
      EXPECT_GE(v.lead_m, 0.8 * lead * (1 - 1e-15));
      EXPECT_LE(v.lead_m, 1.25 * lead * (1 + 1e-15));
      // The small catalogue's gearheads are one per frame: their ratio cannot move.
      EXPECT_EQ(v.gear_ratio, fitted().gearheads[v.choice.gearhead].gear.ratio);
    }
    const DesignParts parts = designParts(fitted(), d.actuators);
    const CandidateEvaluation c = evaluateCandidate(problem(), parts.emlaParts());
    EXPECT_TRUE(c.feasible());
    EXPECT_EQ(objectiveValues(c, o.objectives), d.objectives);
  }
}

// The fixture's own roller nuts miss the mounts: with the tilt fixed, no lift design of the 27
// is feasible, and the search names the one of the least violation, that of the brute force.
TEST(Nsga2Search, NamesTheClosestDesignWhenNoneIsFeasible) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < 3; ++m)
    for (std::size_t g = 0; g < 3; ++g)
      for (std::size_t s = 0; s < 3; ++s) {
        const CandidateEvaluation c =
            evaluateCandidate(problem(), small(), {{m, g, s}, {1, 0, 0}, kTelescope});
        ASSERT_FALSE(c.feasible());
        least = std::min(least, c.binding_utilisation_percent);
      }
  Nsga2Options o = searchOptions(false);
  o.allowed[1] = {{1}, {0}, {0}};
  o.population = 12;
  o.generations = 10;
  const Nsga2Result r = runNsga2(problem(), small(), o);
  EXPECT_TRUE(r.front.empty());
  EXPECT_EQ(r.feasible_in_population, 0u);
  ASSERT_TRUE(r.closest.has_value());
  EXPECT_FALSE(r.closest->evaluation.feasible());
  EXPECT_EQ(r.closest->evaluation.binding_utilisation_percent, least);
}

TEST(Nsga2Search, RejectsBadOptionsAndStopsWhenCancelled) {
  Nsga2Options o = searchOptions(false);
  o.population = 30;
  EXPECT_THROW(runNsga2(problem(), small(), o), std::invalid_argument);
  o = searchOptions(false);
  o.objectives = {Objective::Energy};
  EXPECT_THROW(runNsga2(problem(), small(), o), std::invalid_argument);
  o = searchOptions(false);
  o.allowed[0].motors = {3};
  EXPECT_THROW(runNsga2(problem(), small(), o), std::invalid_argument);
  o = searchOptions(false);
  o.allowed.pop_back();
  EXPECT_THROW(runNsga2(problem(), small(), o), std::invalid_argument);
  o = searchOptions(false);
  o.population = 8;
  int calls = 0;
  o.cancel = [&calls] {
    if (++calls == 3) throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(runNsga2(problem(), small(), o), std::runtime_error);
  EXPECT_EQ(calls, 3);  // before the start, before generations 1 and 2
}

}  // namespace
}  // namespace hdmm::selection
