// `hdmm emla-map CONFIG --out DIR`: steady-state efficiency maps and envelopes of every EMLA,
// as CSV and figures. Everything is written to a staging folder beside DIR first and moved
// into DIR once complete, so a failed run leaves nothing behind; the files are added to an
// existing DIR, and --force replaces only files that its manifest says hdmm wrote.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string_view>

#include "commands.hpp"
#include "hdmm/emla/efficiency_map.hpp"
#include "hdmm/io/efficiency_map_csv.hpp"
#include "hdmm/io/emla_config.hpp"
#include "hdmm/io/figures.hpp"
#include "hdmm/io/machine_config.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "staging_dir.hpp"
#include "study_inputs.hpp"

namespace hdmm::app {
namespace {

namespace fs = std::filesystem;

// Bad input found after parsing: exit 2 with this one-line message.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Fields between commas, trimmed (an empty line is one empty field), as views into `line`
// kept in `out`, whose storage is reused from row to row: no allocation per row, so a 1 MB file
// is read in milliseconds even under AddressSanitizer.
void splitCsv(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  for (std::size_t begin = 0;;) {
    const std::size_t comma = std::min(line.find(',', begin), line.size());
    std::string_view field = line.substr(begin, comma - begin);
    const std::size_t first = field.find_first_not_of(" \t\r");
    field = first == std::string_view::npos
                ? std::string_view()
                : field.substr(first, field.find_last_not_of(" \t\r") - first + 1);
    out.push_back(field);
    if (comma == line.size()) break;
    begin = comma + 1;
  }
}

// A finite decimal number filling the whole field (an optional leading '+' allowed).
std::optional<double> finiteNumber(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x))
    return std::nullopt;
  return x;
}

// Operating points per actuator from a CSV with columns speed_m_s,force_N (every actuator),
// or <name>_velocity_m_s (or <name>_speed_m_s) and <name>_force_N, as `hdmm kinematics` writes.
std::vector<io::OperatingPoints> readPoints(const std::string& file,
                                            const std::vector<emla::EmlaParams>& emlas) {
  std::ifstream in(file);
  if (!in) throw BadInput(file + ": cannot read, expected a CSV of operating points");
  std::string line;
  if (!std::getline(in, line))
    throw BadInput(file + ":1: empty file, expected a header with speed_m_s,force_N");
  std::vector<std::string_view> fields;
  splitCsv(line, fields);
  const std::vector<std::string> header(fields.begin(), fields.end());
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  std::vector<std::pair<int, int>> cols;
  for (const emla::EmlaParams& p : emlas) {
    int v = col(p.name + "_velocity_m_s");
    if (v < 0) v = col(p.name + "_speed_m_s");
    int f = col(p.name + "_force_N");
    if (v < 0 || f < 0) v = col("speed_m_s"), f = col("force_N");
    if (v < 0 || f < 0)
      throw BadInput(file + ":1: no columns for actuator '" + p.name +
                     "', expected speed_m_s,force_N or " + p.name + "_velocity_m_s," + p.name +
                     "_force_N");
    cols.emplace_back(v, f);
  }
  std::vector<io::OperatingPoints> points(emlas.size());
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    splitCsv(line, fields);
    if (fields.size() != header.size())
      throw BadInput(file + ":" + std::to_string(row) + ": " + std::to_string(fields.size()) +
                     " fields, expected " + std::to_string(header.size()) + " as in the header");
    const auto number = [&](int c) {
      const std::optional<double> x = finiteNumber(fields[c]);
      if (!x)
        throw BadInput(file + ":" + std::to_string(row) + ": " + header[c] + ": got '" +
                       shownInMessage(std::string(fields[c])) + "', expected a finite number");
      return *x;
    };
    for (std::size_t a = 0; a < emlas.size(); ++a) {
      points[a].speed_m_s.push_back(number(cols[a].first));
      points[a].force_N.push_back(number(cols[a].second));
    }
  }
  return points;
}

// Actuator names become file names.
void checkFileName(const std::string& config, const std::string& name) {
  const bool ok = !name.empty() && name != "." && name != ".." &&
                  std::all_of(name.begin(), name.end(), [](unsigned char c) {
                    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
                  });
  if (!ok)
    throw BadInput(config + ": actuator '" + name +
                   "': got a name unusable in a file name, expected letters, digits, _ - .");
}

std::string percent(double e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * e);
  return std::isnan(e) ? "undefined" : buf;
}

