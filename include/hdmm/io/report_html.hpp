#pragma once
// report.html of a study: one self-contained page (no external CSS, scripts or fonts) that
// states the model options, the warnings, the sizing, battery and sensitivity tables, and
// shows the figures as relative links to the PNG and SVG files beside it.
#include <ostream>
#include <string>
#include <vector>

#include "hdmm/io/study_figures.hpp"
#include "hdmm/io/study_output.hpp"

namespace hdmm::io {

// The pages' shared style sheet (report.html of `hdmm run` and of `hdmm select`).
extern const char* const kReportCss;

// `figures` in the order shown; with figures_rendered false the page says they were skipped.
void writeReportHtml(std::ostream& out, const StudyReport& report,
                     const std::vector<StudyFigure>& figures, bool figures_rendered);

}  // namespace hdmm::io
