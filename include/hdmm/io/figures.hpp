#pragma once
// Figures rendered by gnuplot: a self-contained script (data inline as datablocks, output
// names relative to its folder) is written next to the data and run there, so that
// `cd DIR && gnuplot NAME.gp` re-renders it (gnuplot_runner.hpp runs it). Paths are quoted as
// gnuplot strings; failures throw FigureError with one line.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdmm/emla/efficiency_map.hpp"
#include "hdmm/io/gnuplot_runner.hpp"

namespace hdmm::io {

// Load samples to overlay: speed and signed force of an actuator.
struct OperatingPoints {
  std::vector<double> speed_m_s, force_N;
};

struct FigureFiles {
  std::filesystem::path script, svg, png;
};

// A number as gnuplot data or script text, printf-formatted; NaN for a non-finite value (in
// data: invalid, so a gap in a line; gnuplot 5.4 draws no gap at a missing value such as "?").
std::string gnuplotNumber(double v, const char* fmt = "%.6g");

// A gnuplot single-quoted string literal ('' for '); FigureError on control characters.
std::string gnuplotString(const std::string& text);

// A script's two passes over one multiplot `body`: SVG, then PNG (pngcairo when built in); each
// pass starts from gnuplot's defaults and `setup`, as the body leaves settings changed.
std::string renderPasses(const std::string& stem, int width, int height, const std::string& setup,
                         const std::string& body);
// The house style of every figure (grid, border, tics, fonts).
extern const std::string kFigureStyle;
// Writes a script whole; FigureError (one line) when it cannot.
void writeFigureScript(const std::filesystem::path& path, const std::string& text);

// FigureError unless the figure's SVG and PNG exist and are not empty.
void expectRendered(const FigureFiles& files);

// The efficiency-map figure of one actuator (the paper's Fig. 6): motoring panel on top,
// generating below, filled contours of the DC-bus efficiency in %, the peak (solid) and
// continuous (dashed) envelopes, the peak efficiency marked; points with v < 0 are drawn
// mirrored through the origin (the drivetrain is symmetric in the sign of motion), reduced
// to one per display cell. Writes dir/stem.gp and renders dir/stem.svg and dir/stem.png.
FigureFiles writeEfficiencyMapFigure(const std::filesystem::path& dir, const std::string& stem,
                                     const emla::EfficiencyMap& motoring,
                                     const emla::EfficiencyMap& generating,
                                     const OperatingPoints* points = nullptr,
                                     const GnuplotOptions& options = {});
// The same figure's script only, to render later (runGnuplotAll); stale SVG and PNG removed.
FigureFiles writeEfficiencyMapScript(const std::filesystem::path& dir, const std::string& stem,
                                     const emla::EfficiencyMap& motoring,
                                     const emla::EfficiencyMap& generating,
                                     const OperatingPoints* points = nullptr);

}  // namespace hdmm::io