// Never "nan" or "inf" text: an envelope without a current limit (a self-locking screw holds
// any pulling load) is unbounded, an undefined number "-".
std::string fmt(double x, const char* f = "%.4g") {
  if (std::isinf(x)) return "unbounded";
  if (std::isnan(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string summary(const emla::EfficiencyMap& m) {
  const emla::PeakEfficiency dc = emla::peakEfficiency(m), term = emla::peakEfficiency(m, true);
  std::string s =
      m.name + " " + emla::quadrantName(m.quadrant) + ": peak efficiency " + percent(dc.efficiency);
  if (dc.row >= 0)
    s += " at " + fmt(dc.speed_m_s) + " m/s, " + fmt(dc.force_N / 1e3) + " kN (terminals " +
         percent(term.efficiency) + ")";
  const auto kN = [](double f) { return std::isinf(f) ? fmt(f) : fmt(f / 1e3) + " kN"; };
  s += "; envelope at 0 m/s " + kN(m.peak.force_N.front()) + " peak, " +
       kN(m.continuous.force_N.front()) + " continuous";
  return s;
}

}  // namespace

CLI::App* addEmlaMapCommand(CLI::App& app, EmlaMapArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "emla-map",
      "Steady-state efficiency maps and peak/continuous envelopes of every EMLA in the config; "
      "writes DIR/efficiency_map_<actuator>.csv, .svg, .png and DIR/envelope_<actuator>.csv");
  cmd->add_option("config", args.config, "Config (YAML) with machine and emla sections")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args.out, "Output folder (created if missing)")->required();
  cmd->add_option("--points", args.points,
                  "CSV of operating points to overlay: speed_m_s,force_N, or the "
                  "<actuator>_velocity_m_s,<actuator>_force_N columns of hdmm kinematics")
      ->check(CLI::ExistingFile);
  cmd->add_option("--grid", args.grid, "Grid points per axis (default 101)")
      ->check(CLI::Range(5, 1001));
  cmd->add_flag("--force", args.force,
                "Replace map files in DIR that hdmm wrote (listed in DIR/.hdmm-manifest)");
  return cmd;
}

int runEmlaMap(const EmlaMapArgs& args) {
  std::vector<emla::EmlaParams> emlas;
  std::vector<io::OperatingPoints> points;
  const fs::path out_dir(args.out);
  std::vector<std::string> names;  // files of one complete run
  std::optional<OutputTarget> target;
  try {
    const io::YamlReader root = io::YamlReader::fromFile(args.config, interruptCheck());
    root.expectKeys({"machine", "trajectory", "ik", "study", "emla", "battery", "selection"});
    const Model model = io::loadMachine(root.child("machine"));
    emlas = io::loadEmlas(root, model);
    for (const emla::EmlaParams& p : emlas) {
      checkFileName(args.config, p.name);
      for (const char* f : {"efficiency_map_%s.csv", "envelope_%s.csv", "efficiency_map_%s.svg",
                            "efficiency_map_%s.png", "efficiency_map_%s.gp"}) {
        std::string n = f;
        n.replace(n.find("%s"), 2, p.name);
        names.push_back(n);
      }
    }
    if (!args.points.empty()) points = readPoints(args.points, emlas);
    std::vector<std::string> inputs{args.config};
    if (!args.points.empty()) inputs.push_back(args.points);
    target = checkOutputTarget(args.out, args.force, inputs, Existing::Merge, names);
  } catch (const OutputRefused& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const BadInput& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }

  try {
    // Per actuator: the maps CSV (2 grid^2 rows of 6 fields of at most 17 bytes), as much
    // again inline in the figure script, and 1.5 MB for the SVG and PNG; 1 MB more.
    const double grid = args.grid;
    checkOutputSpace(target->folder, static_cast<std::uintmax_t>(
                                         emlas.size() * (4 * grid * grid * 6 * 17 + 1.5e6) + 1e6));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitIo;
  }

  const auto gnuplot = gnuplotOptionsOrReport();
  if (!gnuplot) return kExitBadInput;
  std::vector<std::string> report;
  // Files are moved into an existing folder (their clashes were checked above).
  const int written = writeResults(*target, [&](const fs::path& partial) {
    for (std::size_t a = 0; a < emlas.size(); ++a) {
      throwIfInterrupted();
      const emla::EmlaParams& p = emlas[a];
      const auto mot =
          emla::computeEfficiencyMap(p, emla::Quadrant::Motoring, args.grid, args.grid);
      const auto gen =
          emla::computeEfficiencyMap(p, emla::Quadrant::Generating, args.grid, args.grid);
      report.push_back(summary(mot));
      report.push_back(summary(gen));
      writeAtomically(partial / ("efficiency_map_" + p.name + ".csv"),
                      [&](std::ostream& o) { io::writeEfficiencyMapCsv(o, mot, gen); });
      writeAtomically(partial / ("envelope_" + p.name + ".csv"),
                      [&](std::ostream& o) { io::writeEnvelopeCsv(o, mot, gen); });
      io::writeEfficiencyMapFigure(partial, "efficiency_map_" + p.name, mot, gen,
                                   points.empty() ? nullptr : &points[a], *gnuplot);
    }
  });
  if (written != 0) return written;
  for (const std::string& line : report) std::cout << line << '\n';
  std::cout << "wrote " << names.size() << " files to " << out_dir.string() << '\n';
  return 0;
}

}  // namespace hdmm::app
