#pragma once
// The exhaustive search's points (docs/method.md §8.6): a group's combination or a whole design
// with its additive parts and objective values, and the Pareto front and the ranked list they are
// kept in. Internal to src/select.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "hdmm/select/actuator_evaluation.hpp"
#include "hdmm/select/candidate.hpp"
#include "hdmm/select/objectives.hpp"
#include "hdmm/study/sizing.hpp"

namespace hdmm::selection::detail {

using Options = std::vector<std::size_t>;  // one option index per actuator of a set

// A group's combination (or a whole design): its options, the additive objectives of each of
// its actuators (energy, mass, price, energy at the payload mix), its objective values, its
// binding.
using AdditiveParts = std::array<double, 4>;
struct Point {
  Options opt;
  std::vector<AdditiveParts> parts;
  std::vector<double> values;
};

inline bool pointLess(const Point& a, const Point& b) {
  if (a.values != b.values) return a.values < b.values;
  return a.opt < b.opt;
}

// The non-dominated set, keeping points of equal values (ties are resolved at the end).
inline void insertFront(std::vector<Point>& front, const Point& p) {
  for (const Point& q : front)
    if (q.opt == p.opt || dominates(q.values, p.values)) return;
  std::erase_if(front, [&p](const Point& q) { return dominates(p.values, q.values); });
  front.push_back(p);
}

// The `keep` best by pointLess, sorted.
inline void insertRanked(std::vector<Point>& ranked, const Point& p, std::size_t keep) {
  if (keep == 0) return;
  if (ranked.size() == keep && !pointLess(p, ranked.back())) return;
  for (const Point& q : ranked)
    if (q.opt == p.opt) return;
  ranked.insert(std::upper_bound(ranked.begin(), ranked.end(), p, pointLess), p);
  if (ranked.size() > keep) ranked.pop_back();
}

inline AdditiveParts additiveParts(const ActuatorEvaluation& e) {
  return {e.summary.energy_J, e.mass_kg, e.price_EUR, e.mix_energy_J};
}

// An objective that sums over the actuators, from their parts summed in actuator order as
// evaluateCandidate sums them (the energy per shift is affine in the mix energies' sum).
inline std::size_t partIndex(Objective o) {
  return o == Objective::Energy ? 0 : o == Objective::Mass ? 1 : o == Objective::Price ? 2 : 3;
}

inline double additive(const std::vector<AdditiveParts>& parts, Objective o,
                       const SelectionProblem& P) {
  const std::size_t i = partIndex(o);
  double v = 0;
  for (const AdditiveParts& part : parts) v += part[i];
  return o == Objective::ShiftEnergy ? study::shiftEnergy_J(P.battery, v) : v;
}

}  // namespace hdmm::selection::detail
