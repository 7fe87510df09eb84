// Step 3 in a group of three (docs/method.md §8.6): the fixed point over the body classes of the
// member that nothing else loads (the telescope), each class solved as the reduced pair of the
// other two (body_class_reduction.cpp).
#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "exhaustive_search_detail.hpp"

namespace hdmm::selection::detail {

// Step 3's fixed point over contexts, for a group of three whose member t nothing else loads
// (the telescope), whose member s only t loads besides itself (the tilt) and whose member r
// both load (the lift). r and s see t only through its bodies' parameters: t's options that
// pass alone fall into classes of equal parameters in r's and s's columns, and given one class
// c the pair (r, s) is the reduced pair of two (s judged alone with c's bodies, then r once per
// distinct body of s), exact; every option of t in c completes each pair with its own parts.
// Solving every class would be the joint enumeration; the fixed point solves a few: starting
// from the class of t's best option alone, the (r, s) pairs on the group's front are evaluated
// with the classes of t's own front (a deviation of t), and every class that comes on the front
// (or among the ranked) is solved in full, until no new one does. Not proven exact.
std::optional<Search::ContextRoles> Search::contextRoles(const std::vector<int>& members) const {
  if (!o_.reduce_by_bodies || peak_dc_ || members.size() != 3) return std::nullopt;
  std::vector<std::size_t> alone;
  for (std::size_t m = 0; m < 3; ++m)
    if (selfContained(members[m])) alone.push_back(m);
  if (alone.size() != 1) return std::nullopt;
  ContextRoles c;
  c.t = alone[0];
  const auto onlyFrom = [&](std::size_t m) {  // loaded by itself and t only
    for (const int b : loads_[static_cast<std::size_t>(members[m])])
      if (b != members[m] && b != members[c.t]) return false;
    return true;
  };
  const std::size_t x = (c.t + 1) % 3, y = (c.t + 2) % 3;
  if (onlyFrom(x) == onlyFrom(y)) return std::nullopt;
  c.s = onlyFrom(x) ? x : y;
  c.r = onlyFrom(x) ? y : x;
  return c;
}

void Search::contextFixedPoint(GroupState& g, ExhaustiveResult::Group& stats,
                               const ContextRoles& roles, const std::vector<Candidate>& t_options,
                               const std::vector<AdditiveParts>& t_parts,
                               const std::vector<std::size_t>& ls,
                               const std::vector<std::size_t>& lr) {
  const int act_t = g.members[roles.t], act_s = g.members[roles.s], act_r = g.members[roles.r];
  const auto slot_s = static_cast<std::size_t>(act_s), slot_r = static_cast<std::size_t>(act_r);
  // t's passing options in classes of equal parameters in r's and s's columns.
  std::vector<std::size_t> t_pass;
  for (std::size_t j = 0; j < t_options.size(); ++j)
    if (t_options[j].first) t_pass.push_back(j);
  if (t_pass.empty() || ls.empty() || lr.empty()) return;
  const ActuatorSlot& tslot = P_.slots[static_cast<std::size_t>(act_t)];
  std::map<std::vector<std::uint64_t>, std::size_t> index;
  std::vector<std::vector<std::size_t>> t_class;      // per class: indices into t_options
  std::vector<std::vector<InertialParameters>> t_pi;  // per class: t's bodies, the rest zero
  std::vector<std::size_t> class_of(t_options.size(), 0);
  for (const std::size_t j : t_pass) {
    std::vector<InertialParameters> pi(P_.regressor.bodies.size(), InertialParameters::Zero());
    setSlotParameters(P_, static_cast<std::size_t>(act_t),
                      catalogueParts(cat_, decode(t_options[j].opt)), pi);
    std::vector<std::uint64_t> key;
    for (const int a : {act_r, act_s}) {
      const auto column = static_cast<std::size_t>(P_.slots[static_cast<std::size_t>(a)].actuator);
      appendBodyBits(P_.regressor.columns[column], tslot, pi, key);
    }
    const auto [it, added] = index.try_emplace(std::move(key), t_class.size());
    if (added) {
      t_class.emplace_back();
      t_pi.push_back(std::move(pi));
    }
    t_class[it->second].push_back(j);
    class_of[j] = it->second;
  }
  stats.bodies = t_class.size();
  const auto aloneValues = [&](const AdditiveParts& parts) {
    Point p;
    p.parts = {parts};
    for (const Objective o : o_.objectives) p.values.push_back(additive(p.parts, o, P_));
    return p;
  };
  // The classes of t's own front (its options alone) and of its `keep` best alone.
  std::set<std::size_t> own_front;
  std::size_t best = t_pass.front();
  {
    std::vector<std::vector<double>> values;
    for (const std::size_t j : t_pass) values.push_back(aloneValues(t_parts[j]).values);
    for (const std::size_t i : nonDominated(values)) own_front.insert(class_of[t_pass[i]]);
    // Its `keep` best alone, lexicographically (the ranked designs' likely parts).
    std::vector<std::size_t> order(t_pass.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&values](std::size_t x, std::size_t y) { return values[x] < values[y]; });
    best = t_pass[order.front()];
    for (std::size_t i = 0; i < std::min(order.size(), o_.keep); ++i)
      own_front.insert(class_of[t_pass[order[i]]]);
  }
  // A triple from a pair (r, s) of class c and one of c's options of t.
  const auto triple = [&](std::size_t o_r, const AdditiveParts& p_r, std::size_t o_s,
                          const AdditiveParts& p_s, std::size_t j) {
    Point p;
    p.opt.assign(3, 0);
    p.parts.assign(3, {});
    p.opt[roles.r] = o_r;
    p.opt[roles.s] = o_s;
    p.opt[roles.t] = t_options[j].opt;
    p.parts[roles.r] = p_r;
    p.parts[roles.s] = p_s;
    p.parts[roles.t] = t_parts[j];
    for (const Objective o : o_.objectives) p.values.push_back(additive(p.parts, o, P_));
    return p;
  };
  std::set<std::size_t> solved;
  // Class c in full: s alone with c's bodies, the reduced pairs, each completed by c's options.
  const auto solve = [&](std::size_t c) {
    solved.insert(c);
    std::vector<Candidate> s_all(ls.size());
    std::vector<AdditiveParts> s_parts(ls.size());
    parallelFor(ls.size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
      for (std::uint64_t j = begin; j < end; ++j) {
        if (w.checks) checkCancelled(o_.check);
        if (stop_) throw Stopped{};
        const SingleActuatorEvaluation e = evaluateActuator(
            P_, slot_s, catalogueParts(cat_, decode(ls[j])), t_pi[c], w.single, false);
        const ActuatorEvaluation& x = e.evaluation;
        s_parts[j] = additiveParts(x);
        s_all[j] = {ls[j], e.binding_utilisation_percent, x.pass()};
        ++w.evaluated;
        if (x.pass())
          ++w.passed_alone;
        else
          ++w.rejected[e.binding];
      }
    });
    g.evaluated += ls.size();
    // The pair's members as reducedPairs reads them: r first, s second.
    GroupState pair;
    pair.members = {act_r, act_s};
    const BodyClasses classes = bodyClasses(act_r, act_s, s_all, s_parts, t_pi[c]);
    reducedPairs(pair, 1, lr, classes);
    g.evaluated += pair.evaluated;
    g.feasible += pair.feasible * t_class[c].size();
    for (const Point& q : pair.front)
      for (const std::size_t j : t_class[c])
        insertFront(g.front, triple(q.opt[0], q.parts[0], q.opt[1], q.parts[1], j));
    for (const Point& q : pair.ranked)
      for (const std::size_t j : t_class[c])
        insertRanked(g.ranked, triple(q.opt[0], q.parts[0], q.opt[1], q.parts[1], j), o_.keep);
    if (pair.has_closest) {
      std::size_t jc = t_class[c].front();
      for (const std::size_t j : t_class[c])
        if (t_options[j].bound < t_options[jc].bound) jc = j;
      g.offerClosest(triple(pair.closest.opt[0], pair.closest.parts[0], pair.closest.opt[1],
                            pair.closest.parts[1], jc),
                     std::max(pair.closest_u, t_options[jc].bound));
    }
  };
  // A pair (r, s) of the front with class c's bodies: s, then r given s's bodies too.
  std::set<std::tuple<std::size_t, std::size_t, std::size_t>> tried;
  const auto deviate = [&](Worker& w, std::size_t o_r, std::size_t o_s, std::size_t c,
                           GroupState& into) {
    const SingleActuatorEvaluation es =
        evaluateActuator(P_, slot_s, catalogueParts(cat_, decode(o_s)), t_pi[c], w.single, true);
    ++w.evaluated;
    ++into.evaluated;
    if (!es.evaluation.pass()) {
      ++w.rejected[es.binding];
      return;
    }
    std::vector<InertialParameters> pi = t_pi[c];
    setSlotParameters(P_, slot_s, es.evaluation, pi);
    const SingleActuatorEvaluation er =
        evaluateActuator(P_, slot_r, catalogueParts(cat_, decode(o_r)), pi, w.single, true);
    ++w.evaluated;
    ++into.evaluated;
    if (!er.evaluation.pass()) {
      ++w.rejected[er.binding];
      ++w.passed_alone;  // s passed: counted as a member judged with c's bodies
      return;
    }
    ++w.passed_alone;
    ++w.feasible;
    const ActuatorEvaluation &xr = er.evaluation, &xs = es.evaluation;
    const AdditiveParts pr = additiveParts(xr), ps = additiveParts(xs);
    into.feasible += t_class[c].size();
    for (const std::size_t j : t_class[c]) {
      const Point p = triple(o_r, pr, o_s, ps, j);
      insertFront(into.front, p);
      insertRanked(into.ranked, p, o_.keep);
    }
  };
  const auto classesOn = [&]() {
    std::set<std::size_t> on;
    const auto add = [&](const Point& p) {
      const auto it = std::lower_bound(t_options.begin(), t_options.end(), p.opt[roles.t],
                                       [](const Candidate& x, std::size_t o) { return x.opt < o; });
      if (it != t_options.end() && it->opt == p.opt[roles.t] && it->first)
        on.insert(class_of[static_cast<std::size_t>(it - t_options.begin())]);
    };
    for (const Point& p : g.front) add(p);
    for (const Point& p : g.ranked) add(p);
    return on;
  };
  g.converged = false;
  solve(class_of[best]);
  for (std::size_t it = 1; it <= o_.max_iterations; ++it) {
    g.iterations = it;
    // Deviations of t: the (r, s) pairs of the front and the ranked with the classes of t's own
    // front and of those on the front.
    std::set<std::size_t> probe = own_front;
    if (o_.probe_every_class)
      for (std::size_t c = 0; c < t_class.size(); ++c) probe.insert(c);
    for (const std::size_t c : classesOn()) probe.insert(c);
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> jobs;
    std::vector<const Point*> pairs;
    for (const Point& p : g.front) pairs.push_back(&p);
    for (const Point& p : g.ranked) pairs.push_back(&p);
    for (const Point* pp : pairs)
      for (const std::size_t c : probe)
        if (!solved.count(c) && tried.insert({pp->opt[roles.r], pp->opt[roles.s], c}).second)
          jobs.emplace_back(pp->opt[roles.r], pp->opt[roles.s], c);
    std::vector<GroupState> parts(workers_.size());
    for (GroupState& q : parts) q.members = g.members;
    parallelFor(jobs.size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
      GroupState& mine = parts[static_cast<std::size_t>(&w - workers_.data())];
      for (std::uint64_t j = begin; j < end; ++j) {
        if (w.checks) checkCancelled(o_.check);
        if (stop_) throw Stopped{};
        const auto [o_r, o_s, c] = jobs[j];
        deviate(w, o_r, o_s, c, mine);
      }
    });
    for (const GroupState& q : parts) g.merge(q, o_.keep);
    // Every class on the front or among the ranked solved in full; none new: a fixed point.
    std::vector<std::size_t> fresh;
    for (const std::size_t c : classesOn())
      if (!solved.count(c)) fresh.push_back(c);
    if (fresh.empty()) {
      g.converged = true;
      break;
    }
    for (const std::size_t c : fresh) solve(c);
  }
  stats.contexts = solved.size();
}

}  // namespace hdmm::selection::detail
