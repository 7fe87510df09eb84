#pragma once
// A selection as `hdmm select` makes it, with no console or file output: the problem of the
// study's motion at its largest payload set up from the config's selection section, the search
// (exhaustive or NSGA-II, selection/), and its result in the form the outputs take (the kept
// feasible designs ranked, the front marked, the rejections by reason). The CLI and the Python
// package both call it, so that their results are the same, bit for bit.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hdmm/io/select_config.hpp"
#include "hdmm/io/selection_output.hpp"
#include "hdmm/io/study_config.hpp"
#include "hdmm/select/candidate.hpp"
#include "hdmm/select/catalogue.hpp"
#include "hdmm/support/cancellation.hpp"

namespace hdmm::io {

// The problem of `in` (loaded with the trajectory and emla) on `motion` at the largest payload
// of the study's grid, as the options ask: the required life, the EMLA and metric options of
// the sweep, the payload mix and battery when the shift energy is an objective, the duty
// strokes, the layout and the screw end fixities. It points into in.model and `motion`.
selection::SelectionProblem studySelectionProblem(const StudyInputs& in, const IkResult& motion,
                                                  const SelectionOptions& options);

struct SearchOutcome {
  double candidates = 0;  // the catalogue product over the actuators
  std::size_t evaluated = 0;
  double feasible = 0;  // machine designs (exhaustive), or evaluated feasible (NSGA-II)
  // Evaluations that passed every check: evaluated = passed + the rejected ones that were
  // evaluated (the screened-out options never are).
  std::size_t evaluations_passed = 0;
  std::vector<std::pair<std::string, std::size_t>> rejected;  // largest count first
  std::vector<SelectedDesign> designs;                        // ranked
  std::optional<SelectedDesign> closest;
  bool exact = false;                     // the exhaustive search's, with nothing below
  std::vector<std::string> search_notes;  // why not exact
  // Parts made by the search (NSGA-II's continuous variables), which the designs point to.
  std::shared_ptr<const void> owned_parts;
};

// `check` is called before every evaluation on the caller's thread (it may throw to cancel).
SearchOutcome searchDesigns(const selection::SelectionProblem& problem,
                            const selection::Catalogue& catalogue, const SelectionOptions& options,
                            const CancellationCheck& check = {});

struct SelectionRun {
  SelectionReport report;  // its designs point into the problem, the catalogue and owned_parts
  std::shared_ptr<const void> owned_parts;
};

// searchDesigns, timed (report.search_s, the only field that differs between two runs), and
// the report of it: every design on the front named design_<rank>.yaml (its runnable config).
// `config_file` and `catalogue_folder` name the inputs in the report.
SelectionRun runSelection(const selection::SelectionProblem& problem,
                          const selection::Catalogue& catalogue, const SelectionOptions& options,
                          std::string config_file, std::string catalogue_folder,
                          const CancellationCheck& check = {});

}  // namespace hdmm::io
