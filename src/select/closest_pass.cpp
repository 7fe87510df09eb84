// Step 5 of the exhaustive search (docs/method.md §8.6): in a group with nothing feasible, the
// closest pass over the combinations the first pass left out, skipping those whose lower bounds
// (screening, alone, or the load checks on the range of the others' bodies) reach the closest.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <set>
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
  // The outermost list's entries dealt out to the workers in turn (the lowest bounds first on
  // every one), the others enumerated under each; the closest found so far is shared.
  const std::size_t outer = order[0];
  std::atomic<double> best{g.closest_u};
  std::atomic<std::uint64_t> spent{0};
  std::atomic<bool> cut{false};
  std::vector<GroupState> parts(workers_.size());
  for (GroupState& p : parts) p.members = g.members;
  const Options seen = g.closest.opt;
  parallelFor(workers_.size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
    if (begin == end) return;
    GroupState& mine = parts[static_cast<std::size_t>(&w - workers_.data())];
    const std::size_t step = workers_.size();
    std::vector<std::size_t> idx(k, 0);
    Options opt(k);
    for (std::size_t o = static_cast<std::size_t>(begin); o < all[outer].size(); o += step) {
      if (all[outer][o].bound >= best || cut) return;
      std::fill(idx.begin(), idx.end(), 0);
      idx[outer] = o;
      while (true) {
        bool first = true, below = true;
        for (std::size_t m = 0; m < k; ++m) {
          const Candidate& c = all[m][idx[m]];
          opt[m] = c.opt;
          first = first && c.first;
          below = below && c.bound < best;
        }
        if (below && !first && opt != seen && !loadsAtOrAbove(w, g.members, opt, best)) {
          if (++spent > o_.closest_limit) {
            cut = true;
            return;
          }
          evaluate(w, mine, opt);
          for (double b = best; mine.closest_u < b;)
            if (best.compare_exchange_weak(b, mine.closest_u)) break;
        }
        // The next combination under this entry, the last of `order` fastest; a list whose
        // next bound is at or above the closest is done for this prefix.
        std::size_t j = k;
        while (j > 1) {
          const std::size_t m = order[j - 1];
          if (++idx[m] < all[m].size() && all[m][idx[m]].bound < best) break;
          idx[m] = 0;
          --j;
        }
        if (j <= 1) break;
      }
    }
  });
  for (const GroupState& p : parts) g.merge(p, o_.keep);
  if (cut) g.closest_exact = false;
}

}  // namespace hdmm::selection::detail
