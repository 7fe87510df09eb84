// Step 5 of the exhaustive search (docs/method.md §8.6): in a group with nothing feasible, the
// closest pass over the combinations the first pass left out, skipping those whose lower bounds
// (screening, alone, or the load checks on the range of the others' bodies) reach the closest.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "exhaustive_search_detail.hpp"

namespace hdmm::selection::detail {

// Nothing feasible in a group: only combinations whose every option's bound is below the
// closest found can be closer; evaluate those the first pass left out. Each list in ascending
// bound, the members with bounds (judged alone, or screened out) outermost, so that the
// closest tightens early and the rest is skipped unevaluated.
// A member that others load: each option's bound raised to the highest utilisation of its
// load checks on the range of every option of the others (loadCheckBound over the sum of the
// per-member ranges, which holds every machine's term; the margins add up too), a lower bound
// of its binding utilisation in every combination.
void Search::loadBounds(const std::vector<int>& members, std::vector<std::vector<Candidate>>& all) {
  for (std::size_t m = 0; m < members.size(); ++m) {
    const auto slot = static_cast<std::size_t>(members[m]);
    if (selfContained(members[m])) continue;
    OtherBodiesRange range;
    for (std::size_t b = 0; b < members.size(); ++b) {
      const std::vector<int>& from = loads_[slot];
      if (b == m || std::find(from.begin(), from.end(), members[b]) == from.end()) continue;
      // b's distinct parameter sets.
      std::set<std::vector<std::uint64_t>> seen;
      std::vector<std::vector<InertialParameters>> sets;
      for (const Candidate& c : all[b]) {
        std::vector<InertialParameters> pi(P_.regressor.bodies.size(), InertialParameters::Zero());
        setSlotParameters(P_, static_cast<std::size_t>(members[b]),
                          catalogueParts(cat_, decode(c.opt)), pi);
        std::vector<std::uint64_t> key;
        for (const InertialParameters& x : pi)
          for (Eigen::Index i = 0; i < x.size(); ++i) {
            std::uint64_t bits = 0;
            std::memcpy(&bits, &x(i), sizeof bits);
            key.push_back(bits);
          }
        if (seen.insert(std::move(key)).second) sets.push_back(std::move(pi));
      }
      const OtherBodiesRange r = otherBodiesRange(P_, slot, sets);
      if (range.lo_N.empty()) {
        range = r;
        continue;
      }
      for (std::size_t i = 0; i < r.lo_N.size(); ++i) {
        range.lo_N[i] += r.lo_N[i];
        range.hi_N[i] += r.hi_N[i];
        range.magnitude_N[i] += r.magnitude_N[i];
      }
    }
    if (range.lo_N.empty()) continue;
    parallelFor(all[m].size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
      for (std::uint64_t j = begin; j < end; ++j) {
        if (w.checks) checkCancelled(o_.check);
        if (stop_) throw Stopped{};
        Candidate& c = all[m][j];
        const LoadCheckBound bound =
            loadCheckBound(P_, slot, catalogueParts(cat_, decode(c.opt)), range, w.single);
        c.bound = std::max(c.bound, finiteOrInf(bound.binding_utilisation_percent));
      }
    });
  }
}

// The load checks of a combination's members that others load, on its exact loads (a range
// of one machine: loadCheckBound, no EMLA chain): one at or above `u` puts the combination's
// binding utilisation there too.
bool Search::loadsAtOrAbove(Worker& w, const std::vector<int>& members, const Options& opt,
                            double u) {
  std::vector<InertialParameters> pi(P_.regressor.bodies.size(), InertialParameters::Zero());
  for (std::size_t m = 0; m < members.size(); ++m)
    setSlotParameters(P_, static_cast<std::size_t>(members[m]),
                      catalogueParts(cat_, decode(opt[m])), pi);
  for (std::size_t m = 0; m < members.size(); ++m) {
    if (selfContained(members[m])) continue;
    const auto slot = static_cast<std::size_t>(members[m]);
    const LoadCheckBound bound = loadCheckBound(P_, slot, catalogueParts(cat_, decode(opt[m])),
                                                otherBodiesRange(P_, slot, {pi}), w.single);
    if (finiteOrInf(bound.binding_utilisation_percent) >= u) return true;
  }
  return false;
}

