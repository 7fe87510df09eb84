#include "hdmm/io/efficiency_map_csv.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "hdmm/io/csv_number.hpp"

namespace hdmm::io {
namespace {

// ",<value>", or "," alone where the value is undefined.
void cell(std::ostream& out, double v, bool first = false) {
  if (!first) out << ',';
  out << csvNumber(v);
}

void mapHeader(std::ostream& out) {
  out << "speed_m_s,force_N,efficiency_dc,efficiency_terminal,inside_peak,inside_continuous\n";
}

// Rows of one force line i.
void mapRow(std::ostream& out, const emla::EfficiencyMap& m, int i) {
  for (int j = 0; j < static_cast<int>(m.grid.speed_m_s.size()); ++j) {
    cell(out, m.grid.speed_m_s[j], true);
    cell(out, m.grid.force_N[i]);
    cell(out, m.efficiency_dc(i, j));
    cell(out, m.efficiency_terminal(i, j));
    out << ',' << (m.insidePeak(i, j) ? 1 : 0) << ',' << (m.insideContinuous(i, j) ? 1 : 0) << '\n';
  }
}

void envelopeRows(std::ostream& out, const emla::EfficiencyMap& m) {
  for (std::size_t j = 0; j < m.peak.speed_m_s.size(); ++j) {
    cell(out, m.peak.speed_m_s[j], true);
    cell(out, m.peak.force_N[j]);
    cell(out, m.continuous.force_N[j]);
    out << '\n';
  }
}

}  // namespace

void writeEfficiencyMapCsv(std::ostream& out, const emla::EfficiencyMap& map) {
  mapHeader(out);
  const int n = static_cast<int>(map.grid.force_N.size());
  // Ascending force: generating grids run from 0 down.
  const bool reverse = map.quadrant == emla::Quadrant::Generating;
  for (int k = 0; k < n; ++k) mapRow(out, map, reverse ? n - 1 - k : k);
}

void writeEfficiencyMapCsv(std::ostream& out, const emla::EfficiencyMap& motoring,
                           const emla::EfficiencyMap& generating) {
  mapHeader(out);
  for (int i = static_cast<int>(generating.grid.force_N.size()) - 1; i >= 0; --i)
    if (generating.grid.force_N[i] < 0) mapRow(out, generating, i);
  for (int i = 0; i < static_cast<int>(motoring.grid.force_N.size()); ++i)
    if (motoring.grid.force_N[i] >= 0) mapRow(out, motoring, i);
}

void writeEnvelopeCsv(std::ostream& out, const emla::EfficiencyMap& map) {
  out << "speed_m_s,peak_force_N,continuous_force_N\n";
  envelopeRows(out, map);
}

void writeEnvelopeCsv(std::ostream& out, const emla::EfficiencyMap& motoring,
                      const emla::EfficiencyMap& generating) {
  out << "speed_m_s,peak_force_N,continuous_force_N\n";
  envelopeRows(out, motoring);
  envelopeRows(out, generating);
}

}  // namespace hdmm::io
