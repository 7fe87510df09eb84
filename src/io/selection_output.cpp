#include "hdmm/io/selection_output.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hdmm/io/csv_number.hpp"

namespace hdmm::io {
namespace {

using nlohmann::ordered_json;

ordered_json selectionNumber(double v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

// CSV text fields here are catalogue ids and check names: quoted when they hold a comma or a
// quote, the quote doubled (RFC 4180).
std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

ordered_json designJson(const SelectedDesign& d, std::size_t rank) {
  const selection::CandidateEvaluation& c = d.evaluation;
  ordered_json j;
  if (rank > 0) j["rank"] = rank;
  j["on_front"] = d.on_front;
  j["feasible"] = c.feasible();
  for (const selection::Objective o : selection::kObjectives)
    j[selection::objectiveKey(o)] = selectionNumber(selection::objectiveValue(c, o));
  j["binding"] = c.binding;
  j["binding_utilisation_percent"] = selectionNumber(c.binding_utilisation_percent);
  j["config"] = d.config_file.empty() ? ordered_json(nullptr) : ordered_json(d.config_file);
  ordered_json acts = ordered_json::array();
  for (const selection::ActuatorEvaluation& a : c.actuators) {
    ordered_json ja = {{"actuator", a.emla.name},
                       {"motor", a.parts.motor->id},
                       {"gearhead", a.parts.gearhead->id},
                       {"screw", a.parts.screw->id},
                       {"energy_J", selectionNumber(a.summary.energy_J)},
                       {"mass_kg", selectionNumber(a.mass_kg)},
                       {"price_EUR", selectionNumber(a.price_EUR)},
                       {"screw_l10_life_h", selectionNumber(a.screw.life_h)}};
    ordered_json checks;
    for (const selection::CheckValue& v : selection::checksOf(a))
      checks[v.key] = {{"utilisation_percent", selectionNumber(v.utilisation_percent)},
                       {"margin_percent", selectionNumber(100 - v.utilisation_percent)},
                       {"pass", v.pass}};
    ja["checks"] = checks;
    acts.push_back(ja);
  }
  j["actuators"] = acts;
  return j;
}

}  // namespace

std::string designParts(const selection::CandidateEvaluation& c) {
  std::string s;
  for (const selection::ActuatorEvaluation& a : c.actuators) {
    if (!s.empty()) s += "; ";
    s += a.emla.name;
    s += ": ";
    s += a.parts.motor->id;
    s += " + ";
    s += a.parts.gearhead->id;
    s += " + ";
    s += a.parts.screw->id;
  }
  return s;
}

void writeDesignsCsv(std::ostream& out, const SelectionReport& r, bool front_only) {
  out << "rank,on_front";
  for (const selection::Objective o : selection::kObjectives)
    out << ',' << selection::objectiveKey(o);
  out << ",binding,binding_utilisation_percent,config";
  if (!r.designs.empty())
    for (const selection::ActuatorEvaluation& a : r.designs.front().evaluation.actuators) {
      const std::string& n = a.emla.name;
      out << ',' << n << "_motor," << n << "_gearhead," << n << "_screw," << n << "_energy_J," << n
          << "_mass_kg," << n << "_price_EUR";
      for (const selection::CheckValue& v : selection::checksOf(a))
        out << ',' << n << '_' << v.key << "_utilisation_percent";
    }
  out << '\n';
  for (std::size_t i = 0; i < r.designs.size(); ++i) {
    const SelectedDesign& d = r.designs[i];
    if (front_only && !d.on_front) continue;
    const selection::CandidateEvaluation& c = d.evaluation;
    out << i + 1 << ',' << (d.on_front ? 1 : 0);
    for (const selection::Objective o : selection::kObjectives)
      out << ',' << csvNumber(selection::objectiveValue(c, o));
    out << ',' << csvText(c.binding) << ',' << csvNumber(c.binding_utilisation_percent) << ','
        << csvText(d.config_file);
    for (const selection::ActuatorEvaluation& a : c.actuators) {
      out << ',' << csvText(a.parts.motor->id) << ',' << csvText(a.parts.gearhead->id) << ','
          << csvText(a.parts.screw->id) << ',' << csvNumber(a.summary.energy_J) << ','
          << csvNumber(a.mass_kg) << ',' << csvNumber(a.price_EUR);
      for (const selection::CheckValue& v : selection::checksOf(a))
        out << ',' << csvNumber(v.utilisation_percent);
    }
    out << '\n';
  }
}

void writeRejectionsCsv(std::ostream& out, const SelectionReport& r) {
  out << "reason,candidates\n";
  for (const auto& [reason, count] : r.rejected) out << csvText(reason) << ',' << count << '\n';
}

void writeSelectionJson(std::ostream& out, const SelectionReport& r) {
  ordered_json j;
  j["config"] = r.config_file;
  j["catalogue"] = r.catalogue_folder;
  j["method"] = r.method;
  j["payload_kg"] = r.payload_kg;
  j["required_life_h"] = r.required_life_h;
  ordered_json objectives = ordered_json::array();
  for (const selection::Objective o : r.objectives)
    objectives.push_back(selection::objectiveKey(o));
  j["objectives"] = objectives;
  j["candidates"] = r.candidates;
  j["evaluated"] = r.evaluated;
  j["feasible"] = r.feasible;
  j["evaluations_passed"] = r.evaluations_passed;
  ordered_json rejected = ordered_json::array();
  for (const auto& [reason, count] : r.rejected)
    rejected.push_back({{"reason", reason}, {"candidates", count}});
  j["rejected"] = rejected;
  j["search_s"] = r.search_s;
  j["exact"] = r.exact;
  j["search_notes"] = r.search_notes;
  ordered_json designs = ordered_json::array();
  for (std::size_t i = 0; i < r.designs.size(); ++i)
    designs.push_back(designJson(r.designs[i], i + 1));
  j["designs"] = designs;
  j["closest_infeasible"] = r.closest ? designJson(*r.closest, 0) : ordered_json(nullptr);
  out << j.dump(2) << '\n';
}

}  // namespace hdmm::io
