#pragma once
// The objectives a selection minimises, and Pareto dominance between evaluated designs.
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "hdmm/select/candidate.hpp"

namespace hdmm::selection {

enum class Objective { Energy, Mass, Price, PeakDcPower, ShiftEnergy };
inline constexpr Objective kObjectives[] = {Objective::Energy, Objective::Mass, Objective::Price,
                                            Objective::PeakDcPower, Objective::ShiftEnergy};

// "energy_J" (battery energy per cycle), "mass_kg" (of the EMLAs), "price_EUR",
// "peak_dc_power_W" (of the summed DC power), "shift_energy_J" (drawn from the battery per shift
// at the payload mix): the config's and the CSV's names.
const char* objectiveKey(Objective o);
// The objective of `key`; false when there is none of that name.
bool objectiveFromKey(std::string_view key, Objective& out);

double objectiveValue(const CandidateEvaluation& c, Objective o);

// The values of `objectives` for c, in their order.
std::vector<double> objectiveValues(const CandidateEvaluation& c,
                                    const std::vector<Objective>& objectives);

// a dominates b: no worse in every objective and better in one (minimisation).
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

// Indices of the non-dominated points of `points` (each of the same length), in their order;
// of equal points only the first is kept. O(n^2 k), for the kept designs of a search.
std::vector<std::size_t> nonDominated(const std::vector<std::vector<double>>& points);

}  // namespace hdmm::selection
