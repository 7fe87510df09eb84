// `hdmm emla CONFIG --out DIR`: every actuator's EMLA along the duty cycle at one payload.
#include "emla_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "hdmm/emla/envelope.hpp"
#include "hdmm/io/emla_csv.hpp"
#include "hdmm/io/emla_run.hpp"
#include "hdmm/io/study_config.hpp"
#include "interrupt.hpp"
#include "output_dir.hpp"
#include "staging_dir.hpp"
#include "study_inputs.hpp"

namespace hdmm::app {

CLI::App* addEmlaCommand(CLI::App& app, EmlaArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "emla",
      "EMLA drivetrain of every actuator along the config's duty cycle at one payload: motor, "
      "currents, voltages, powers, losses and envelope flags; writes DIR/emla_<actuator>.csv");
  cmd->add_option("config", args.config, "Study config (YAML) with machine, trajectory, ik, emla")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args.out, "Output folder (written whole or not at all)")->required();
  cmd->add_option("--payload-kg", args.payload_kg, "TCP payload mass, kg (default: the config's)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_flag("--no-regeneration", args.no_regeneration,
                "Regenerated power goes to a brake resistor instead of the battery");
  cmd->add_flag("--force", args.force, "Replace an existing output folder that hdmm wrote");
  return cmd;
}

int runEmla(const EmlaArgs& args) {
  const auto loaded =
      loadStudyOrReport(args.config, io::StudySections{.trajectory = true, .emla = true});
  if (!loaded) return kExitBadInput;
  const io::StudyInputs& in = *loaded;
  const auto target = outputTargetOrReport(args.out, args.force, in.input_files, Existing::Replace);
  if (!target) return kExitBadInput;
  try {
    // emla_<actuator>.csv: a row per motion sample, 33 fields of at most 17 bytes, and the
    // envelope reasons; 1 MB more.
    checkOutputSpace(target->folder,
                     estimateBytes(in.emlas.size() * motionSamples(in) * 40 * 17 + 1e6));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitIo;
  }
  const double payload = args.payload_kg.value_or(in.model.payload_mass_kg);
  const auto solved = motionOrReport(args.config, in);
  if (!solved) return kExitBadInput;
  throwIfInterrupted();
  const io::EmlaRun run = io::runEmla(in, *solved, payload, !args.no_regeneration);
  throwIfInterrupted();
  const std::vector<double>& t = run.t_s;
  const int written = writeResults(*target, [&](const std::filesystem::path& dir) {
    for (int a = 0; a < in.model.nq(); ++a) {
      throwIfInterrupted();
      const auto i = static_cast<std::size_t>(a);
      writeAtomically(dir / ("emla_" + in.model.actuators[a].name + ".csv"),
                      [&](std::ostream& out) {
                        io::writeEmlaCsv(out, t, run.force_N[i], run.speed_m_s[i], run.series[i]);
                      });
    }
  });
  if (written != 0) return written;
  std::printf(
      "hdmm emla: payload %g kg, %zu samples; envelope use (peak current, rms/rated "
      "current, voltage, speed):\n",
      payload, t.size());
  for (int a = 0; a < in.model.nq(); ++a) {
    const auto& s = run.series[static_cast<std::size_t>(a)];
    const emla::EnvelopeUse u = emla::envelopeUse(in.emlas[static_cast<std::size_t>(a)], s);
    double energy = 0;
    for (std::size_t k = 0; k + 1 < s.size(); ++k)
      energy += 0.5 * (s[k].battery_power_W + s[k + 1].battery_power_W) * (t[k + 1] - t[k]);
    std::printf(
        "  %-10s %5.1f %%  %5.1f %%  %5.1f %%  %5.1f %%  outside peak: %zu samples, "
        "outside continuous: %zu; battery energy %.1f kJ\n",
        in.model.actuators[a].name.c_str(), 100 * u.peak_current_use, 100 * u.rms_current_use,
        100 * u.voltage_use, 100 * u.speed_use, u.samples_outside_peak,
        u.samples_outside_continuous, energy / 1e3);
  }
  std::printf("wrote %s\n", args.out.c_str());
  return 0;
}

}  // namespace hdmm::app
