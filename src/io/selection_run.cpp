// The selection of `hdmm select` without its outputs (selection_run.hpp).
#include "hdmm/io/selection_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "hdmm/select/exhaustive_search.hpp"
#include "hdmm/select/nsga2_search.hpp"

namespace hdmm::io {
namespace {

std::string frontDesignFileName(std::size_t rank) {
  std::array<char, 40> b{};
  std::snprintf(b.data(), b.size(), "design_%03zu.yaml", rank);
  return b.data();
}

std::vector<std::pair<std::string, std::size_t>> rejectedByCount(
    const std::map<std::string, std::size_t>& counts) {
  std::vector<std::pair<std::string, std::size_t>> v(counts.begin(), counts.end());
  std::stable_sort(v.begin(), v.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return v;
}

double catalogueProductOf(const selection::Catalogue& c, std::size_t actuators) {
  const double per = static_cast<double>(c.motors.size()) *
                     static_cast<double>(c.gearheads.size()) * static_cast<double>(c.screws.size());
  double all = 1;
  for (std::size_t i = 0; i < actuators; ++i) all *= per;
  return all;
}

SearchOutcome exhaustiveSelection(const selection::SelectionProblem& problem,
                                  const selection::Catalogue& catalogue, const SelectionOptions& o,
                                  const CancellationCheck& check) {
  selection::ExhaustiveOptions eo;
  eo.objectives = o.objectives;
  eo.keep = o.keep_designs;
  eo.threads = std::max(1u, std::thread::hardware_concurrency());
  eo.check = check;
  const selection::ExhaustiveResult r = selection::exhaustiveSearch(problem, catalogue, eo);
  SearchOutcome out;
  out.candidates = r.designs;
  out.evaluated = r.evaluated;
  out.feasible = r.feasible_designs;
  out.evaluations_passed = r.feasible + r.passed_alone;
  std::map<std::string, std::size_t> reasons;
  for (const auto& [reason, n] : r.pruned) reasons["screened out: " + reason] += n;
  for (const auto& [reason, n] : r.rejected) reasons[reason] += n;
  out.rejected = rejectedByCount(reasons);
  const auto on_front = [&r](const selection::Design& d) {
    return std::any_of(r.front.begin(), r.front.end(),
                       [&d](const selection::Design& f) { return f.choice == d.choice; });
  };
  for (const selection::Design& d : r.ranked)
    out.designs.push_back({d.evaluation, on_front(d), ""});
  for (const selection::Design& f : r.front)  // the front is kept whole, ranked or not
    if (std::none_of(r.ranked.begin(), r.ranked.end(),
                     [&f](const selection::Design& d) { return d.choice == f.choice; }))
      out.designs.push_back({f.evaluation, true, ""});
  if (out.designs.empty() && r.has_closest)
    out.closest = SelectedDesign{r.closest.evaluation, false, ""};
  out.exact = r.closest_exact;
  for (const selection::ExhaustiveResult::Group& g : r.groups) {
    std::string names;
    for (const int a : g.actuators)
      names += (names.empty() ? "" : ", ") + problem.slots[static_cast<std::size_t>(a)].base.name;
    if (!g.joint) {
      std::string note = names + ": a fixed point (not proven exact), ";
      if (g.contexts > 0)
        note += std::to_string(g.contexts) + " of " + std::to_string(g.bodies) +
                " body classes of the self-contained member solved, ";
      note += (g.converged ? "converged after " : "not converged in ") +
              std::to_string(g.iterations) + " iterations";
      out.search_notes.push_back(std::move(note));
    }
    if (!g.closest_exact)
      out.search_notes.push_back(names +
                                 ": the closest pass reached its limit; the closest is "
                                 "the best found");
  }
  return out;
}

SearchOutcome nsga2Selection(const selection::SelectionProblem& problem,
                             const selection::Catalogue& catalogue, const SelectionOptions& o,
                             const CancellationCheck& check) {
  selection::Nsga2Options no;
  no.objectives = o.objectives;
  no.population = o.population;
  no.generations = static_cast<unsigned>(o.generations);
  no.seed = o.seed;
  no.continuous.gear_ratio = no.continuous.screw_lead = no.continuous.motor_scale = o.continuous;
  no.cancel = check;
  const selection::Nsga2Result r = selection::runNsga2(problem, catalogue, no);
  SearchOutcome out;
  out.candidates = catalogueProductOf(catalogue, problem.slots.size());
  out.evaluated = r.fitness_evaluations;
  out.evaluations_passed = r.feasible_evaluations;
  out.feasible = static_cast<double>(r.feasible_evaluations);
  std::map<std::string, std::size_t> reasons(r.rejected.begin(), r.rejected.end());
  out.rejected = rejectedByCount(reasons);
  auto owned = std::make_shared<std::vector<std::shared_ptr<const selection::DesignParts>>>();
  for (const selection::Nsga2Design& d : r.front) {
    owned->push_back(d.parts);
    out.designs.push_back({d.evaluation, true, ""});
  }
  if (r.closest) {
    owned->push_back(r.closest->parts);
    out.closest = SelectedDesign{r.closest->evaluation, false, ""};
  }
  out.owned_parts = owned;
  return out;
}

}  // namespace

selection::SelectionProblem studySelectionProblem(const StudyInputs& in, const IkResult& motion,
                                                  const SelectionOptions& options) {
  // The worst payload of the range: its largest.
  selection::SelectionProblem problem = selection::selectionProblem(
      in.model, motion, in.emlas, in.sweep.payloads_kg.back(), options.required_life_h);
  problem.emla_options = in.sweep.emla;
  problem.metric_options = in.sweep.metrics;
  if (std::ranges::find(options.objectives, selection::Objective::ShiftEnergy) !=
      options.objectives.end()) {
    problem.payload_mix = options.payload_mix;
    problem.battery = in.battery;
  }
  if (options.duty_strokes) selection::sizeForDutyStrokes(problem);
  for (selection::ActuatorSlot& slot : problem.slots) {
    slot.body.layout = options.layout;
    slot.mounting.buckling_fixity = options.buckling_fixity;
    slot.mounting.whirling_support = options.whirling_support;
  }
  return problem;
}

SearchOutcome searchDesigns(const selection::SelectionProblem& problem,
                            const selection::Catalogue& catalogue, const SelectionOptions& options,
                            const CancellationCheck& check) {
  return options.search == SearchMethod::Nsga2
             ? nsga2Selection(problem, catalogue, options, check)
             : exhaustiveSelection(problem, catalogue, options, check);
}

SelectionRun runSelection(const selection::SelectionProblem& problem,
                          const selection::Catalogue& catalogue, const SelectionOptions& options,
                          std::string config_file, std::string catalogue_folder,
                          const CancellationCheck& check) {
  SelectionRun run;
  SelectionReport& report = run.report;
  report.config_file = std::move(config_file);
  report.catalogue_folder = std::move(catalogue_folder);
  report.method = options.search == SearchMethod::Nsga2 ? "nsga2" : "exhaustive";
  report.payload_kg = problem.payload_kg;
  report.required_life_h = options.required_life_h;
  report.objectives = options.objectives;
  const auto searched = std::chrono::steady_clock::now();
  SearchOutcome found = searchDesigns(problem, catalogue, options, check);
  report.search_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - searched).count();
  report.candidates = found.candidates;
  report.evaluated = found.evaluated;
  report.feasible = found.feasible;
  report.evaluations_passed = found.evaluations_passed;
  report.rejected = std::move(found.rejected);
  report.designs = std::move(found.designs);
  report.closest = std::move(found.closest);
  report.exact = found.exact;
  report.search_notes = std::move(found.search_notes);
  for (std::size_t i = 0; i < report.designs.size(); ++i)
    if (report.designs[i].on_front) report.designs[i].config_file = frontDesignFileName(i + 1);
  run.owned_parts = std::move(found.owned_parts);
  return run;
}

}  // namespace hdmm::io
