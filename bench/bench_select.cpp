// The selection's costs on the reference duty (8 pi s at 1 kHz, three EMLAs, the small test
// catalogue's reference parts) at 200 kg: building the regressor of the six actuator bodies
// (the lift's and tilt's barrels and rods, the boom and the extension) once per motion, one
// whole-machine candidate through it, and the direct route for the same design (the inverse
// kinematics, inverse dynamics at every sample for a model holding the candidate's bodies, then
// the EMLA chain on stored series), for the ratio. Issue 13's goal: <= 2 ms per candidate and >=
// 50x below the direct route. NSGA-II over the sample catalogue (population 64, 100 generations, on
// pagmo's threads, at the duty's strokes as configs/xs031.yaml; 10 generations beside it: the peak
// heap grows with the population and the bounded cache, not with the designs evaluated).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>

#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/io/study_config.hpp"
#include "hdmm/select/candidate.hpp"
#include "hdmm/select/exhaustive_search.hpp"
#include "hdmm/select/nsga2_search.hpp"
#include "support/heap_counter.hpp"

namespace {

struct Selection {
  hdmm::io::StudyInputs in = hdmm::io::loadStudy(std::string(HDMM_CONFIG_DIR) + "/xs031.yaml",
                                                 {.trajectory = true, .emla = true});
  hdmm::IkResult motion = hdmm::solveInverseKinematics(in.model, *in.trajectory, in.ik);
  hdmm::selection::Catalogue catalogue =
      hdmm::io::loadCatalogue(std::string(HDMM_TEST_DATA_DIR) + "/catalogue/small");
  hdmm::selection::SelectionProblem problem =
      hdmm::selection::selectionProblem(in.model, motion, in.emlas, 200.0, 10000.0);
  std::vector<hdmm::selection::PartChoice> design = {{0, 0, 0}, {1, 0, 0}, {2, 1, 1}};
};

const Selection& selection() {
  static const Selection s;
  return s;
}

void BM_SelectionRegressor(benchmark::State& state) {
  const Selection& s = selection();
  for (auto _ : state) {
    auto p = hdmm::selection::selectionProblem(s.in.model, s.motion, s.in.emlas, 200.0, 1e4);
    benchmark::DoNotOptimize(p.regressor.Y.data());
  }
}
BENCHMARK(BM_SelectionRegressor)->Unit(benchmark::kMillisecond);

void BM_Candidate(benchmark::State& state) {
  const Selection& s = selection();
  for (auto _ : state) {
    auto c = hdmm::selection::evaluateCandidate(s.problem, s.catalogue, s.design);
    benchmark::DoNotOptimize(c.energy_J);
  }
  // Summed over the threads (Google Benchmark adds counters across them).
  state.counters["candidates_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Candidate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Candidate)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_CandidateDirectRoute(benchmark::State& state) {
  const Selection& s = selection();
  const auto c = hdmm::selection::evaluateCandidate(s.problem, s.catalogue, s.design);
  hdmm::Model model = s.in.model;
  std::vector<hdmm::emla::EmlaParams> emlas;
  for (std::size_t i = 0; i < c.actuators.size(); ++i) {
    const hdmm::Actuator& act = model.actuators[i];
    if (act.kind == hdmm::ActuatorKind::Linear) {
      model.inertias[act.barrel_joint] = c.actuators[i].bodies.barrel;
      model.inertias[act.rod_joint] = c.actuators[i].bodies.rod;
    } else {  // the telescope's parts in the boom and the extension
      const auto d = hdmm::selection::directParts(s.problem.slots[i], c.actuators[i].bodies);
      const int boom = model.joints[act.joint].parent;
      model.inertias[boom] = model.inertias[boom] + d.host;
      model.inertias[act.joint] = model.inertias[act.joint] + d.moving;
    }
    emlas.push_back(c.actuators[i].emla);
  }
  for (auto _ : state) {  // the direct route: inverse kinematics, RNEA, the EMLA chain
    const hdmm::IkResult motion = hdmm::solveInverseKinematics(model, *s.in.trajectory, s.in.ik);
    auto runs = hdmm::study::runActuatorsDirect<double>(
        model, motion, emlas, 200.0, s.problem.emla_options, s.problem.metric_options);
    benchmark::DoNotOptimize(runs.data());
  }
}
BENCHMARK(BM_CandidateDirectRoute)->Unit(benchmark::kMillisecond);

// The exhaustive search of catalogues/sample on the reference problem at 200 kg (the full duty).
// BM_ExhaustiveSampleScreen times the plan (screening, and the members that nothing else loads
// judged alone). Counters: the options per actuator, those left by screening, the evaluations
// alone and the combinations the joint enumeration then pairs (the sum over the groups). When
// that count at the measured cost of one whole candidate on two threads exceeds kBudget_s,
// BM_ExhaustiveSample does not run the search and reports the count and the estimate instead
// (as its error message). A group whose members judged alone all fail counts the closest pass's
// limit.
const hdmm::selection::Catalogue& sampleCatalogue() {
  static const hdmm::selection::Catalogue c =
      hdmm::io::loadCatalogue(std::string(HDMM_CONFIG_DIR) + "/../catalogues/sample");
  return c;
}

void BM_ExhaustiveSampleScreen(benchmark::State& state) {
  const Selection& s = selection();
  hdmm::selection::ExhaustiveOptions o;
  o.plan = hdmm::selection::ExhaustiveOptions::Plan::Alone;
  o.threads = 2;
  hdmm::selection::ExhaustiveResult plan;
  for (auto _ : state) plan = hdmm::selection::exhaustiveSearch(s.problem, sampleCatalogue(), o);
  double joint = 0;
  for (const auto& g : plan.groups) joint += g.paired;
  state.counters["alone_evaluations"] = static_cast<double>(plan.evaluated);
  state.counters["passed_alone"] = static_cast<double>(plan.passed_alone);
  state.counters["options"] = static_cast<double>(plan.options.at(0));
  for (std::size_t a = 0; a < plan.screened.size(); ++a)
    state.counters["screened_" + std::to_string(a)] = static_cast<double>(plan.screened[a]);
  state.counters["joint_evaluations"] = joint;
}
BENCHMARK(BM_ExhaustiveSampleScreen)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ExhaustiveSample(benchmark::State& state) {
  constexpr double kBudget_s = 600;
  constexpr std::size_t kThreads = 2;
  const Selection& s = selection();
  hdmm::selection::ExhaustiveOptions o;
  o.plan = hdmm::selection::ExhaustiveOptions::Plan::Alone;
  o.threads = kThreads;
  const auto plan = hdmm::selection::exhaustiveSearch(s.problem, sampleCatalogue(), o);
  double joint = 0;  // with the closest pass's limit where nothing passed alone
  for (const auto& g : plan.groups)
    if (g.joint) joint += g.paired > 0 ? g.paired : static_cast<double>(o.closest_limit);
  const auto t0 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(hdmm::selection::evaluateCandidate(s.problem, s.catalogue, s.design));
  const double candidate_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["joint_evaluations"] = joint;
  state.counters["candidate_ms"] = 1e3 * candidate_s;
  if (joint * candidate_s / kThreads > kBudget_s) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "not run: %.0f evaluations at %.1f ms each, at least %.0f s on %zu threads",
                  joint, 1e3 * candidate_s, joint * candidate_s / kThreads, kThreads);
    state.SkipWithError(why);
    for (auto _ : state) {
    }
    return;
  }
  hdmm::selection::ExhaustiveOptions search;
  search.threads = kThreads;
  hdmm::selection::ExhaustiveResult r;
  for (auto _ : state) {
    r = hdmm::selection::exhaustiveSearch(s.problem, sampleCatalogue(), search);
    benchmark::DoNotOptimize(r.front.data());
  }
  state.counters["evaluated"] = static_cast<double>(r.evaluated);
  state.counters["feasible"] = static_cast<double>(r.feasible);
  state.counters["front"] = static_cast<double>(r.front.size());
}
BENCHMARK(BM_ExhaustiveSample)->Unit(benchmark::kSecond)->Iterations(1);

