// Step 3's reduction by bodies (docs/method.md §8.6): a group of two whose self-contained member
// loads the other only through its bodies, the other member evaluated once per body class (its
// load checks bounded on the classes' range first) and the pairs combined from the two parts.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "exhaustive_search_detail.hpp"

namespace hdmm::selection::detail {

// Step 3's reduction by bodies. In a group of two whose member s nothing else loads, the other
// member r is loaded by s only through s's bodies: r's loads are f0 + Y p with p the
// parameters of the regressor's columns of r, and those of s's bodies are the only part of p
// that s's option sets. Two options of s with the same such parameters (to the bit) give r the
// same loads, so the same evaluation, to the bit; and s's own evaluation does not depend on r
// (self-contained). A pair's evaluation is then r's given s's body class and s's alone: r is
// evaluated once per distinct class, not once per option of s (the body model reads the
// motor's mass and size, the gearhead's mass and length and the screw's diameter, mass and nut,
// not the ratio or the lead). The index of s in `members`, or -1 when this does not apply (or
// the peak DC power, which sums over the actuators, is an objective).
int Search::bodySource(const std::vector<int>& members) const {
  if (!o_.reduce_by_bodies || peak_dc_ || members.size() != 2) return -1;
  const bool s0 = selfContained(members[0]), s1 = selfContained(members[1]);
  if (s0 == s1) return -1;
  return s0 ? 0 : 1;
}

// The options of s that passed alone, in classes of equal parameters in r's columns.
// `base`: the parameters of the other bodies (empty: zero), those of s's written over.
Search::BodyClasses Search::bodyClasses(int r, int s, const std::vector<Candidate>& options,
                                        const std::vector<AdditiveParts>& parts,
                                        const std::vector<InertialParameters>& base) const {
  BodyClasses out;
  const ActuatorSlot& slot = P_.slots[static_cast<std::size_t>(s)];
  const BodyRegressor::Columns& cols =
      P_.regressor
          .columns[static_cast<std::size_t>(P_.slots[static_cast<std::size_t>(r)].actuator)];
  std::map<std::vector<std::uint64_t>, std::size_t> index;
  std::vector<InertialParameters> pi =
      base.empty()
          ? std::vector<InertialParameters>(P_.regressor.bodies.size(), InertialParameters::Zero())
          : base;
  for (std::size_t j = 0; j < options.size(); ++j) {
    out.parts.push_back(j < parts.size() ? parts[j] : AdditiveParts{});
    out.u.push_back(options[j].bound);
    out.opt.push_back(options[j].opt);
    if (!options[j].first) continue;
    setSlotParameters(P_, static_cast<std::size_t>(s), catalogueParts(cat_, decode(options[j].opt)),
                      pi);
    std::vector<std::uint64_t> key;
    appendBodyBits(cols, slot, pi, key);
    const auto [it, added] = index.try_emplace(std::move(key), out.rep.size());
    if (added) {
      out.rep.push_back(options[j].opt);
      out.members.emplace_back();
      out.pi.push_back(pi);
    }
    out.members[it->second].push_back(j);
  }
  return out;
}

namespace {

// f is dominated with margin by q: q no worse in every objective and better in one by more
// than the rounding of adding any other part of at most `other` (in magnitude) to both, so that
// every sum with f is strictly dominated by the same sum with q: with x < y exact and
// y - x > ulp(max(|x|, |y|)) (at most 2^-52 (max(|f|, |q|) + other)), fl(x) < fl(y); rounding
// is monotone, so x <= y gives fl(x) <= fl(y). (An energy may be negative: hence |q|.)
bool dominatesWithMargin(const std::vector<double>& q, const std::vector<double>& f,
                         const std::vector<double>& other, const std::vector<char>& strict) {
  bool better = false;
  for (std::size_t j = 0; j < q.size(); ++j) {
    if (q[j] > f[j]) return false;
    if (!strict[j]) continue;
    const double margin = (std::max(std::abs(f[j]), std::abs(q[j])) + other[j]) * 0x1p-50;
    if (f[j] - q[j] > margin) better = true;
  }
  return better;
}

// Indices of `values` not dominated with margin by another of them.
std::vector<std::size_t> marginFront(const std::vector<std::vector<double>>& values,
                                     const std::vector<double>& other,
                                     const std::vector<char>& strict) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < values.size(); ++i) {
    bool dominated = false;
    for (const std::size_t f : front)
      if (dominatesWithMargin(values[f], values[i], other, strict)) {
        dominated = true;
        break;
      }
    if (dominated) continue;
    std::erase_if(front, [&](std::size_t f) {
      return dominatesWithMargin(values[i], values[f], other, strict);
    });
    front.push_back(i);
  }
  std::sort(front.begin(), front.end());
  return front;
}

}  // namespace

