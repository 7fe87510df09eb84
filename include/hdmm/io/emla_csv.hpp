#pragma once
// Time series of one EMLA along a duty cycle: load side, motor, dq currents and voltages,
// line quantities, powers, every loss and stored-energy rate, and the envelope flags with
// their reasons. Column names carry their units.
#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "hdmm/emla/drivetrain.hpp"

namespace hdmm::io {

// The columns of an EMLA sample, by name, in the CSV's order after t_s, force_N and speed_m_s
// (then come field_weakening and envelope).
struct EmlaSampleColumn {
  const char* name;
  double emla::EmlaSample<double>::*field;
};
extern const std::array<EmlaSampleColumn, 28> kEmlaSampleColumns;

// "current_limit|speed_limit", or "" inside the envelope.
std::string envelopeReasons(unsigned flags);

void writeEmlaCsv(std::ostream& out, const std::vector<double>& t_s,
                  const std::vector<double>& force_N, const std::vector<double>& speed_m_s,
                  const std::vector<emla::EmlaSample<double>>& series);

}  // namespace hdmm::io
