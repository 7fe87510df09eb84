// `hdmm select CONFIG --catalogue DIR --out DIR`: the EMLA parts for every actuator of the
// machine, from a catalogue, on the study's duty at its largest payload (docs/method.md §8):
// the ranked feasible designs, the Pareto front (CSV, figure, report.html), the rejections by
// reason, and a runnable config per design on the front.
#include "select_command.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/io/design_config.hpp"
#include "hdmm/io/select_config.hpp"
#include "hdmm/io/selection_output.hpp"
#include "hdmm/io/selection_report.hpp"
#include "hdmm/io/selection_run.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "staging_dir.hpp"
#include "study_inputs.hpp"

namespace hdmm::app {
namespace {

std::string shown(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  std::array<char, 48> b{};
  std::snprintf(b.data(), b.size(), format, v);
  return b.data();
}

std::string designHeader(const io::SelectionReport& r, const io::SelectedDesign& d,
                         std::size_t rank) {
  const selection::CandidateEvaluation& c = d.evaluation;
  return "hdmm select, design " + std::to_string(rank) + " of the Pareto front, from " +
         r.config_file + " and the catalogue " + r.catalogue_folder +
         ".\nParts: " + io::designParts(c) +
         ".\nThe actuators' barrel and rod bodies (body model) and EMLAs (assembled from the "
         "parts) replace the source's.\nAt " +
         shown(r.payload_kg, "%g") + " kg: " + shown(c.energy_J, "%.10g") +
         " J per cycle, binding " + c.binding + " at " +
         shown(c.binding_utilisation_percent, "%.2f") +
         " %.\nhdmm run on this file computes "
         "the same energy and motor and drive checks at its largest payload.";
}

// What the search left, printed for people: counts, the front, the verdict.
void printSelection(const io::SelectionReport& r) {
  std::printf(
      "hdmm select: %s search, %zu evaluations (catalogue product %s designs), %s feasible "
      "designs, at %s kg, screw life %s h asked\n",
      r.method.c_str(), r.evaluated, shown(r.candidates, "%.4g").c_str(),
      shown(r.feasible, "%.0f").c_str(), shown(r.payload_kg, "%g").c_str(),
      shown(r.required_life_h, "%g").c_str());
  for (const std::string& note : r.search_notes) std::printf("search: %s\n", note.c_str());
  if (!r.rejected.empty()) {
    std::printf("rejected, by binding reason:\n");
    for (const auto& [reason, count] : r.rejected)
      std::printf("  %8zu  %s\n", count, reason.c_str());
  }
  std::size_t front = 0;
  for (const io::SelectedDesign& d : r.designs) front += d.on_front ? 1 : 0;
  if (!r.designs.empty()) {
    std::printf("%zu designs kept, %zu on the Pareto front:\n", r.designs.size(), front);
    // The energy per shift at the payload mix, when it is an objective (computed only then).
    const bool shift =
        std::ranges::find(r.objectives, selection::Objective::ShiftEnergy) != r.objectives.end();
    std::printf("%4s %12s %9s %10s %12s%s  %-28s %s\n", "rank", "E kJ/cycle", "mass kg",
                "price EUR", "peak DC kW", shift ? "  kWh/shift" : "", "binding (use %)", "parts");
    std::size_t shown_rows = 0;  // the first 20 of the front; all are in the files
    for (std::size_t i = 0; i < r.designs.size() && shown_rows < 20; ++i) {
      const selection::CandidateEvaluation& c = r.designs[i].evaluation;
      if (!r.designs[i].on_front) continue;
      ++shown_rows;
      const std::string per_shift = shift ? " " + shown(c.shift_energy_J / 3.6e6, "%10.3f") : "";
      std::printf("%4zu %12s %9s %10s %12s%s  %-28s %s\n", i + 1,
                  shown(c.energy_J / 1e3, "%.3f").c_str(), shown(c.mass_kg, "%.1f").c_str(),
                  shown(c.price_EUR, "%.0f").c_str(),
                  shown(c.peak_dc_power_W / 1e3, "%.2f").c_str(), per_shift.c_str(),
                  (c.binding + " (" + shown(c.binding_utilisation_percent, "%.1f") + ")").c_str(),
                  io::designParts(c).c_str());
    }
    if (front > shown_rows)
      std::printf("(%zu more on the front in pareto.csv)\n", front - shown_rows);
    const selection::CandidateEvaluation& best = r.designs.front().evaluation;
    std::printf("verdict: feasible; first ranked %s, binding %s at %s %%\n",
                io::designParts(best).c_str(), best.binding.c_str(),
                shown(best.binding_utilisation_percent, "%.1f").c_str());
  } else if (r.closest) {
    const selection::CandidateEvaluation& c = r.closest->evaluation;
    std::printf("verdict: no candidate is feasible; the closest, %s, misses on %s at %s %%\n",
                io::designParts(c).c_str(), c.binding.c_str(),
                shown(c.binding_utilisation_percent, "%.1f").c_str());
  } else {
    std::printf("verdict: no candidate was evaluated\n");
  }
}

}  // namespace

CLI::App* addSelectCommand(CLI::App& app, SelectArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "select",
      "Choose every actuator's motor, gearhead and screw from a catalogue for the study's duty "
      "at its largest payload: writes designs.csv (ranked feasible designs with every check's "
      "utilisation), pareto.csv, rejections.csv, selection.json, a runnable config per design "
      "on the front, the Pareto figure and report.html to DIR; exit 3 when nothing is feasible");
  cmd->add_option("config", args.config, "Study config (YAML) with a selection section")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--catalogue", args.catalogue,
                  "Catalogue folder: motors.yaml, gearheads.yaml, screws.yaml")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args.out,
                  "Output folder, written whole or not at all (default selection)");
  cmd->add_flag("--force", args.force, "Replace an existing output folder that hdmm wrote");
  cmd->add_option("--search", args.search, "exhaustive or nsga2 (default: the config's)")
      ->check(CLI::IsMember({"exhaustive", "nsga2"}));
  cmd->add_flag_callback(
      "--no-figures", [&args] { args.figures = false; },
      "Skip the figure (no gnuplot needed); the report says so");
  return cmd;
}

