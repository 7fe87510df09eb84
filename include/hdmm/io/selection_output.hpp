#pragma once
// Writers of `hdmm select`'s results: designs.csv (the ranked feasible designs with every
// check's utilisation), pareto.csv (those on the front), rejections.csv (the candidates
// rejected, by reason) and selection.json (all of it, with the search's counts).
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "hdmm/select/objectives.hpp"

namespace hdmm::io {

struct SelectedDesign {
  selection::CandidateEvaluation evaluation;  // its parts must outlive the writing
  bool on_front = false;
  std::string config_file;  // its runnable config, relative to the results; "" when none
};

struct SelectionReport {
  std::string config_file, catalogue_folder;
  std::string method;  // "exhaustive" or "nsga2"
  double payload_kg = 0, required_life_h = 0;
  std::vector<selection::Objective> objectives;
  double candidates = 0;  // the whole-machine product of the catalogue (a double: it may be huge)
  std::size_t evaluated = 0;  // candidate evaluations (of coupled groups, or whole machines)
  // Feasible machine designs (exhaustive: all of the catalogue's), or NSGA-II's feasible
  // evaluations.
  double feasible = 0;
  std::size_t evaluations_passed = 0;                         // that passed every check
  std::vector<std::pair<std::string, std::size_t>> rejected;  // reason, count
  std::vector<SelectedDesign> designs;                        // feasible, best first
  std::optional<SelectedDesign> closest;  // when none is feasible: the lowest binding use
  double search_s = 0;
  // The exhaustive search's front and closest are the whole space's (false: NSGA-II, or a
  // fixed point, or a closest pass cut short, said in `search_notes`).
  bool exact = false;
  std::vector<std::string> search_notes;
};

// The designs (all, or only those on the front), a row each: rank, front, the four objectives,
// the binding check, then per actuator its parts, energy, mass, price and each check's
// utilisation (actuator_check_utilisation_percent).
void writeDesignsCsv(std::ostream& out, const SelectionReport& report, bool front_only);
void writeRejectionsCsv(std::ostream& out, const SelectionReport& report);
void writeSelectionJson(std::ostream& out, const SelectionReport& report);

// One line for people: the design's parts per actuator, "lift: spm-19Nm-6000 + npt035-i3 +
// prs-30x10; tilt: ...".
std::string designParts(const selection::CandidateEvaluation& c);

}  // namespace hdmm::io
