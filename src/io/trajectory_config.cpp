#include "hdmm/io/trajectory_config.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "hdmm/trajectory/csv_waypoints.hpp"
#include "hdmm/trajectory/quintic_segments.hpp"
#include "hdmm/trajectory/spiral.hpp"

namespace hdmm::io {
namespace {

constexpr double kAxisTolerance = 1e-9;

std::string show(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

// Report on the key itself when it is written, else on the enclosing mapping (default used).
[[noreturn]] void failAt(const YamlReader& node, const std::string& key, const std::string& got,
                         const std::string& expected) {
  if (node.has(key)) node.child(key).failHere(got, expected);
  node.failHere(got + " (" + key + " defaulted)", expected);
}

std::unique_ptr<Trajectory> loadSpiral(const YamlReader& node) {
  node.expectKeys({"type", "centre_m", "u_axis", "v_axis", "radius_start_m", "radius_end_m",
                   "turns", "duration_s", "start_angle_rad", "smooth_ramp_s"});
  SpiralParams p;
  p.centre_m = node.vector3("centre_m");
  p.u_axis = node.vector3("u_axis", Eigen::Vector3d::UnitX());
  p.v_axis = node.vector3("v_axis", Eigen::Vector3d::UnitY());
  for (const auto& [key, axis] : {std::pair{"u_axis", p.u_axis}, std::pair{"v_axis", p.v_axis}}) {
    if (std::abs(axis.norm() - 1.0) > kAxisTolerance)
      failAt(node, key, "norm " + show(axis.norm()), "a unit vector (norm 1 within 1e-9)");
  }
  const double dot = p.u_axis.dot(p.v_axis);
  if (std::abs(dot) > kAxisTolerance)
    failAt(node, "v_axis", "u_axis . v_axis = " + show(dot),
           "v_axis orthogonal to u_axis (within 1e-9)");
  p.radius_start_m = node.nonNegative("radius_start_m");
  p.radius_end_m = node.nonNegative("radius_end_m");
  p.turns = node.positive("turns", 4.0);
  p.duration_s = node.positive("duration_s", 8.0 * std::numbers::pi);
  p.start_angle_rad = node.number("start_angle_rad", 0.0);
  p.smooth_ramp_s = node.nonNegative("smooth_ramp_s", 0.0);
  if (p.smooth_ramp_s > 0.5 * p.duration_s)
    node.fail("smooth_ramp_s", "a number <= duration_s/2 = " + show(0.5 * p.duration_s) + " s");
  return std::make_unique<SpiralTrajectory>(p);
}

std::unique_ptr<Trajectory> loadQuinticSegments(const YamlReader& node) {
  node.expectKeys({"type", "start_m", "segments"});
  const Eigen::Vector3d start = node.vector3("start_m");
  std::vector<QuinticSegment> segments;
  for (const YamlReader& s : node.sequence("segments")) {
    s.expectKeys({"to_m", "duration_s", "dwell_s"});
    QuinticSegment seg;
    seg.to_m = s.vector3("to_m");
    seg.duration_s = s.positive("duration_s");
    seg.dwell_s = s.nonNegative("dwell_s", 0.0);
    segments.push_back(seg);
  }
  if (segments.empty()) node.fail("segments", "at least one segment");
  return std::make_unique<QuinticSegmentsTrajectory>(start, std::move(segments));
}

std::unique_ptr<Trajectory> loadCsvWaypoints(const YamlReader& node,
                                             std::vector<std::string>* input_files,
                                             const std::string& base_dir) {
  namespace fs = std::filesystem;
  node.expectKeys({"type", "file", "interpolation"});
  const std::string how =
      node.choice("interpolation", {"pchip", "quintic_rest", "spline"}, "pchip");
  const WaypointInterpolation interpolation = how == "spline" ? WaypointInterpolation::Spline
                                              : how == "quintic_rest"
                                                  ? WaypointInterpolation::QuinticRest
                                                  : WaypointInterpolation::Pchip;
  const std::string name = node.text("file");
  fs::path path(name);
  if (path.is_relative())
    path = (base_dir.empty() ? fs::path(node.file()).parent_path() : fs::path(base_dir)) / path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    node.fail("file", "an existing CSV file (looked for '" + path.string() + "')");
  if (input_files) input_files->push_back(path.string());
  return std::make_unique<CsvWaypointsTrajectory>(readWaypointsCsv(path.string(), interpolation),
                                                  interpolation);
}

}  // namespace

std::unique_ptr<Trajectory> loadTrajectory(const YamlReader& node,
                                           std::vector<std::string>* input_files,
                                           const std::string& base_dir) {
  if (!node.has("type")) {
    // A misspelt "type" gets its suggestion from the union of all keys first.
    node.expectKeys({"type", "centre_m", "u_axis", "v_axis", "radius_start_m", "radius_end_m",
                     "turns", "duration_s", "start_angle_rad", "smooth_ramp_s", "start_m",
                     "segments", "file", "interpolation"});
  }
  const std::string type = node.choice("type", {"spiral", "quintic_segments", "csv_waypoints"}, "");
  try {
    if (type == "spiral") return loadSpiral(node);
    if (type == "quintic_segments") return loadQuinticSegments(node);
    return loadCsvWaypoints(node, input_files, base_dir);
  } catch (const std::invalid_argument& e) {
    // The checks above should catch everything first; this keeps the one-line format anyway.
    node.failHere("parameters rejected (" + std::string(e.what()) + ")", "valid " + type);
  }
}

}  // namespace hdmm::io
