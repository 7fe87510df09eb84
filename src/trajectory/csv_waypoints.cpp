#include "hdmm/trajectory/csv_waypoints.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "hdmm/io/config_error.hpp"
#include "hdmm/trajectory/pchip.hpp"
#include "hdmm/trajectory/time_scaling.hpp"

namespace hdmm {
namespace {

constexpr std::array<const char*, 4> kColumns{"t_s", "x_m", "y_m", "z_m"};
constexpr const char* kHeader = "t_s,x_m,y_m,z_m";

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    cells.push_back(trim(line.substr(begin, comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return cells;
}

// Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "'" + std::string.
std::string render(const std::string& cell) {
  if (cell.empty()) return "nothing";
  std::string out(1, '\'');
  out += shownInMessage(cell);
  out += '\'';
  return out;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& column,
                       const std::string& got, const std::string& expected) {
  throw ConfigError(
      file + ":" + std::to_string(line) + ": " + column + ": got " + got + ", expected " + expected,
      {.file = file, .line = line, .key = column, .value = got, .expected = expected});
}

bool parseNumber(const std::string& cell, double& value) {
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && begin != end && std::isfinite(value);
}

}  // namespace

std::vector<Waypoint> readWaypointsCsv(const std::string& file,
                                       WaypointInterpolation interpolation) {
  std::ifstream in(file);
  if (!in)
    throw ConfigError(file + ": cannot open the file, expected a readable CSV file",
                      {.file = file, .expected = "a readable CSV file"});

  std::vector<Waypoint> points;
  std::string raw;
  std::string previous_time;
  int line = 0;
  int last_line = 0;
  bool have_header = false;
  while (std::getline(in, raw)) {
    ++line;
    if (line == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // UTF-8 BOM
    const std::string text = trim(raw);
    if (text.empty() || text.front() == '#') continue;
    last_line = line;
    const std::vector<std::string> cells = splitCells(text);

    if (!have_header) {
      bool ok = cells.size() == kColumns.size();
      for (std::size_t c = 0; ok && c < cells.size(); ++c) ok = cells[c] == kColumns[c];
      if (!ok) fail(file, line, "header", render(text), "'" + std::string(kHeader) + "'");
      have_header = true;
      continue;
    }

    // The spline fit solves a dense system of one row per waypoint: refused before reading on.
    if (points.size() == CsvWaypointsTrajectory::kMaxWaypoints)
      fail(file, line, "row", "more than " + std::to_string(points.size()) + " waypoints",
           "at most " + std::to_string(points.size()) + " waypoints");
    if (cells.size() != kColumns.size())
      fail(file, line, "row", std::to_string(cells.size()) + " columns",
           "4 columns (" + std::string(kHeader) + ")");
    std::array<double, 4> v{};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!parseNumber(cells[c], v[c]))
        fail(file, line, kColumns[c], render(cells[c]), "a finite number");
    }
    if (!points.empty() && !(v[0] > points.back().t_s))
      fail(file, line, "t_s", render(cells[0]),
           "a time > " + shownInMessage(previous_time) + " (times must strictly increase)");
    previous_time = cells[0];
    points.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3])});
  }

  if (!have_header)
    fail(file, std::max(line, 1), "header", "nothing", "'" + std::string(kHeader) + "'");
  const std::size_t least = CsvWaypointsTrajectory::minWaypoints(interpolation);
  if (points.size() < least)
    fail(file, last_line, "waypoints", std::to_string(points.size()) + " rows",
         "at least " + std::to_string(least) + " waypoints" +
             (interpolation == WaypointInterpolation::Spline ? " (so the spline is at least cubic)"
                                                             : ""));
  return points;
}

namespace {

// The cubic Hermite piece on [t_i, t_i + h] with end values y0, y1 and slopes d0, d1, at
// s = (t - t_i) / h: p = H00 y0 + H10 h d0 + H01 y1 + H11 h d1 and its t-derivatives.
TcpSample hermite(const Eigen::Vector3d& y0, const Eigen::Vector3d& y1, const Eigen::Vector3d& d0,
                  const Eigen::Vector3d& d1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  TcpSample out;
  out.p_WT_m = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * d0 + (3 * s2 - 2 * s3) * y1 +
               (s3 - s2) * h * d1;
  out.v_WT_m_s =
      ((6 * s2 - 6 * s) * (y0 - y1)) / h + (3 * s2 - 4 * s + 1) * d0 + (3 * s2 - 2 * s) * d1;
  out.a_WT_m_s2 = ((12 * s - 6) * (y0 - y1)) / (h * h) + ((6 * s - 4) * d0 + (6 * s - 2) * d1) / h;
  return out;
}

}  // namespace

std::size_t CsvWaypointsTrajectory::minWaypoints(WaypointInterpolation interpolation) {
  return interpolation == WaypointInterpolation::Spline ? 4 : 2;
}

int CsvWaypointsTrajectory::degreeFor(std::size_t waypoint_count) {
  return static_cast<int>(std::min<std::size_t>(kMaxDegree, waypoint_count - 1));
}

int CsvWaypointsTrajectory::degree() const {
  switch (interpolation_) {
    case WaypointInterpolation::Pchip:
      return 3;
    case WaypointInterpolation::QuinticRest:
      return 5;
    case WaypointInterpolation::Spline:
      break;
  }
  return static_cast<int>(spline_.degree());
}

