#pragma once
// The `selection` section of a study config (docs/config.md, "Selection"): what `hdmm select`
// asks of the parts and how it searches. The payload is the study's: the checks are made at the
// largest payload of study.payload_grid_kg, the worst of the range.
#include <cstdint>
#include <string>
#include <vector>

#include "hdmm/io/yaml_reader.hpp"
#include "hdmm/select/emla_body_model.hpp"
#include "hdmm/select/objectives.hpp"
#include "hdmm/select/part_checks.hpp"

namespace hdmm::io {

enum class SearchMethod { Exhaustive, Nsga2 };

struct SelectionOptions {
  double required_life_h = 0;  // the screws' L10 service life asked, in hours
  std::vector<selection::Objective> objectives = {
      selection::Objective::Energy, selection::Objective::Mass, selection::Objective::Price};
  SearchMethod search = SearchMethod::Exhaustive;
  std::size_t keep_designs = 20;  // the ranked feasible designs written
  selection::EmlaLayout layout = selection::EmlaLayout::Folded;
  bool duty_strokes = false;  // stroke: duty (selection::sizeForDutyStrokes); machine otherwise
  selection::EndFixity buckling_fixity = selection::EndFixity::FixedPinned;
  selection::EndFixity whirling_support = selection::EndFixity::FixedPinned;
  std::size_t population = 64, generations = 100;  // nsga2
  std::uint32_t seed = 1;
  bool continuous = false;  // nsga2: gear ratio, screw lead and motor scale as continuous too
  // The payloads of a shift and their shares of its cycles, for the shift_energy_J objective;
  // by default every cycle at the checked payload.
  std::vector<selection::ShiftPayload> payload_mix;
};

// Raises ConfigError (file:line:col, key, value, expected) on a bad section; a config without
// one is refused too: the required life has no default. `checked_payload_kg`, the payload the
// checks are made at (the largest of the study's grid), bounds the payload mix: a cycle with a
// heavier payload would go unchecked.
SelectionOptions loadSelectionOptions(const std::string& config_file, double checked_payload_kg);
// The same from a config already parsed (a changed io::ConfigDocument's root()).
SelectionOptions loadSelectionOptions(const YamlReader& config, double checked_payload_kg);

}  // namespace hdmm::io
