#include "hdmm/io/select_config.hpp"

#include <cmath>

#include "hdmm/io/config_error.hpp"
#include "hdmm/io/yaml_reader.hpp"

namespace hdmm::io {
namespace {

selection::EndFixity fixity(const YamlReader& r, const char* key) {
  using selection::EndFixity;
  const std::string s =
      r.choice(key, {"fixed-free", "pinned-pinned", "fixed-pinned", "fixed-fixed"}, "fixed-pinned");
  for (const EndFixity f : {EndFixity::FixedFree, EndFixity::PinnedPinned, EndFixity::FixedPinned,
                            EndFixity::FixedFixed})
    if (s == selection::endFixityName(f)) return f;
  return EndFixity::FixedPinned;
}

std::size_t whole(const YamlReader& r, const char* key, double lowest, double highest,
                  double fallback) {
  const double v = r.number(key, fallback);
  if (v != std::floor(v) || v < lowest || v > highest)
    r.fail(key, "a whole number from " + std::to_string(static_cast<long long>(lowest)) + " to " +
                    std::to_string(static_cast<long long>(highest)));
  return static_cast<std::size_t>(v);
}

const std::string kObjectiveList = "energy_J, mass_kg, price_EUR, peak_dc_power_W, shift_energy_J";

// Shares of at most 1 that sum to 1 (to 1e-9), each payload within the checked one.
std::vector<selection::ShiftPayload> payloadMix(const YamlReader& r, double checked_kg) {
  if (!r.has("payload_mix")) return {{checked_kg, 1.0}};
  const std::vector<YamlReader> items = r.sequence("payload_mix");
  if (items.empty() || items.size() > 100)
    r.fail("payload_mix", "1 to 100 payloads, each {mass_kg, share}");
  std::vector<selection::ShiftPayload> mix;
  double total = 0;
  for (const YamlReader& item : items) {
    item.expectKeys({"mass_kg", "share"});
    selection::ShiftPayload p{item.nonNegative("mass_kg"), item.positive("share")};
    if (p.mass_kg > checked_kg * (1 + 1e-12))
      item.fail("mass_kg", "at most the checked payload, the grid's largest: " +
                               shownInMessage(checked_kg) + " kg");
    if (p.share > 1) item.fail("share", "a share of the cycles in (0, 1]");
    total += p.share;
    mix.push_back(p);
  }
  if (std::abs(total - 1) > 1e-9)
    r.fail("payload_mix", "shares summing to 1 (they sum to " + shownInMessage(total) + ")");
  return mix;
}

}  // namespace

SelectionOptions loadSelectionOptions(const std::string& file, double checked_payload_kg) {
  return loadSelectionOptions(YamlReader::fromFile(file), checked_payload_kg);
}

SelectionOptions loadSelectionOptions(const YamlReader& config, double checked_payload_kg) {
  if (!config.has("selection"))
    config.fail("selection", "a selection section (at least its required_life_h)");
  const YamlReader r = config.child("selection");
  r.expectKeys({"required_life_h", "objectives", "search", "keep_designs", "layout", "stroke",
                "screw_buckling_fixity", "screw_whirling_support", "nsga2", "payload_mix"});
  SelectionOptions o;
  o.required_life_h = r.positive("required_life_h");
  if (r.has("objectives")) {
    o.objectives.clear();
    const std::vector<YamlReader> items = r.sequence("objectives");
    if (items.empty() || items.size() > 4) r.fail("objectives", "one to four of " + kObjectiveList);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const YamlReader& item = items[i];
      selection::Objective obj{};
      const YAML::Node& n = item.node();
      const std::string key = n.IsScalar() ? n.Scalar() : "";
      if (!selection::objectiveFromKey(key, obj))
        item.failHere(YamlReader::render(n), "one of " + kObjectiveList);
      for (const selection::Objective before : o.objectives)
        if (before == obj) item.failHere(YamlReader::render(n), "each objective once");
      o.objectives.push_back(obj);
    }
  }
  o.search = r.choice("search", {"exhaustive", "nsga2"}, "exhaustive") == "nsga2"
                 ? SearchMethod::Nsga2
                 : SearchMethod::Exhaustive;
  o.keep_designs = whole(r, "keep_designs", 1, 10000, 20);
  o.layout = r.choice("layout", {"folded", "inline"}, "folded") == "inline"
                 ? selection::EmlaLayout::Inline
                 : selection::EmlaLayout::Folded;
  o.duty_strokes = r.choice("stroke", {"machine", "duty"}, "machine") == "duty";
  o.buckling_fixity = fixity(r, "screw_buckling_fixity");
  o.whirling_support = fixity(r, "screw_whirling_support");
  if (auto g = r.optionalChild("nsga2")) {
    g->expectKeys({"population", "generations", "seed", "continuous"});
    // pagmo's NSGA-II needs a population of at least 5 that is a multiple of 4.
    o.population = whole(*g, "population", 8, 4096, 64);
    if (o.population % 4 != 0) g->fail("population", "a multiple of 4 from 8 to 4096");
    o.generations = whole(*g, "generations", 1, 100000, 100);
    o.seed = static_cast<std::uint32_t>(whole(*g, "seed", 0, 4294967295.0, 1));
    o.continuous = g->flag("continuous", false);
  }
  o.payload_mix = payloadMix(r, checked_payload_kg);
  return o;
}

}  // namespace hdmm::io
