#include "hdmm/io/figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

namespace hdmm::io {
namespace {

namespace fs = std::filesystem;
using emla::EfficiencyMap;

// |force| of the peak envelope at column j, within the grid (0 when nothing is inside).
double envelopeAbs_N(const EfficiencyMap& m, int j) {
  const double f = std::abs(m.peak.force_N[j]), top = std::abs(m.grid.force_N.back());
  return std::isnan(f) ? 0.0 : std::min(f, top);
}

// The map as gnuplot grid data, one block per speed, force in kN, efficiency in %, on a grid
// fitted to the peak envelope: n points from 0 to the envelope force, interpolated linearly
// along the column, the last inside value held up to the envelope (less than a cell). So the
// fill ends on the envelope line instead of in a staircase.
void mapBlock(std::ostream& out, const std::string& name, const EfficiencyMap& m) {
  out << '$' << name << " << EOD\n# speed_m_s force_kN efficiency_dc_percent\n";
  const int n = static_cast<int>(m.grid.force_N.size());
  const double df = std::max(std::abs(m.grid.force_N[1] - m.grid.force_N[0]), 1e-300);
  for (int j = 0; j < static_cast<int>(m.grid.speed_m_s.size()); ++j) {
    const double sign = m.quadrant == emla::Quadrant::Motoring ? 1 : -1;
    const double top = envelopeAbs_N(m, j);
    for (int k = 0; k < n; ++k) {
      const double f = top * k / (n - 1);
      const int i = std::min(static_cast<int>(f / df), n - 2);
      const double t = std::clamp(f / df - i, 0.0, 1.0);
      const double a = m.efficiency_dc(i, j), b = m.efficiency_dc(i + 1, j);
      const double eta = std::isnan(a) ? b : std::isnan(b) ? a : a + t * (b - a);
      out << gnuplotNumber(m.grid.speed_m_s[j]) << ' ' << gnuplotNumber(sign * f / 1e3) << ' '
          << gnuplotNumber(100 * eta) << '\n';
    }
    out << '\n';
  }
  out << "EOD\n";
}

void envelopeBlock(std::ostream& out, const std::string& name, const EfficiencyMap& m) {
  out << '$' << name << " << EOD\n# speed_m_s peak_force_kN continuous_force_kN\n";
  for (std::size_t j = 0; j < m.peak.speed_m_s.size(); ++j)
    out << gnuplotNumber(m.peak.speed_m_s[j]) << ' ' << gnuplotNumber(m.peak.force_N[j] / 1e3)
        << ' ' << gnuplotNumber(m.continuous.force_N[j] / 1e3) << '\n';
  out << "EOD\n";
}

// Points of one quadrant (v >= 0 after mirroring), one per cell of a 400 x 400 raster of the
// panel: the shape and extremes of the cloud survive, a 1 kHz duty cycle does not bloat the SVG.
void pointsBlock(std::ostream& out, const std::string& name, const OperatingPoints* points,
                 bool motoring, double v_max, double f_range) {
  out << '$' << name << " << EOD\n# speed_m_s force_kN\n";
  std::set<std::pair<long, long>> cells;
  if (!(v_max > 0)) v_max = 1;
  if (!(f_range > 0)) f_range = 1;
  const std::size_t n = points ? std::min(points->speed_m_s.size(), points->force_N.size()) : 0;
  for (std::size_t k = 0; k < n; ++k) {
    double v = points->speed_m_s[k], f = points->force_N[k];
    if (!std::isfinite(v) || !std::isfinite(f)) continue;
    if (v < 0) v = -v, f = -f;
    if ((f >= 0) != motoring) continue;
    const auto cell = std::make_pair(std::lround(400 * v / v_max), std::lround(400 * f / f_range));
    if (!cells.insert(cell).second) continue;
    out << gnuplotNumber(v) << ' ' << gnuplotNumber(f / 1e3) << '\n';
  }
  if (cells.empty()) out << "NaN NaN\n";  // an empty datablock is a plot error
  out << "EOD\n";
}

// Contour levels and colour range from the peak efficiency (%): every 2 % over the top 8 %,
// every 5 % below down to 50 %, then every 10 %; the palette spends most colours near the top.
struct Levels {
  double lo = 0, hi = 0;
  std::string list, palette;
};
Levels levels(double peak_percent) {
  Levels l;
  l.hi = std::clamp(std::ceil(peak_percent), 10.0, 100.0);
  l.lo = std::max(0.0, l.hi - 50);
  const double top = std::floor(peak_percent);
  std::vector<double> x;
  for (double v = top; v > top - 8.5 && v > l.lo; v -= 2) x.push_back(v);
  for (double v = 5 * std::floor((top - 9) / 5); v >= 50 && v > l.lo; v -= 5) x.push_back(v);
  for (double v = 10 * std::floor(std::min(x.empty() ? top : x.back(), 50.0) / 10 - 1e-9); v > l.lo;
       v -= 10)
    x.push_back(v);
  for (auto it = x.rbegin(); it != x.rend(); ++it) {
    if (!l.list.empty()) l.list += ',';
    l.list += gnuplotNumber(*it);
  }
  // Viridis-like stops at absolute efficiencies (gnuplot scales the positions to cbrange).
  const double h = l.hi, span = l.hi - l.lo;
  std::ostringstream pal;
  pal << '(' << gnuplotNumber(l.lo) << " '#30123b', " << gnuplotNumber(h - 0.6 * span)
      << " '#3b528b', " << gnuplotNumber(h - 0.3 * span) << " '#21918c', "
      << gnuplotNumber(h - 0.14 * span) << " '#5ec962', " << gnuplotNumber(h - 0.05 * span)
      << " '#c8e020', " << gnuplotNumber(h) << " '#fde725')";
  l.palette = pal.str();
  return l;
}

std::string peakText(const emla::PeakEfficiency& p) {
  if (std::isnan(p.efficiency)) return "no defined efficiency";
  return "η_{max} = " + gnuplotNumber(100 * p.efficiency, "%.1f") + " % at " +
         gnuplotNumber(p.speed_m_s, "%.3g") + " m/s, " + gnuplotNumber(p.force_N / 1e3, "%.3g") +
         " kN";
}

// One panel: pm3d map, contour lines and labels, envelopes, points, the peak marked.
void panel(std::ostream& s, const std::string& q, const EfficiencyMap& m, double v_max, double top,
           double bottom, bool first, bool has_points) {
  const emla::PeakEfficiency pk = emla::peakEfficiency(m);
  const bool mot = m.quadrant == emla::Quadrant::Motoring;
  const double f_kN = std::abs(m.grid.force_N.back()) / 1e3;
  s << "  set tmargin at screen " << gnuplotNumber(top) << "; set bmargin at screen "
    << gnuplotNumber(bottom) << '\n'
    << "  set xrange [0:" << gnuplotNumber(v_max) << "]\n"
    << "  set yrange ["
    << (mot ? "0:" + gnuplotNumber(f_kN * 1.05) : gnuplotNumber(-f_kN * 1.05) + ":0") << "]\n"
    << "  set title '" << emla::quadrantName(m.quadrant)
    << (mot ? " (F > 0, v > 0, η = P_{load} / P_{dc}):  "
            : " (F < 0, v > 0, η = P_{dc} / P_{load}):  ")
    << peakText(pk) << "'\n"
    << "  " << (first ? "set colorbox" : "unset colorbox") << '\n'
    << "  "
    << (first ? "unset key; unset xlabel" : "set key; set xlabel 'speed (m/s)' offset 0,0.3")
    << '\n';
  if (pk.row >= 0) {
    const std::string at =
        " at " + gnuplotNumber(pk.speed_m_s) + ',' + gnuplotNumber(pk.force_N / 1e3) + ",0 front";
    s << "  set label 3 ''" << at << " point pt 7 ps 1.5 lc 'white'\n"
      << "  set label 4 ''" << at << " point pt 6 ps 1.5 lw 1.5 lc 'black'\n";
  }
  // Contour labels as label objects (splot `with labels` double-frees in a multiplot with
  // gnuplot 5.4.4): every 50th point of each contour segment, staggered by level, away from
  // the crowded edges v ~ 0 and F ~ 0.
  s << "  n = 0; k = 0\n"
    << "  do for [i = 1:|$cont_" << q << "|] {\n"
    << "    line = $cont_" << q << "[i]\n"
    << "    if (words(line) != 3 || strstrt(line, '#') > 0) { k = 0 } else {\n"
    << "      k = k + 1\n"
    << "      x = real(word(line, 1)); y = real(word(line, 2)); z = real(word(line, 3))\n"
    << "      if (k % 50 == (15 + 7 * int(z)) % 50 && x > " << gnuplotNumber(0.06 * v_max)
    << " && abs(y) > " << gnuplotNumber(0.04 * f_kN) << ") {\n"
    << "        n = n + 1\n"
    << "        set label (100 + n) sprintf('%.0f', z) at x, y, 0 front center boxed font ',9'\n"
    << "      }\n    }\n  }\n";
  s << "  splot $map_" << q << " using 1:2:3 with pm3d notitle, \\\n"
    << "    $cont_" << q << " using 1:2:3 with lines lc rgb '#303030' lw 0.8 notitle, \\\n"
    << "    $env_" << q << " using 1:2:(0) with lines lc 'black' lw 3 title 'peak envelope', \\\n"
    << "    $env_" << q
    << " using 1:3:(0) with lines lc 'black' lw 2 dt 2 title 'continuous envelope', \\\n"
    << "    $pts_" << q << " using 1:2:(0) with points pt 7 ps 0.3 lc rgb '#d62728' "
    << (has_points ? "title 'operating points'" : "notitle") << '\n'
    << "  unset label\n";
}

}  // namespace

std::string gnuplotNumber(double v, const char* fmt) {
  if (!std::isfinite(v)) return "NaN";  // gnuplot's invalid value: a gap in a line, no pm3d cell
  if (v == 0) v = 0;                    // no "-0"
  std::array<char, 48> buf{};
  std::snprintf(buf.data(), buf.size(), fmt, v);
  return buf.data();
}

std::string gnuplotString(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20)
      throw FigureError("'" + text + "': control character in a gnuplot string");
    out += c == '\'' ? std::string("''") : std::string(1, c);
  }
  return out + "'";
}