CsvWaypointsTrajectory::CsvWaypointsTrajectory(std::vector<Waypoint> waypoints,
                                               WaypointInterpolation interpolation)
    : waypoints_(std::move(waypoints)), interpolation_(interpolation) {
  const std::size_t n = waypoints_.size();
  if (n < minWaypoints(interpolation) || n > kMaxWaypoints)
    throw std::invalid_argument(
        "CsvWaypointsTrajectory: needs " + std::to_string(minWaypoints(interpolation)) + " to " +
        std::to_string(kMaxWaypoints) + " waypoints, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(waypoints_[i].t_s) || !waypoints_[i].p_m.allFinite())
      throw std::invalid_argument("CsvWaypointsTrajectory: waypoint " + std::to_string(i) +
                                  " is not finite");
    if (i > 0 && !(waypoints_[i].t_s > waypoints_[i - 1].t_s))
      throw std::invalid_argument("CsvWaypointsTrajectory: times must strictly increase (at " +
                                  std::to_string(i) + ")");
  }

  const double t0 = waypoints_.front().t_s;
  duration_s_ = waypoints_.back().t_s - t0;
  t_s_.resize(n);
  for (std::size_t i = 0; i < n; ++i) t_s_[i] = waypoints_[i].t_s - t0;

  if (interpolation_ == WaypointInterpolation::Pchip) {
    slopes_m_s_.assign(n, Eigen::Vector3d::Zero());
    std::vector<double> y(n);
    for (int c = 0; c < 3; ++c) {
      for (std::size_t i = 0; i < n; ++i) y[i] = waypoints_[i].p_m[c];
      const std::vector<double> d = pchipSlopes(t_s_, y);
      for (std::size_t i = 0; i < n; ++i) slopes_m_s_[i][c] = d[i];
    }
  }
  if (interpolation_ != WaypointInterpolation::Spline) return;

  // Knot parameters are the normalised times, so the spline passes waypoint i at
  // u_i = (t_i - t_0) / (t_end - t_0); u_end = 1 exactly.
  using SplineType = Eigen::Spline<double, 3>;
  SplineType::KnotVectorType u(static_cast<Eigen::Index>(n));
  Eigen::Matrix<double, 3, Eigen::Dynamic> pts(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    u(j) = t_s_[i] / duration_s_;
    pts.col(j) = waypoints_[i].p_m;
  }
  spline_ = Eigen::SplineFitting<SplineType>::Interpolate(pts, degreeFor(n), u);
}

CsvWaypointsTrajectory CsvWaypointsTrajectory::fromCsv(const std::string& file,
                                                       WaypointInterpolation interpolation) {
  return CsvWaypointsTrajectory(readWaypointsCsv(file, interpolation), interpolation);
}

std::size_t CsvWaypointsTrajectory::segmentIndex(double t) const {
  // The last waypoint at or before t, kept to the last segment at t = duration.
  const auto it = std::upper_bound(t_s_.begin(), t_s_.end(), t);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - t_s_.begin(), 1)) - 1;
  return std::min(i, t_s_.size() - 2);
}

std::optional<TrajectorySegment> CsvWaypointsTrajectory::segmentAt(double t_s) const {
  const std::size_t i = segmentIndex(std::clamp(t_s, 0.0, duration_s_));
  TrajectorySegment seg;
  seg.index = i;
  seg.count = t_s_.size() - 1;
  seg.t_from_s = t_s_[i];
  seg.t_to_s = t_s_[i + 1];
  seg.from_m = waypoints_[i].p_m;
  seg.to_m = waypoints_[i + 1].p_m;
  seg.input_time_offset_s = timeOffset_s();
  return seg;
}

TcpSample CsvWaypointsTrajectory::sample(double t_s) const {
  const double t = std::clamp(t_s, 0.0, duration_s_);
  if (interpolation_ != WaypointInterpolation::Spline) {
    const std::size_t i = segmentIndex(t);
    const double h = t_s_[i + 1] - t_s_[i];
    const double s = std::clamp((t - t_s_[i]) / h, 0.0, 1.0);
    const Eigen::Vector3d& a = waypoints_[i].p_m;
    const Eigen::Vector3d& b = waypoints_[i + 1].p_m;
    if (interpolation_ == WaypointInterpolation::Pchip)
      return hermite(a, b, slopes_m_s_[i], slopes_m_s_[i + 1], h, s);
    const SmoothRamp::Phase S = quinticSmoothstep(s);
    TcpSample out;
    // (1 - S) a + S b is exact at both ends (S = 0 or 1).
    out.p_WT_m = (1.0 - S.s) * a + S.s * b;
    out.v_WT_m_s = (b - a) * (S.ds / h);
    out.a_WT_m_s2 = (b - a) * (S.dds / (h * h));
    return out;
  }
  const double u = std::clamp(t / duration_s_, 0.0, 1.0);
  // d/dt = (1/D) d/du with D = t_end - t_0.
  const auto d = spline_.derivatives(u, 2);
  TcpSample out;
  out.p_WT_m = d.col(0).matrix();
  out.v_WT_m_s = d.col(1).matrix() / duration_s_;
  out.a_WT_m_s2 = d.col(2).matrix() / (duration_s_ * duration_s_);
  return out;
}

}  // namespace hdmm
