#pragma once
// Writers of a study's results: summary.json (every scalar, units in the keys), sweep.csv
// (one row per payload) and timeseries_<payload>kg.csv (the selected payloads, decimated).
#include <ostream>
#include <string>
#include <vector>

#include "hdmm/io/study_config.hpp"
#include "hdmm/study/sizing.hpp"

namespace hdmm::io {

struct StudyReport {
  std::string config_file;
  const StudyInputs* inputs = nullptr;
  const IkResult* motion = nullptr;
  const study::SweepResult* sweep = nullptr;
  std::vector<study::ActuatorSizing> actuators;
  std::vector<study::BatteryPoint> battery;
};

void writeSummaryJson(std::ostream& out, const StudyReport& report);
void writeSweepCsv(std::ostream& out, const StudyReport& report);
void writeTimeseriesCsv(std::ostream& out, const StudyReport& report, std::size_t series_index);
std::string timeseriesFileName(double payload_kg);  // "timeseries_150kg.csv"

}  // namespace hdmm::io