void Search::closestPass(GroupState& g, std::vector<std::vector<Candidate>> all) {
  const std::size_t k = all.size();
  for (const auto& l : all)
    if (l.empty()) return;
  loadBounds(g.members, all);
  const auto byBound = [](const Candidate& x, const Candidate& y) { return x.bound < y.bound; };
  if (!g.has_closest) {  // nothing paired yet: start from the lowest bounds
    Options seed(k);
    for (std::size_t m = 0; m < k; ++m)
      seed[m] = std::min_element(all[m].begin(), all[m].end(), byBound)->opt;
    evaluate(workers_[0], g, seed);
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> top(k, 0);
  for (std::size_t m = 0; m < k; ++m) {
    std::erase_if(all[m], [&g](const Candidate& c) { return c.bound >= g.closest_u; });
    if (all[m].empty()) return;
    std::stable_sort(all[m].begin(), all[m].end(), byBound);
    top[m] = all[m].back().bound;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&top](std::size_t x, std::size_t y) { return top[x] > top[y]; });
  // A unit of work: one entry of the outermost list, the others enumerated under it with its
  // own closest, from the bound of its round. The units of a round run on the workers; their
  // results are merged in entry order after it, so what the pass evaluates and counts depends
  // on the input only, not on the timing or the number of threads.
  const std::size_t outer = order[0];
  const Options seen = g.closest.opt;
  struct Unit {
    GroupState state;
    std::uint64_t evaluated = 0, feasible = 0;
    std::map<std::string, std::uint64_t> rejected;
    bool cut = false;  // reached the pass's remaining budget
  };
  const auto runUnit = [&](Worker& w, std::size_t o, double bound, std::uint64_t budget,
                           Unit& unit) {
    unit.state.members = g.members;
    // The worker's counts set aside: the unit's own are kept apart until it is merged.
    std::swap(unit.evaluated, w.evaluated);
    std::swap(unit.feasible, w.feasible);
    std::swap(unit.rejected, w.rejected);
    double best = bound;
    std::uint64_t spent = 0;
    std::vector<std::size_t> idx(k, 0);
    idx[outer] = o;
    Options opt(k);
    while (true) {
      bool first = true, below = true;
      for (std::size_t m = 0; m < k; ++m) {
        const Candidate& c = all[m][idx[m]];
        opt[m] = c.opt;
        first = first && c.first;
        below = below && c.bound < best;
      }
      if (below && !first && opt != seen && !loadsAtOrAbove(w, g.members, opt, best)) {
        if (++spent > budget) {
          unit.cut = true;
          break;
        }
        evaluate(w, unit.state, opt);
        best = std::min(best, unit.state.closest_u);
      }
      // The next combination under this entry, the last of `order` fastest; a list whose next
      // bound is at or above the closest is done for this prefix.
      std::size_t j = k;
      while (j > 1) {
        const std::size_t m = order[j - 1];
        if (++idx[m] < all[m].size() && all[m][idx[m]].bound < best) break;
        idx[m] = 0;
        --j;
      }
      if (j <= 1) break;
    }
    std::swap(unit.evaluated, w.evaluated);
    std::swap(unit.feasible, w.feasible);
    std::swap(unit.rejected, w.rejected);
  };
  // Rounds of 1, 2, 4, then 8 entries (a number fixed, not the threads', or the result would
  // depend on them): the closest tightens most in the first entries, from the lowest bounds.
  constexpr std::size_t kRound = 8;
  std::uint64_t spent = 0;
  Worker& w0 = workers_[0];
  for (std::size_t r0 = 0, size = 1; r0 < all[outer].size();
       r0 += size, size = std::min(2 * size, kRound)) {
    const double bound = g.closest_u;
    if (all[outer][r0].bound >= bound) break;  // ascending: no later entry is below it
    const std::size_t n = std::min(size, all[outer].size() - r0);
    const std::uint64_t budget = o_.closest_limit - spent;
    std::vector<Unit> units(n);
    std::atomic<std::size_t> next{0};
    parallelFor(workers_.size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
      if (begin == end) return;
      for (std::size_t u = next++; u < n; u = next++) {
        if (w.checks) checkCancelled(o_.check);
        if (stop_) throw Stopped{};
        if (all[outer][r0 + u].bound < bound) runUnit(w, r0 + u, bound, budget, units[u]);
      }
    });
    bool cut = false;
    for (Unit& u : units) {
      spent += u.evaluated;
      if (u.cut || spent > o_.closest_limit) {
        cut = true;  // this unit and the later ones left out of the result
        spent -= u.evaluated;
        break;
      }
      g.merge(u.state, o_.keep);
      w0.evaluated += u.evaluated;
      w0.feasible += u.feasible;
      for (const auto& [reason, count] : u.rejected) w0.rejected[reason] += count;
    }
    if (cut) {
      g.closest_exact = false;
      break;
    }
  }
}

}  // namespace hdmm::selection::detail
