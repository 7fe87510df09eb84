// hdmm command-line tool: parses arguments and dispatches to one subcommand per file.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "check_command.hpp"
#include "commands.hpp"
#include "emla_command.hpp"
#include "hdmm/support/version.hpp"
#include "interrupt.hpp"
#include "run_command.hpp"
#include "select_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hdmm: actuator and battery requirements of electrified heavy-duty manipulators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hdmm ") + hdmm::version() + " (git commit " +
                                        hdmm::gitCommit() + ")");
  app.footer(
      "Exit codes: 0 done, every output written; 2 bad input (config, flags, files, a refused "
      "--out, or a trajectory the machine cannot follow), nothing written; 3 an infeasible "
      "design under `hdmm run --require-feasible` (an actuator fails a limit; the results are "
      "written), or no feasible candidate in `hdmm select` (the results are written); 4 an output "
      "or I/O problem (output path, disk space, gnuplot failing or "
      "overrunning its timeout), nothing written; 130 or 143 interrupted by SIGINT or SIGTERM, "
      "nothing written.");
  hdmm::app::KinematicsArgs kinematics;
  CLI::App* kin = hdmm::app::addKinematicsCommand(app, kinematics);
  hdmm::app::EmlaMapArgs emla_map;
  CLI::App* map = hdmm::app::addEmlaMapCommand(app, emla_map);
  hdmm::app::RunArgs run;
  CLI::App* study = hdmm::app::addRunCommand(app, run);
  hdmm::app::EmlaArgs emla;
  CLI::App* drive = hdmm::app::addEmlaCommand(app, emla);
  hdmm::app::CheckArgs check;
  CLI::App* geometry = hdmm::app::addCheckCommand(app, check);
  hdmm::app::SelectArgs select;
  CLI::App* chooser = hdmm::app::addSelectCommand(app, select);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::cerr << "error: " << what << " (see hdmm --help)\n";
    return hdmm::app::kExitBadInput;
  }
  hdmm::app::installInterruptHandlers();
  try {
    if (study->parsed()) return hdmm::app::runStudy(run);
    if (kin->parsed()) return hdmm::app::runKinematics(kinematics);
    if (map->parsed()) return hdmm::app::runEmlaMap(emla_map);
    if (drive->parsed()) return hdmm::app::runEmla(emla);
    if (geometry->parsed()) return hdmm::app::runCheck(check);
    if (chooser->parsed()) return hdmm::app::runSelect(select);
  } catch (const hdmm::app::Interrupted& e) {
    // The staging folder is gone already (StagingDir's destructor, during the unwinding).
    const CLI::App* cmd = app.get_subcommands().front();
    std::fprintf(stderr, "hdmm %s: interrupted by %s, no results written\n",
                 cmd->get_name().c_str(), e.signal == SIGINT ? "SIGINT" : "SIGTERM");
    return 128 + e.signal;
  }
  return 2;
}