int runSelect(const SelectArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const auto loaded =
      loadStudyOrReport(args.config, io::StudySections{.trajectory = true, .emla = true});
  if (!loaded) return kExitBadInput;
  const io::StudyInputs& in = *loaded;
  io::SelectionOptions options;
  selection::Catalogue catalogue;
  try {
    options = io::loadSelectionOptions(args.config, in.sweep.payloads_kg.back());
    catalogue = io::loadCatalogue(args.catalogue, interruptCheck());
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (!args.search.empty())
    options.search =
        args.search == "nsga2" ? io::SearchMethod::Nsga2 : io::SearchMethod::Exhaustive;
  std::vector<std::string> inputs = in.input_files;
  for (const char* f : {"motors.yaml", "gearheads.yaml", "screws.yaml"})
    inputs.push_back((std::filesystem::path(args.catalogue) / f).string());
  const auto target = outputTargetOrReport(args.out, args.force, inputs, Existing::Replace);
  if (!target) return kExitBadInput;
  std::optional<io::GnuplotOptions> gnuplot;
  if (args.figures && !(gnuplot = gnuplotOptionsOrReport())) return kExitBadInput;
  std::optional<StagingDir> staging;
  try {
    // The designs kept, each a few kB of CSV and JSON and a 20 kB config, and the figure.
    checkOutputSpace(target->folder,
                     estimateBytes(static_cast<double>(options.keep_designs) * 3e4 + 2e6));
    staging.emplace(*target);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitIo;
  }
  const auto solved = motionOrReport(args.config, in);
  if (!solved) return kExitBadInput;
  throwIfInterrupted();
  const IkResult& motion = *solved;

  const selection::SelectionProblem problem = io::studySelectionProblem(in, motion, options);
  const io::SelectionRun run =
      io::runSelection(problem, catalogue, options, args.config, args.catalogue, interruptCheck());
  throwIfInterrupted();
  const io::SelectionReport& report = run.report;

  const int written = commitOrReport([&] {
    StagingDir& staged = *staging;
    const std::filesystem::path& dir = staged.path();
    for (std::size_t i = 0; i < report.designs.size(); ++i) {
      const io::SelectedDesign& d = report.designs[i];
      if (d.config_file.empty()) continue;
      throwIfInterrupted();
      writeAtomically(dir / d.config_file, [&](std::ostream& o) {
        io::writeDesignConfig(o, args.config, io::designActuators(problem, d.evaluation),
                              designHeader(report, d, i + 1));
      });
    }
    writeAtomically(dir / "designs.csv",
                    [&](std::ostream& o) { io::writeDesignsCsv(o, report, false); });
    writeAtomically(dir / "pareto.csv",
                    [&](std::ostream& o) { io::writeDesignsCsv(o, report, true); });
    writeAtomically(dir / "rejections.csv",
                    [&](std::ostream& o) { io::writeRejectionsCsv(o, report); });
    writeAtomically(dir / "selection.json",
                    [&](std::ostream& o) { io::writeSelectionJson(o, report); });
    const bool figure = args.figures && !report.designs.empty();
    if (figure) io::writeParetoFigure(dir, report, *gnuplot);
    writeAtomically(dir / "report.html",
                    [&](std::ostream& o) { io::writeSelectionHtml(o, report, figure); });
    throwIfInterrupted();
    staged.commit();
  });
  if (written != 0) return written;
  printSelection(report);
  std::printf("wrote %s in %.2f s\n", args.out.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return report.designs.empty() ? kExitInfeasible : 0;
}

}  // namespace hdmm::app
