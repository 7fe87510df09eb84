#include "hdmm/io/selection_report.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hdmm/io/report_html.hpp"
#include "hdmm/io/xml_text.hpp"

namespace hdmm::io {
namespace {

using selection::Objective;

// The axes: the first two objectives; with one, the rank against it.
std::array<const char*, 2> axisTitles(Objective o) {
  switch (o) {
    case Objective::Energy:
      return {"battery energy per cycle (kJ)", "kJ"};
    case Objective::Mass:
      return {"EMLA mass (kg)", "kg"};
    case Objective::Price:
      return {"price (EUR)", "EUR"};
    case Objective::PeakDcPower:
      return {"peak DC power (kW)", "kW"};
    case Objective::ShiftEnergy:
      return {"battery energy per shift at the payload mix (kWh)", "kWh"};
  }
  return {"", ""};
}

// In the unit of the axis title: kJ, kW and kWh read better than J and W.
double axisValue(const selection::CandidateEvaluation& c, Objective o) {
  const double v = selection::objectiveValue(c, o);
  if (o == Objective::ShiftEnergy) return v / 3.6e6;
  return o == Objective::Energy || o == Objective::PeakDcPower ? v / 1e3 : v;
}

std::string cellNumber(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "-";
  std::array<char, 48> b{};
  std::snprintf(b.data(), b.size(), f, v);
  return b.data();
}

}  // namespace

FigureFiles writeParetoFigure(const std::filesystem::path& dir, const SelectionReport& r,
                              const GnuplotOptions& options) {
  const bool two = r.objectives.size() >= 2;
  const Objective ox = r.objectives.front();
  const Objective oy = two ? r.objectives[1] : ox;
  std::size_t front = 0;
  for (const SelectedDesign& d : r.designs) front += d.on_front ? 1 : 0;
  std::ostringstream data;
  data << "$kept << EOD\n";
  for (std::size_t i = 0; i < r.designs.size(); ++i) {
    const selection::CandidateEvaluation& c = r.designs[i].evaluation;
    // Ranks labelled: all of a front of up to 20, else the first and every tenth.
    const bool label = r.designs[i].on_front && (front <= 20 || i % 10 == 0);
    data << (two ? gnuplotNumber(axisValue(c, ox)) : std::to_string(i + 1)) << ' '
         << gnuplotNumber(axisValue(c, oy)) << ' ' << (r.designs[i].on_front ? 1 : 0) << ' '
         << i + 1 << ' ' << (label ? 1 : 0) << '\n';
  }
  data << "EOD\n";
  std::ostringstream body;
  body << "  set xlabel " << gnuplotString(two ? axisTitles(ox)[0] : "rank") << "\n"
       << "  set ylabel " << gnuplotString(axisTitles(oy)[0]) << "\n"
       << "  set key top right\n"
       << "  set title "
       << gnuplotString("hdmm select: " + std::to_string(r.designs.size()) +
                        " feasible designs kept of " + std::to_string(r.evaluated) +
                        " evaluated, at " + cellNumber(r.payload_kg, "%g") + " kg")
       << "\n"
       << "  plot $kept using 1:($3 == 0 ? $2 : NaN) with points pt 7 ps 0.8 lc rgb '#9e9e9e' "
          "title 'kept, dominated', \\\n"
       << "       $kept using 1:($3 == 1 ? $2 : NaN) with points pt 7 ps 1.3 lc rgb '#c0392b' "
          "title 'Pareto front', \\\n"
       << "       $kept using 1:($5 == 1 ? $2 : NaN):(sprintf('%d', $4)) with labels offset "
          "char 0.8,0.6 font ',10' notitle\n";
  const std::string text = data.str() + renderPasses("pareto", 900, 600, kFigureStyle, body.str());
  const FigureFiles files{dir / "pareto.gp", dir / "pareto.svg", dir / "pareto.png"};
  writeFigureScript(files.script, text);
  runGnuplot(dir, files.script.filename().string(), options);
  expectRendered(files);
  return files;
}

void writeSelectionHtml(std::ostream& o, const SelectionReport& r, bool figure_rendered) {
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>hdmm select</title>\n<style>" << kReportCss << "</style>\n</head>\n<body>\n"
    << "<h1>hdmm select</h1>\n<p>Config <code>" << xmlEscaped(r.config_file)
    << "</code>, catalogue <code>" << xmlEscaped(r.catalogue_folder) << "</code>; checks at "
    << cellNumber(r.payload_kg, "%g") << "&nbsp;kg (the largest payload of the study) and a "
    << "required screw life of " << cellNumber(r.required_life_h, "%g") << "&nbsp;h; search "
    << xmlEscaped(r.method) << ", " << r.evaluated << " candidates evaluated of "
    << cellNumber(r.candidates, "%.4g") << " in the catalogue product, "
    << cellNumber(r.feasible, "%.0f") << " feasible designs, in " << cellNumber(r.search_s, "%.2f")
    << "&nbsp;s.</p>\n";
  o << "<h2 id=\"verdict\">Verdict</h2>\n<p>";
  if (!r.designs.empty()) {
    const SelectedDesign& best = r.designs.front();
    o << "Feasible designs found. The first ranked: " << xmlEscaped(designParts(best.evaluation))
      << "; its binding check is " << xmlEscaped(best.evaluation.binding) << " at "
      << cellNumber(best.evaluation.binding_utilisation_percent, "%.1f") << "&nbsp;%.";
  } else if (r.closest) {
    o << "<strong>No candidate is feasible.</strong> The closest, "
      << xmlEscaped(designParts(r.closest->evaluation)) << ", misses on "
      << xmlEscaped(r.closest->evaluation.binding) << " at "
      << cellNumber(r.closest->evaluation.binding_utilisation_percent, "%.1f") << "&nbsp;%.";
  } else {
    o << "<strong>No candidate was evaluated.</strong>";
  }
  o << "</p>\n<h2 id=\"front\">Pareto front</h2>\n";
  if (figure_rendered)
    o << "<figure><a href=\"pareto.svg\"><img src=\"pareto.png\" alt=\"Pareto front\"></a>"
      << "<figcaption>The kept feasible designs in the plane of the first two objectives; the "
         "front in red, labelled with its rank (every tenth of a long front).</figcaption>"
         "</figure>\n";
  else
    o << "<p class=\"note\">Figure skipped (--no-figures).</p>\n";
  o << "<table>\n<tr><th>rank</th>";
  for (const Objective ob : selection::kObjectives)
    o << "<th>" << selection::objectiveKey(ob) << "</th>";
  o << "<th>binding check</th><th>use&nbsp;%</th><th class=\"name\">parts</th><th>config</th>"
       "</tr>\n";
  for (std::size_t i = 0; i < r.designs.size(); ++i) {
    const SelectedDesign& d = r.designs[i];
    if (!d.on_front) continue;
    const selection::CandidateEvaluation& c = d.evaluation;
    o << "<tr><td>" << i + 1 << "</td>";
    for (const Objective ob : selection::kObjectives)
      o << "<td>" << cellNumber(selection::objectiveValue(c, ob)) << "</td>";
    o << "<td>" << xmlEscaped(c.binding) << "</td><td>"
      << cellNumber(c.binding_utilisation_percent, "%.1f") << "</td><td class=\"name\">"
      << xmlEscaped(designParts(c)) << "</td><td>";
    if (!d.config_file.empty())
      o << "<a href=\"" << xmlEscaped(d.config_file) << "\">" << xmlEscaped(d.config_file)
        << "</a>";
    o << "</td></tr>\n";
  }
  o << "</table>\n<p class=\"note\">Every design's margins, check by check, are in "
       "<a href=\"designs.csv\">designs.csv</a> and <a href=\"selection.json\">selection.json"
       "</a>; <code>hdmm run</code> on a design's config reproduces its energy and motor and "
       "drive checks.</p>\n";
  o << "<h2 id=\"rejected\">Rejected candidates</h2>\n<table>\n<tr><th class=\"name\">reason"
       "</th><th>candidates</th></tr>\n";
  for (const auto& [reason, count] : r.rejected)
    o << "<tr><td class=\"name\">" << xmlEscaped(reason) << "</td><td>" << count << "</td></tr>\n";
  o << "</table>\n</body>\n</html>\n";
}

}  // namespace hdmm::io
