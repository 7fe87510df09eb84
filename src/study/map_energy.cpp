#include "hdmm/study/map_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hdmm::study {
namespace {

// Index i and weight w with x between grid[i] and grid[i + 1], clamped; the grid is uniform,
// so both come from (x - x_0) / step. R is double or Lanes (an index per lane).
template <class R>
void locate(const std::vector<double>& grid, R x, IntsOf<R>& i, R& w) {
  using std::max;
  using std::min;
  using Index = IntsOf<R>;
  x = min(max(x, R(grid.front())), R(grid.back()));
  const R t = (x - grid.front()) * (1.0 / (grid[1] - grid[0]));
  i = min(Index(toIndex(t)), Index(grid.size() - 2));
  w = t - toReal(i);
}

// The grid cell of (f, v) and its bilinear weights, shared by both maps.
template <class R>
struct Cell {
  IntsOf<R> i;
  std::size_t j, n;
  R wf;
  double wv;
  R of(const std::vector<double>& z) const {
    using Index = IntsOf<R>;
    const Index row = i * Index(n) + Index(j);
    const double* p = z.data();
    const R a = gather(p, row), b = gather(p, row + Index(1)), c = gather(p, row + Index(n)),
            d = gather(p, row + Index(n + 1));
    return (1 - wf) * ((1 - wv) * a + wv * b) + wf * ((1 - wv) * c + wv * d);
  }
};

// The lanes' bilinear interpolation from the column-major copy z_cols: along speed on the
// rows lo .. lo + kLanes - 1 of columns j and j + 1 (two loads), then along force per lane
// (two permutes). Where the lanes' rows span more than that window, the gathers of Cell::of.
[[gnu::always_inline]] inline Lanes lanesOf(const Cell<Lanes>& cell, const std::vector<double>& z,
                                            const std::vector<double>& z_cols, std::size_t stride) {
  const std::int64_t lo = minOf(cell.i);
  if (maxOf(cell.i) - lo > kLanes - 2) return cell.of(z);
  const double* c0 = z_cols.data() + cell.j * stride + static_cast<std::size_t>(lo);
  const Lanes rows = (1 - cell.wv) * loadLanes(c0) + cell.wv * loadLanes(c0 + stride);
  const LaneInts k = cell.i + LaneInts(-lo);
  return (1 - cell.wf) * permute(rows, k) + cell.wf * permute(rows, k + LaneInts(1));
}

template <class R>
R lookup(const Cell<R>& cell, const std::vector<double>& z, const std::vector<double>& z_cols,
         std::size_t stride) {
  if constexpr (kIsLanes<R>)
    return lanesOf(cell, z, z_cols, stride);
  else
    return cell.of(z);
}

// Column-major copy of a row-major [force][speed] table, columns padded to `stride`.
std::vector<double> columnsOf(const std::vector<double>& z, std::size_t n_force,
                              std::size_t n_speed, std::size_t stride) {
  std::vector<double> cols(n_speed * stride, 0.0);
  for (std::size_t j = 0; j < n_speed; ++j)
    for (std::size_t i = 0; i < n_force; ++i) cols[j * stride + i] = z[i * n_speed + j];
  return cols;
}

template <class R>
Cell<R> cellOf(const PowerMap& m, R f, double v) {
  if (v < 0) f = -f, v = -v;  // (f, v) ~ (-f, -v)
  Cell<R> c{0, 0, m.speed_m_s.size(), 0.0, 0.0};
  locate(m.force_N, f, c.i, c.wf);
  locate(m.speed_m_s, v, c.j, c.wv);
  return c;
}

}  // namespace

double PowerMap::dcPower(double f, double v) const {
  return cellOf<double>(*this, f, v).of(dc_power_W);
}
double PowerMap::dcEfficiency(double f, double v) const {
  return cellOf<double>(*this, f, v).of(efficiency);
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
  m.column_stride = static_cast<std::size_t>(nf) + kLanes;
  m.dc_power_columns_W = columnsOf(m.dc_power_W, nf, ns, m.column_stride);
  m.efficiency_columns = columnsOf(m.efficiency, nf, ns, m.column_stride);
  return m;
}

template <class R>
void BasicMapEnergyAccumulator<R>::add(double w, const R& f, double v) {
  using std::isfinite;
  using std::max;
  const Cell<R> cell = cellOf(*map_, f, v);
  const std::size_t stride = map_->column_stride;
  const R p = f * v, eta = lookup(cell, map_->efficiency, map_->efficiency_columns, stride);
  R paper = select(p > 0.0 && eta > 0.0, R(p / eta), R(0.0));
  paper = select(p < 0.0 && isfinite(eta), R(p * eta), paper);
  R dc = lookup(cell, map_->dc_power_W, map_->dc_power_columns_W, stride);
  if (!regen_) paper = max(paper, R(0.0)), dc = max(dc, R(0.0));
  paper_J_ += w * paper;
  power_map_J_ += w * dc;
}

template class BasicMapEnergyAccumulator<double>;
template class BasicMapEnergyAccumulator<Lanes>;

MapEnergies mapEnergies(const PowerMap& map, const std::vector<double>& f,
                        const std::vector<double>& v, double dt, bool regen) {
  MapEnergyAccumulator acc(map, regen);
  for (std::size_t k = 0; k < f.size(); ++k)
    acc.add((k == 0 || k + 1 == f.size()) ? 0.5 * dt : dt, f[k], v[k]);  // trapezoidal
  return acc.energies();
}

}  // namespace hdmm::study