FigureFiles writeEfficiencyMapScript(const fs::path& dir, const std::string& stem,
                                     const EfficiencyMap& mot, const EfficiencyMap& gen,
                                     const OperatingPoints* points) {
  FigureFiles files{dir / (stem + ".gp"), dir / (stem + ".svg"), dir / (stem + ".png")};
  const double v_max = std::max(mot.grid.speed_m_s.back(), gen.grid.speed_m_s.back());
  const double peak =
      std::max(emla::peakEfficiency(mot).efficiency, emla::peakEfficiency(gen).efficiency);
  const Levels lv = levels(std::isnan(peak) ? 100 : 100 * peak);

  std::ostringstream s;
  s << "# " << mot.name << ": steady-state EMLA efficiency map at the DC bus, written by hdmm"
    << " (data inline).\n# Re-render in this folder: gnuplot " << stem << ".gp\n";
  mapBlock(s, "map_mot", mot);
  mapBlock(s, "map_gen", gen);
  envelopeBlock(s, "env_mot", mot);
  envelopeBlock(s, "env_gen", gen);
  pointsBlock(s, "pts_mot", points, true, v_max, std::abs(mot.grid.force_N.back()));
  pointsBlock(s, "pts_gen", points, false, v_max, std::abs(gen.grid.force_N.back()));
  // Contour lines, traced once into tables.
  s << "set encoding utf8\nset view map\nset contour base\nunset surface\n"
    << "set cntrparam levels discrete " << lv.list << "\n"
    << "set table $cont_mot\nsplot $map_mot using 1:2:3 with lines\nunset table\n"
    << "set table $cont_gen\nsplot $map_gen using 1:2:3 with lines\nunset table\n"
    << "unset contour\nset surface\n";
  // Shared style.
  s << "set pm3d map corners2color mean\n"
    << "set palette defined " << lv.palette << '\n'
    << "set cbrange [" << gnuplotNumber(lv.lo) << ':' << gnuplotNumber(lv.hi) << "]\n"
    << "set cblabel 'η_{dc} (%)'\n"
    << "set colorbox user origin screen 0.875, screen 0.12 size screen 0.025, screen 0.78\n"
    << "set style textbox opaque noborder margins 1,1\n"
    << "set key at screen 0.475, screen 0.04 center center horizontal maxrows 1 opaque box "
       "samplen 3 font ',11' width 2\n"
    << "set grid front lc rgb '#606060' lw 0.5 dt 3\n"
    << "set border front lw 1.2\nset tics front out nomirror\nset mxtics 2\nset mytics 2\n"
    << "set lmargin at screen 0.1\nset rmargin at screen 0.85\n"
    << "set ylabel 'force (kN)'\n"
    << "set title font ',12'\n";
  const auto pct = [](const EfficiencyMap& m) {
    const double e = emla::peakEfficiency(m).efficiency;
    return std::isnan(e) ? std::string("undefined") : gnuplotNumber(100 * e, "%.1f") + " %";
  };
  const std::string title = mot.name + ": efficiency at the DC bus, peak " + pct(mot) +
                            " motoring, " + pct(gen) + " generating";
  s << "do for [pass = 1:2] {\n"
    << "  if (pass == 1) {\n"
    << "    set terminal svg size 900,1000 dynamic enhanced font 'DejaVu Sans,13' background "
       "'white'\n"
    << "    set output " << gnuplotString(stem + ".svg") << "\n"
    << "  } else {\n"
    << "    if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "      set terminal pngcairo size 900,1000 enhanced font 'DejaVu Sans,12' background "
       "'white'\n"
    << "    } else {\n"
    << "      set terminal png size 900,1000 enhanced font 'DejaVu Sans,12' background "
       "'white'\n"
    << "    }\n"
    << "    set output " << gnuplotString(stem + ".png") << "\n"
    << "  }\n"
    << "  set multiplot title " << gnuplotString(title) << " noenhanced font ',14'\n";
  const bool has_points = points && !points->speed_m_s.empty();
  panel(s, "mot", mot, v_max, 0.9, 0.555, true, has_points);
  panel(s, "gen", gen, v_max, 0.465, 0.12, false, has_points);
  s << "  unset multiplot\n  unset output\n}\n";

  std::ofstream out(files.script, std::ios::binary | std::ios::trunc);
  if (!out) throw FigureError(files.script.string() + ": cannot write, expected a writable folder");
  out << s.str();
  out.close();
  if (!out) throw FigureError(files.script.string() + ": write failed (disk full?)");
  std::error_code ec;
  fs::remove(files.svg, ec);  // so that a file found afterwards is this run's
  fs::remove(files.png, ec);
  return files;
}

