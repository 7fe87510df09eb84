#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace hdmm::app {

// Exit codes (listed for users in main.cpp's help footer and README.md): 0 all outputs
// written; 2 bad input (also a trajectory the machine cannot follow, and a refused --out: the
// current folder or a parent of it, /, $HOME, a folder holding an input, a path that is not a
// folder, or with --force a folder holding a file hdmm did not write); 3 an infeasible design
// under `hdmm run --require-feasible`, or nothing feasible in `hdmm select` (outputs written); 4
// I/O (also gnuplot failing or overrunning its timeout); 128 + signal when interrupted (130 SIGINT,
// 143 SIGTERM).
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInfeasible = 3;
inline constexpr int kExitIo = 4;

struct KinematicsArgs {
  std::string config;
  std::string out;
  std::optional<double> payload_kg;
  std::string mode;
  bool force = false;
};
CLI::App* addKinematicsCommand(CLI::App& app, KinematicsArgs& args);
int runKinematics(const KinematicsArgs& args);

struct EmlaMapArgs {
  std::string config;
  std::string out;
  std::string points;  // optional CSV of operating points
  int grid = 101;      // points per axis
  bool force = false;
};
CLI::App* addEmlaMapCommand(CLI::App& app, EmlaMapArgs& args);
int runEmlaMap(const EmlaMapArgs& args);

}  // namespace hdmm::app
