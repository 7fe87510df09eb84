#pragma once
// Builds a TCP reference trajectory from a YAML mapping selected by `type`:
//
//   type: spiral            centre_m [3], u_axis [3] = [1,0,0], v_axis [3] = [0,1,0]
//                           (orthonormal within 1e-9), radius_start_m >= 0, radius_end_m >= 0,
//                           turns > 0 = 4, duration_s > 0 = 8 pi, start_angle_rad = 0,
//                           smooth_ramp_s in [0, duration_s/2] = 0
//   type: quintic_segments  start_m [3], segments: [{to_m [3], duration_s > 0, dwell_s >= 0 = 0}]
//   type: csv_waypoints     file: CSV path, relative to the YAML file's directory (or the
//                           base_dir given) unless absolute;
//                           interpolation: pchip | quintic_rest | spline = pchip
//
// Unknown keys and bad values are ConfigErrors naming file, line, column and key path.
#include <memory>
#include <string>
#include <vector>

#include "hdmm/io/yaml_reader.hpp"
#include "hdmm/trajectory/trajectory.hpp"

namespace hdmm::io {

// The files it reads (the CSV of csv_waypoints) are appended to `input_files` when given.
// Relative file names are resolved against `base_dir`, or the folder of node.file() if empty.
std::unique_ptr<Trajectory> loadTrajectory(const YamlReader& node,
                                           std::vector<std::string>* input_files = nullptr,
                                           const std::string& base_dir = "");

}  // namespace hdmm::io
