#include "hdmm/study/map_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hdmm::study {
namespace {

// Index i and weight w with x between grid[i] and grid[i + 1], clamped; the grid is uniform.
void locate(const std::vector<double>& grid, double x, std::size_t& i, double& w) {
  const std::size_t last = grid.size() - 2;
  x = std::clamp(x, grid.front(), grid.back());
  const double step = grid[1] - grid[0];
  i = std::min(static_cast<std::size_t>((x - grid.front()) * (1.0 / step)), last);
  // Rounding of the grid points: move to the cell that really holds x.
  if (i > 0 && x < grid[i]) --i;
  if (i < last && x >= grid[i + 1]) ++i;
  w = (x - grid[i]) / (grid[i + 1] - grid[i]);
}

// The grid cell of (f, v) and its bilinear weights, shared by both maps.
struct Cell {
  std::size_t i, j, n;
  double wf, wv;
  double of(const std::vector<double>& z) const {
    const double a = z[i * n + j], b = z[i * n + j + 1], c = z[(i + 1) * n + j],
                 d = z[(i + 1) * n + j + 1];
    return (1 - wf) * ((1 - wv) * a + wv * b) + wf * ((1 - wv) * c + wv * d);
  }
};

Cell cellOf(const PowerMap& m, double f, double v) {
  if (v < 0) f = -f, v = -v;  // (f, v) ~ (-f, -v)
  Cell c{0, 0, m.speed_m_s.size(), 0, 0};
  locate(m.force_N, f, c.i, c.wf);
  locate(m.speed_m_s, v, c.j, c.wv);
  return c;
}

}  // namespace

double PowerMap::dcPower(double f, double v) const { return cellOf(*this, f, v).of(dc_power_W); }
double PowerMap::dcEfficiency(double f, double v) const {
  return cellOf(*this, f, v).of(efficiency);
}

PowerMap buildPowerMap(const emla::EmlaParams& p, double vmax, double fmax, int ns, int nf,
                       const emla::EvaluationOptions& o) {
  PowerMap m;
  // The first column is the limit v -> 0+ (in motion, forward efficiency), not standstill,
  // whose holding torque would put a step between the first two columns.
  for (int j = 0; j < ns; ++j) m.speed_m_s.push_back(vmax * j / (ns - 1));
  for (int i = 0; i < nf; ++i) m.force_N.push_back(-fmax + 2 * fmax * i / (nf - 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double f : m.force_N)
    for (double v : m.speed_m_s) {
      const emla::EmlaSample<double> s = emla::steadyState(p, f, v > 0 ? v : 1e-9 * vmax, o);
      m.dc_power_W.push_back(s.dc_power_W);
      const double pl = s.load_power_W;
      // Motoring P_load / P_dc; generating P_dc / P_load (0 when nothing returns).
      double eta = nan;
      if (pl > 0) eta = pl / s.dc_power_W;
      if (pl < 0) eta = s.dc_power_W < 0 ? s.dc_power_W / pl : 0.0;
      m.efficiency.push_back(eta);
    }
  return m;
}

void MapEnergyAccumulator::add(double w, double f, double v) {
  const Cell cell = cellOf(*map_, f, v);
  const double p = f * v, eta = cell.of(map_->efficiency);
  double paper = 0;
  if (p > 0 && eta > 0) paper = p / eta;
  if (p < 0 && std::isfinite(eta)) paper = p * eta;
  double dc = cell.of(map_->dc_power_W);
  if (!regen_) paper = std::max(paper, 0.0), dc = std::max(dc, 0.0);
  e_.paper_J += w * paper;
  e_.power_map_J += w * dc;
}

MapEnergies mapEnergies(const PowerMap& map, const std::vector<double>& f,
                        const std::vector<double>& v, double dt, bool regen) {
  MapEnergyAccumulator acc(map, regen);
  for (std::size_t k = 0; k < f.size(); ++k)
    acc.add((k == 0 || k + 1 == f.size()) ? 0.5 * dt : dt, f[k], v[k]);  // trapezoidal
  return acc.energies();
}

}  // namespace hdmm::study