// The same search with the EMLAs sized for the strokes the duty uses (`stroke: duty`, as
// configs/xs031.yaml selects), where screening leaves thousands of lift options. The telescope's
// parts load the lift and the tilt: one group of three, a fixed point over the telescope's body
// classes, each solved with the lift and tilt pairs reduced by the tilt's distinct bodies
// (docs/method.md §8.6). Counters: the options after screening, the evaluations that passed
// alone (the telescope's, the tilt's per class solved), the telescope's classes and those solved,
// the iterations and whether they converged, the evaluations in all, the feasible designs found
// and the front; cpu_s is the process's CPU time (both threads), the real time the benchmark's.
// The reference problem as configs/xs031.yaml sets it: the EMLAs sized for the duty's strokes.
const hdmm::selection::SelectionProblem& dutyProblem() {
  static const hdmm::selection::SelectionProblem problem = [] {
    const Selection& s = selection();
    hdmm::selection::SelectionProblem p = s.problem;
    p.emla_options = s.in.sweep.emla;
    p.metric_options = s.in.sweep.metrics;
    hdmm::selection::sizeForDutyStrokes(p);
    return p;
  }();
  return problem;
}

void BM_ExhaustiveSampleDuty(benchmark::State& state) {
  const hdmm::selection::SelectionProblem& problem = dutyProblem();
  hdmm::selection::ExhaustiveOptions o;
  o.threads = 2;
  hdmm::selection::ExhaustiveResult r;
  const std::clock_t c0 = std::clock();
  for (auto _ : state) {
    r = hdmm::selection::exhaustiveSearch(problem, sampleCatalogue(), o);
    benchmark::DoNotOptimize(r.front.data());
  }
  state.counters["cpu_s"] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  state.counters["options"] = static_cast<double>(r.options.at(0));
  for (std::size_t a = 0; a < r.screened.size(); ++a)
    state.counters["screened_" + std::to_string(a)] = static_cast<double>(r.screened[a]);
  const auto& g = r.groups.at(0);
  state.counters["passed_alone"] = static_cast<double>(r.passed_alone);
  state.counters["joint"] = g.joint ? 1 : 0;
  state.counters["telescope_classes"] = static_cast<double>(g.bodies);
  state.counters["contexts"] = static_cast<double>(g.contexts);
  state.counters["iterations"] = static_cast<double>(g.iterations);
  state.counters["converged"] = g.converged ? 1 : 0;
  state.counters["evaluated"] = static_cast<double>(r.evaluated);
  state.counters["feasible_designs"] = r.feasible_designs;
  state.counters["front"] = static_cast<double>(r.front.size());
}
BENCHMARK(BM_ExhaustiveSampleDuty)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
// NSGA-II on the reference problem at the duty's strokes (configs/xs031.yaml's), 64 x `range`.
void BM_Nsga2Sample(benchmark::State& state) {
  const hdmm::selection::SelectionProblem& problem = dutyProblem();
  static const hdmm::selection::Catalogue sample =
      hdmm::io::loadCatalogue(std::string(HDMM_CONFIG_DIR) + "/../catalogues/sample");
  hdmm::selection::Nsga2Options o;
  o.population = 64;
  o.generations = static_cast<unsigned>(state.range(0));
  o.seed = 13;
  // A first population alone, so that the threads' own buffers exist before the count.
  hdmm::selection::Nsga2Options warm = o;
  warm.generations = 0;
  hdmm::selection::Nsga2Result r = hdmm::selection::runNsga2(problem, sample, warm);
  hdmm::bench::HeapCounter heap;
  for (auto _ : state) {
    r = hdmm::selection::runNsga2(problem, sample, o);
    benchmark::DoNotOptimize(r.front.data());
  }
  state.counters["peak_heap_MB"] = heap.peakMegabytes();
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["fitness_calls"] = static_cast<double>(r.fitness_calls);
  state.counters["front"] = static_cast<double>(r.front.size());
  state.counters["feasible_in_population"] = static_cast<double>(r.feasible_in_population);
}
BENCHMARK(BM_Nsga2Sample)
    ->Arg(100)
    ->Arg(10)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
