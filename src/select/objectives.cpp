#include "hdmm/select/objectives.hpp"

#include <algorithm>

namespace hdmm::selection {

const char* objectiveKey(Objective o) {
  switch (o) {
    case Objective::Energy:
      return "energy_J";
    case Objective::Mass:
      return "mass_kg";
    case Objective::Price:
      return "price_EUR";
    case Objective::PeakDcPower:
      return "peak_dc_power_W";
    case Objective::ShiftEnergy:
      return "shift_energy_J";
  }
  return "";
}

bool objectiveFromKey(std::string_view key, Objective& out) {
  for (const Objective o : kObjectives)
    if (key == objectiveKey(o)) {
      out = o;
      return true;
    }
  return false;
}

double objectiveValue(const CandidateEvaluation& c, Objective o) {
  switch (o) {
    case Objective::Energy:
      return c.energy_J;
    case Objective::Mass:
      return c.mass_kg;
    case Objective::Price:
      return c.price_EUR;
    case Objective::PeakDcPower:
      return c.peak_dc_power_W;
    case Objective::ShiftEnergy:
      return c.shift_energy_J;
  }
  return 0;
}

std::vector<double> objectiveValues(const CandidateEvaluation& c,
                                    const std::vector<Objective>& objectives) {
  std::vector<double> v;
  v.reserve(objectives.size());
  for (const Objective o : objectives) v.push_back(objectiveValue(c, o));
  return v;
}

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) better = true;
  }
  return better;
}

std::vector<std::size_t> nonDominated(const std::vector<std::vector<double>>& points) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool kept = true;
    for (std::size_t j = 0; j < points.size() && kept; ++j)
      if (j != i && (dominates(points[j], points[i]) || (j < i && points[j] == points[i])))
        kept = false;
    if (kept) front.push_back(i);
  }
  return front;
}

}  // namespace hdmm::selection
