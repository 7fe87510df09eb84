// Evaluations of a group's combinations (docs/method.md §8.6, step 3): one combination on a
// worker's restricted problem, the joint enumeration of a group's options on every worker, and
// the fixed-point iteration of a group too large to enumerate.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "exhaustive_search_detail.hpp"

namespace hdmm::selection::detail {

CandidateEvaluation Search::evaluateOn(Worker& w, const std::vector<int>& members,
                                       const Options& opt) {
  if (w.checks) checkCancelled(o_.check);
  if (stop_) throw Stopped{};
  if (members != w.members) {
    w.members = members;
    w.sub.slots.clear();
    for (const int m : members) w.sub.slots.push_back(P_.slots[static_cast<std::size_t>(m)]);
  }
  std::vector<EmlaParts> parts;
  for (const std::size_t o : opt) parts.push_back(catalogueParts(cat_, decode(o)));
  ++w.evaluated;
  return evaluateCandidate(w.sub, parts);
}

void Search::evaluate(Worker& w, GroupState& g, const Options& opt) {
  const CandidateEvaluation c = evaluateOn(w, g.members, opt);
  Point p;
  p.opt = opt;
  for (const ActuatorEvaluation& e : c.actuators) p.parts.push_back(additiveParts(e));
  // Sums in actuator order, as evaluateCandidate's (the whole machine's are then equal).
  for (const Objective o : o_.objectives) {
    double v = 0;
    if (o == Objective::PeakDcPower)
      v = c.peak_dc_power_W;  // only when the group is the whole machine
    else
      v = additive(p.parts, o, P_);
    p.values.push_back(v);
  }
  ++g.evaluated;
  g.offerClosest(p, c.binding_utilisation_percent);
  if (!c.feasible()) {
    ++w.rejected[c.binding];
    return;
  }
  ++g.feasible;
  ++w.feasible;
  insertFront(g.front, p);
  insertRanked(g.ranked, p, o_.keep);
}

// The product of lists[m] over the members in lexicographic order (the last member fastest),
// on every worker; the partial results merged into g.
void Search::enumerateAll(GroupState& g, const std::vector<std::vector<std::size_t>>& lists) {
  std::uint64_t n = 1;
  for (const auto& l : lists) n *= l.size();
  if (n == 0) return;
  std::vector<GroupState> parts(workers_.size());
  for (GroupState& p : parts) p.members = g.members;
  parallelFor(n, [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
    GroupState& mine = parts[static_cast<std::size_t>(&w - workers_.data())];
    const std::size_t k = lists.size();
    std::vector<std::size_t> idx(k);
    std::uint64_t rest = begin;
    for (std::size_t m = k; m-- > 0;) {
      idx[m] = static_cast<std::size_t>(rest % lists[m].size());
      rest /= lists[m].size();
    }
    Options opt(k);
    for (std::uint64_t j = begin; j < end; ++j) {
      for (std::size_t m = 0; m < k; ++m) opt[m] = lists[m][idx[m]];
      evaluate(w, mine, opt);
      for (std::size_t m = k; m-- > 0;) {
        if (++idx[m] < lists[m].size()) break;
        idx[m] = 0;
      }
    }
  });
  for (const GroupState& p : parts) g.merge(p, o_.keep);
}

void Search::fixedPoint(GroupState& g, const std::vector<std::vector<std::size_t>>& lists) {
  const std::size_t k = g.members.size();
  for (const auto& l : lists)
    if (l.empty()) return;
  std::vector<Options> contexts(1, Options(k));
  for (std::size_t m = 0; m < k; ++m) {
    const std::size_t light = lightest_[static_cast<std::size_t>(g.members[m])];
    contexts[0][m] =
        std::binary_search(lists[m].begin(), lists[m].end(), light) ? light : lists[m].front();
  }
  g.converged = false;
  for (std::size_t it = 1; it <= o_.max_iterations; ++it) {
    g.iterations = it;
    for (const Options& ctx : contexts) {
      evaluate(workers_[0], g, ctx);
      for (std::size_t m = 0; m < k; ++m)
        for (const std::size_t o : lists[m]) {
          if (o == ctx[m]) continue;
          Options opt = ctx;
          opt[m] = o;
          evaluate(workers_[0], g, opt);
        }
    }
    std::vector<Options> next;
    for (const Point& p : g.front) next.push_back(p.opt);
    for (const Point& p : g.ranked) next.push_back(p.opt);
    if (g.front.empty() && g.has_closest) next.push_back(g.closest.opt);
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    if (next == contexts) {
      g.converged = true;
      return;
    }
    contexts = std::move(next);
  }
}

}  // namespace hdmm::selection::detail
