#pragma once
// The figure and report.html of `hdmm select`: the kept feasible designs in the plane of the
// first two objectives with the Pareto front drawn, and one self-contained page with the
// verdict, the front's designs (their parts, binding check and runnable config), the rejection
// counts and, when nothing is feasible, the closest candidate and what it misses.
#include <filesystem>
#include <ostream>

#include "hdmm/io/figures.hpp"
#include "hdmm/io/selection_output.hpp"

namespace hdmm::io {

// Writes dir/pareto.gp and renders pareto.svg and pareto.png; FigureError on failure.
FigureFiles writeParetoFigure(const std::filesystem::path& dir, const SelectionReport& report,
                              const GnuplotOptions& options = {});

// `figure_rendered` false: the page says the figure was skipped (--no-figures).
void writeSelectionHtml(std::ostream& out, const SelectionReport& report, bool figure_rendered);

}  // namespace hdmm::io
