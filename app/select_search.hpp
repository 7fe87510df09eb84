#pragma once
// The search `hdmm select` runs (exhaustive or NSGA-II, selection/), its result in the form the
// outputs take: the kept feasible designs ranked, the front marked, the rejections by reason.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hdmm/io/select_config.hpp"
#include "hdmm/io/selection_output.hpp"
#include "hdmm/support/cancellation.hpp"

namespace hdmm::app {

struct SearchOutcome {
  double candidates = 0;  // the catalogue product over the actuators
  std::size_t evaluated = 0;
  double feasible = 0;  // machine designs (exhaustive), or evaluated feasible (NSGA-II)
  // Evaluations that passed every check: evaluated = passed + the rejected ones that were
  // evaluated (the screened-out options never are).
  std::size_t evaluations_passed = 0;
  std::vector<std::pair<std::string, std::size_t>> rejected;  // largest count first
  std::vector<io::SelectedDesign> designs;                    // ranked
  std::optional<io::SelectedDesign> closest;
  bool exact = false;                     // the exhaustive search's, with nothing below
  std::vector<std::string> search_notes;  // why not exact
  // Parts made by the search (NSGA-II's continuous variables), which the designs point to.
  std::shared_ptr<const void> owned_parts;
};

SearchOutcome searchDesigns(const selection::SelectionProblem& problem,
                            const selection::Catalogue& catalogue,
                            const io::SelectionOptions& options, const CancellationCheck& check);

}  // namespace hdmm::app