void expectRendered(const FigureFiles& files) {
  std::error_code ec;
  for (const fs::path& p : {files.svg, files.png})
    if (!fs::exists(p, ec) || fs::file_size(p, ec) == 0)
      throw FigureError(p.string() + ": gnuplot wrote no file");
}

FigureFiles writeEfficiencyMapFigure(const fs::path& dir, const std::string& stem,
                                     const EfficiencyMap& mot, const EfficiencyMap& gen,
                                     const OperatingPoints* points, const GnuplotOptions& options) {
  const FigureFiles files = writeEfficiencyMapScript(dir, stem, mot, gen, points);
  runGnuplot(dir, files.script.filename().string(), options);
  expectRendered(files);
  return files;
}

// The SVG pass, then the PNG pass (pngcairo when built in), of one multiplot `body`; each
// pass starts from gnuplot's defaults and `setup`, as the body leaves settings changed.
std::string renderPasses(const std::string& stem, int width, int height, const std::string& setup,
                         const std::string& body) {
  std::ostringstream s;
  s << "do for [pass = 1:2] {\n"
    << "  reset\n"
    << setup << "  if (pass == 1) {\n"
    << "    set terminal svg size " << width << ',' << height
    << " dynamic enhanced font 'DejaVu Sans,13' background 'white'\n"
    << "    set output " << gnuplotString(stem + ".svg") << "\n"
    << "  } else {\n"
    << "    if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "      set terminal pngcairo size " << width << ',' << height
    << " enhanced font 'DejaVu Sans,12' background 'white'\n"
    << "    } else {\n"
    << "      set terminal png size " << width << ',' << height
    << " enhanced font 'DejaVu Sans,12' background 'white'\n"
    << "    }\n"
    << "    set output " << gnuplotString(stem + ".png") << "\n"
    << "  }\n"
    << body << "  unset output\n}\n";
  return s.str();
}

const std::string kFigureStyle =
    "set encoding utf8\n"
    "set grid lc rgb '#d9d9d9' lw 0.8 dt 1\n"
    "set border lw 1.1 lc rgb '#404040'\n"
    "set tics nomirror out scale 0.6\n"
    "set mxtics 2\nset mytics 2\n"
    "set title font ',12'\n"
    "set style textbox opaque noborder margins 1,1\n";

void writeFigureScript(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FigureError(path.string() + ": cannot write, expected a writable folder");
  out << text;
  out.close();
  if (!out) throw FigureError(path.string() + ": write failed (disk full?)");
}

}  // namespace hdmm::io
