#pragma once
// The steps every study subcommand starts with, each printing its own one-line error: load
// and validate the config, solve the motion (where the outputs may go: output_target.hpp).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hdmm/io/study_config.hpp"
#include "hdmm/io/study_run.hpp"
#include "interrupt.hpp"

namespace hdmm::app {

// nullopt after printing the error: exit with kExitBadInput. An interrupt while loading
// throws Interrupted (main exits with 128 + signal).
inline std::optional<io::StudyInputs> loadStudyOrReport(const std::string& config,
                                                        const io::StudySections& sections) {
  try {
    return io::loadStudy(config, sections, interruptCheck());
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return std::nullopt;
  }
}

// Samples of the motion the IK will produce (for output size estimates, before solving).
inline double motionSamples(const io::StudyInputs& in) {
  return std::floor(in.trajectory->duration_s() * in.ik.sample_rate_hz) + 1;
}

// Output size estimates in bytes, saturating far above any disk.
inline std::uintmax_t estimateBytes(double bytes) {
  return std::isfinite(bytes) && bytes < 1e18 ? static_cast<std::uintmax_t>(bytes)
                                              : std::uintmax_t{1} << 60;
}

// nullopt after printing where the motion fails, at the trajectory section's line and column
// (a trajectory outside the machine's reach is bad input): exit with kExitBadInput. Warnings
// about the motion (io::solveStudyMotion) go to stderr.
inline std::optional<IkResult> motionOrReport(const std::string& config,
                                              const io::StudyInputs& in) {
  try {
    return io::solveStudyMotion(
        config, in, [](const std::string& w) { std::cerr << "warning: " << w << '\n'; });
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return std::nullopt;
  }
}

}  // namespace hdmm::app
