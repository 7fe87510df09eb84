#pragma once
// Every actuator's EMLA along the study's motion at one payload, as `hdmm emla` computes it,
// with no console or file output (the CLI and the Python package both call it).
#include <vector>

#include "hdmm/emla/drivetrain.hpp"
#include "hdmm/io/study_config.hpp"

namespace hdmm::io {

struct EmlaRun {
  double payload_kg = 0;
  std::vector<double> t_s;                                    // [sample]
  std::vector<std::vector<double>> force_N;                   // [actuator][sample], the load force
  std::vector<std::vector<double>> speed_m_s;                 // [actuator][sample], the stroke rate
  std::vector<std::vector<emla::EmlaSample<double>>> series;  // [actuator][sample]
};

// The load forces of `motion` at payload_kg and every actuator's EMLA chain along them;
// regenerated power goes to the battery, or to a brake resistor when regeneration_to_battery
// is false. Needs `in` loaded with the trajectory and emla.
EmlaRun runEmla(const StudyInputs& in, const IkResult& motion, double payload_kg,
                bool regeneration_to_battery);

}  // namespace hdmm::io
