#pragma once
// A runnable study config for one selected design (`hdmm select` writes one per design on the
// front): the source config with each linear actuator's barrel and rod replaced by the body
// model's, each direct actuator's barrel and rod added to the inertials of the bodies that carry
// them, and each actuator's EMLA by the one assembled from the design's parts. `hdmm run` on
// it computes that design's numbers (docs/method.md, "Selection").
#include <ostream>
#include <string>
#include <vector>

#include "hdmm/emla/params.hpp"
#include "hdmm/select/candidate.hpp"
#include "hdmm/spatial/inertia.hpp"

namespace hdmm::io {

struct DesignActuator {
  std::string name;
  bool linear = false;
  // Linear: the barrel and the rod in their frames. Direct: the barrel in the frame of the body
  // host_body, the rod in that of moving_body (selection::directParts); an empty host_body is
  // the fixed base, whose inertia loads nothing.
  SpatialInertia<double> barrel, rod;
  std::string host_body, moving_body;
  emla::EmlaParams emla;
};

// The bodies and EMLA of each actuator of a design evaluated on `problem`.
std::vector<DesignActuator> designActuators(const selection::SelectionProblem& problem,
                                            const selection::CandidateEvaluation& design);

// Writes the source config (already validated by io::loadStudy) with those changes, numbers at
// 17 significant digits so that they read back bit for bit; a relative trajectory file becomes
// absolute, so the config runs from any folder. `header`: comment lines put first.
void writeDesignConfig(std::ostream& out, const std::string& source_config,
                       const std::vector<DesignActuator>& actuators, const std::string& header);

}  // namespace hdmm::io