// The pairs of a reduced group: r (the other member) evaluated with each class's bodies, then
// every pair of a class combined from r's evaluation and s's alone. Only pairs of s options
// that passed alone (the rest are the closest pass's).
void Search::reducedPairs(GroupState& g, std::size_t s, const std::vector<std::size_t>& lr,
                          const BodyClasses& classes) {
  const std::size_t r = 1 - s, nb = classes.rep.size(), nl = lr.size();
  if (nb == 0 || nl == 0) return;  // nothing paired: the closest pass's
  const auto slot_r = static_cast<std::size_t>(g.members[r]);
  struct Result {
    bool pass = false, complete = true;
    double u = 0;  // a lower bound of the binding's when not complete
    AdditiveParts parts{};
    std::string binding;
  };
  std::vector<Result> results(nb * nl);  // [class][option of r]
  // r with class b's bodies. A failed load check (the gearhead's and the screw's read only the
  // loads) stops it before the EMLA chain: r fails with every option of s in the class.
  const auto run = [&](Worker& w, std::size_t j, bool stop_on_load_failure) {
    const std::size_t b = j / nl, l = j % nl;
    const SingleActuatorEvaluation e =
        evaluateActuator(P_, slot_r, catalogueParts(cat_, decode(lr[l])), classes.pi[b], w.single,
                         stop_on_load_failure);
    Result& out = results[j];
    out.pass = e.evaluation.pass();
    out.complete = e.complete;
    out.u = e.binding_utilisation_percent;
    out.parts = additiveParts(e.evaluation);
    out.binding = e.binding;
  };
  // f(worker, j) for j in [0, n), in chunks dealt out on demand (the costs are uneven).
  const auto dealt = [&](std::size_t n, const auto& f) {
    std::atomic<std::size_t> next{0};
    constexpr std::size_t kChunk = 16;
    parallelFor(workers_.size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
      if (begin == end) return;
      for (std::size_t j0 = next.fetch_add(kChunk); j0 < n; j0 = next.fetch_add(kChunk))
        for (std::size_t j = j0; j < std::min(j0 + kChunk, n); ++j) {
          if (w.checks) checkCancelled(o_.check);
          if (stop_) throw Stopped{};
          f(w, j);
        }
    });
  };
  // An option of r whose load checks fail on the bound of the classes' range fails with every
  // class (loadCheckBound): its evaluations hold the bound's binding, stopped early.
  const OtherBodiesRange range = otherBodiesRange(P_, slot_r, classes.pi);
  std::vector<char> decided(nl, 0);
  dealt(nl, [&](Worker& w, std::size_t l) {
    const LoadCheckBound bound =
        loadCheckBound(P_, slot_r, catalogueParts(cat_, decode(lr[l])), range, w.single);
    if (bound.pass) return;
    decided[l] = 1;
    for (std::size_t b = 0; b < nb; ++b) {
      Result& x = results[b * nl + l];
      x.pass = x.complete = false;
      x.u = bound.binding_utilisation_percent;
      x.binding = bound.binding;
    }
  });
  dealt(nb * nl, [&](Worker& w, std::size_t j) {
    if (!decided[j % nl]) run(w, j, true);
  });
  // The lowest utilisation of r in each class: an evaluation stopped early holds a lower
  // bound, so it is completed when it comes lowest; when a complete one does, it is the lowest.
  std::vector<std::size_t> closest_l(nb);
  for (std::size_t b = 0; b < nb; ++b)
    while (true) {
      std::size_t lc = 0;
      for (std::size_t l = 1; l < nl; ++l)
        if (results[b * nl + l].u < results[b * nl + lc].u) lc = l;
      if (results[b * nl + lc].complete) {
        closest_l[b] = lc;
        break;
      }
      if (workers_[0].checks) checkCancelled(o_.check);
      run(workers_[0], b * nl + lc, false);
    }
  // Each (class, r option) counts once, by its binding (of the checks computed).
  Worker& w0 = workers_[0];
  for (const Result& x : results) {
    ++w0.evaluated;
    if (x.pass)
      ++w0.feasible;
    else
      ++w0.rejected[x.binding];
  }
  g.evaluated += nb * nl;
  const std::size_t no = o_.objectives.size();
  // A part's entry of each objective: the energy per shift is increasing in the mix energy's
  // sum, so compared by it (no worse only: its rounding could make a strict order a tie).
  const auto values = [&](const AdditiveParts& parts) {
    std::vector<double> v(no);
    for (std::size_t j = 0; j < no; ++j) v[j] = parts[partIndex(o_.objectives[j])];
    return v;
  };
  std::vector<char> strict(no);
  for (std::size_t j = 0; j < no; ++j) strict[j] = o_.objectives[j] != Objective::ShiftEnergy;
  Point p;
  p.opt.assign(2, 0);
  p.parts.assign(2, {});
  p.values.assign(no, 0);
  const auto set = [&](std::size_t l, const AdditiveParts& lp, std::size_t t) {
    p.opt[r] = lr[l];
    p.opt[s] = classes.opt[t];
    p.parts[r] = lp;
    p.parts[s] = classes.parts[t];
    // Sums in actuator order, as evaluate's.
    for (std::size_t j = 0; j < no; ++j) p.values[j] = additive(p.parts, o_.objectives[j], P_);
  };
  for (std::size_t b = 0; b < nb; ++b) {
    const std::vector<std::size_t>& ts = classes.members[b];  // indices into all[s]
    std::vector<std::size_t> feasible;
    for (std::size_t l = 0; l < nl; ++l)
      if (results[b * nl + l].pass) feasible.push_back(l);
    g.feasible += feasible.size() * ts.size();
    // The closest pair of the class: max(u_r, u_s) is lowest with each lowest, and of equal
    // ones the first in the order of the choices with the first of each.
    std::size_t tc = ts.front();
    for (const std::size_t t : ts)
      if (classes.u[t] < classes.u[tc]) tc = t;
    const double v = std::max(results[b * nl + closest_l[b]].u, classes.u[tc]);
    for (const std::size_t t : ts)  // the first at or below v
      if (classes.u[t] <= v) {
        tc = t;
        break;
      }
    // The first r option at or below v (one stopped early is completed to know).
    std::size_t lc = 0;
    for (;; ++lc) {
      Result& x = results[b * nl + lc];
      if (x.u > v) continue;
      if (x.complete) break;
      if (workers_[0].checks) checkCancelled(o_.check);
      run(workers_[0], b * nl + lc, false);
      if (x.u <= v) break;
    }
    set(lc, results[b * nl + lc].parts, tc);
    g.offerClosest(p, v);
    if (feasible.empty()) continue;
    // Ranked: every feasible pair (a sum each).
    for (const std::size_t l : feasible)
      for (const std::size_t t : ts) {
        set(l, results[b * nl + l].parts, t);
        insertRanked(g.ranked, p, o_.keep);
      }
    // Front: a pair whose r part (or s part) another of the class dominates with margin is
    // strictly dominated by that pair, which is feasible too (same class): only the product of
    // the two margin fronts can be on the group's front.
    std::vector<std::vector<double>> vr, vs;
    std::vector<double> max_r(no, 0), max_s(no, 0);
    for (const std::size_t l : feasible) {
      vr.push_back(values(results[b * nl + l].parts));
      for (std::size_t j = 0; j < no; ++j) max_r[j] = std::max(max_r[j], std::abs(vr.back()[j]));
    }
    for (const std::size_t t : ts) {
      vs.push_back(values(classes.parts[t]));
      for (std::size_t j = 0; j < no; ++j) max_s[j] = std::max(max_s[j], std::abs(vs.back()[j]));
    }
    const std::vector<std::size_t> fr = marginFront(vr, max_s, strict),
                                   fs = marginFront(vs, max_r, strict);
    for (const std::size_t i : fr)
      for (const std::size_t t : fs) {
        set(feasible[i], results[b * nl + feasible[i]].parts, ts[t]);
        insertFront(g.front, p);
      }
  }
}

}  // namespace hdmm::selection::detail
