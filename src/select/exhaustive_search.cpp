// The exhaustive search (docs/method.md §8.6): the coupling groups, the plan, each group's search
// by its kind (joint, reduced by bodies, a fixed point) and the combination across groups. The
// steps are spread by job over option_screening.cpp, group_enumeration.cpp,
// body_class_reduction.cpp, body_class_fixed_point.cpp and closest_pass.cpp.
#include "hdmm/select/exhaustive_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "exhaustive_search_detail.hpp"

namespace hdmm::selection {

std::vector<std::vector<int>> bodyLoadDependencies(const SelectionProblem& P) {
  const std::size_t n = P.slots.size();
  std::vector<std::vector<int>> loads(n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const ActuatorSlot& s = P.slots[b];
      bool loads_a = false;
      for (const int body : {s.barrel_body, s.rod_body, s.host_body, s.moving_body})
        if (body >= 0 && P.regressor.Y[static_cast<std::size_t>(body)][a].rows() > 0)
          loads_a = true;
      if (loads_a) loads[a].push_back(static_cast<int>(b));
    }
  return loads;
}

std::vector<std::vector<int>> couplingGroups(const SelectionProblem& P) {
  const std::size_t n = P.slots.size();
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  const auto find = [&root](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  const auto loads = bodyLoadDependencies(P);
  for (std::size_t a = 0; a < n; ++a)
    for (const int b : loads[a]) {
      const std::size_t ra = find(a), rb = find(static_cast<std::size_t>(b));
      root[std::max(ra, rb)] = std::min(ra, rb);
    }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(n, -1);
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t r = find(a);
    if (group_of[r] < 0) {
      group_of[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(group_of[r])].push_back(static_cast<int>(a));
  }
  return groups;
}

namespace detail {

namespace {

// Calls f(pick) for every choice of one point per group from lists[g].
template <class F>
void product(const std::vector<const std::vector<Point>*>& lists, F f) {
  for (const auto* l : lists)
    if (l->empty()) return;
  std::vector<std::size_t> idx(lists.size(), 0);
  std::vector<const Point*> pick(lists.size());
  while (true) {
    for (std::size_t g = 0; g < lists.size(); ++g) pick[g] = &(*lists[g])[idx[g]];
    f(pick);
    std::size_t g = lists.size();
    while (g > 0) {
      --g;
      if (++idx[g] < lists[g]->size()) break;
      idx[g] = 0;
      if (g == 0) return;
    }
  }
}

}  // namespace

Search::Search(const SelectionProblem& P, const Catalogue& cat, const ExhaustiveOptions& o)
    : P_(P), cat_(cat), o_(o), n_(P.slots.size()) {
  G_ = cat.gearheads.size();
  S_ = cat.screws.size();
  per_actuator_ = static_cast<std::uint64_t>(cat.motors.size() * G_ * S_);
  peak_dc_ = std::find(o.objectives.begin(), o.objectives.end(), Objective::PeakDcPower) !=
             o.objectives.end();
}

ExhaustiveResult Search::run() {
  screen();
  std::vector<std::vector<int>> groups = couplingGroups(P_);
  if (peak_dc_ && groups.size() > 1) {  // the peak of a sum couples every actuator
    std::vector<int> all(n_);
    std::iota(all.begin(), all.end(), 0);
    groups = {all};
  }
  loads_ = bodyLoadDependencies(P_);
  group_points_.resize(groups.size());
  if (o_.plan == ExhaustiveOptions::Plan::Screen) {
    for (const auto& members : groups) R_.groups.push_back(groupStats(members));
    return std::move(R_);
  }
  const std::size_t threads = std::max<std::size_t>(o_.threads, 1);
  workers_.reserve(threads);
  for (std::size_t t = 0; t < threads; ++t) workers_.push_back({P_, {}, t == 0, 0, 0, 0, {}, {}});
  for (std::size_t g = 0; g < groups.size(); ++g) searchGroup(g, groups[g]);
  for (const Worker& w : workers_) {
    R_.evaluated += w.evaluated;
    R_.feasible += w.feasible;
    R_.passed_alone += w.passed_alone;
    for (const auto& [reason, count] : w.rejected) R_.rejected[reason] += count;
  }
  if (o_.plan == ExhaustiveOptions::Plan::None) {
    R_.feasible_designs = 1;
    for (const ExhaustiveResult::Group& g : R_.groups)
      R_.feasible_designs *= static_cast<double>(g.feasible);
    combineGroups(groups);
  }
  return std::move(R_);
}

ExhaustiveResult::Group Search::groupStats(const std::vector<int>& members) const {
  ExhaustiveResult::Group stats;
  stats.actuators = members;
  stats.options = 1;
  for (const int m : members)
    stats.options *= static_cast<double>(survivors_[static_cast<std::size_t>(m)].size());
  stats.paired = stats.options;  // an upper bound until the members are judged alone
  stats.joint = stats.options <= o_.joint_limit;
  return stats;
}

void Search::searchGroup(std::size_t index, const std::vector<int>& members) {
  R_.groups.push_back(groupStats(members));
  ExhaustiveResult::Group& stats = R_.groups.back();
  GroupState& g = group_points_[index];
  g.members = members;
  const std::size_t k = members.size();
  std::vector<std::vector<std::size_t>> lists(k);
  std::vector<std::vector<Candidate>> all(k);
  // Of a self-contained member, its options' additive objectives alone (in `options` order).
  std::vector<std::vector<AdditiveParts>> alone_parts(k);
  const int source = bodySource(members);
  BodyClasses classes;
  const std::optional<ContextRoles> roles = contextRoles(members);
  std::vector<Candidate> t_alone;
  for (std::size_t m = 0; m < k; ++m) {
    const auto a = static_cast<std::size_t>(members[m]);
    const std::vector<std::size_t>& options = survivors_[a];
    all[m].resize(options.size());
    for (std::size_t j = 0; j < options.size(); ++j)
      all[m][j] = {options[j], survivor_bound_[a][j], true};
    // A self-contained member's evaluation does not depend on the others: one that fails
    // alone fails in every combination, and its utilisation alone bounds the group's.
    if (k > 1 && selfContained(members[m])) {
      const std::vector<int> alone = {members[m]};
      alone_parts[m].resize(options.size());
      parallelFor(options.size(), [&](Worker& w, std::uint64_t begin, std::uint64_t end) {
        for (std::uint64_t j = begin; j < end; ++j) {
          const CandidateEvaluation c = evaluateOn(w, alone, {options[j]});
          alone_parts[m][j] = additiveParts(c.actuators.front());
          all[m][j].bound = c.binding_utilisation_percent;
          all[m][j].first = c.feasible();
          if (c.feasible())
            ++w.passed_alone;
          else
            ++w.rejected[c.binding];
        }
      });
      g.evaluated += options.size();
    }
    if (source == static_cast<int>(m))
      classes = bodyClasses(members[1 - m], members[m], all[m], alone_parts[m]);
    if (roles && roles->t == m) t_alone = all[m];  // in alone_parts' order
    for (const Candidate& c : all[m])
      if (c.first) lists[m].push_back(c.opt);
    for (const auto& [o, u] : screened_out_[a]) all[m].push_back({o, u, false});
    std::sort(all[m].begin(), all[m].end(),
              [](const Candidate& x, const Candidate& y) { return x.opt < y.opt; });
  }
  stats.paired = 1;
  for (const auto& l : lists) stats.paired *= static_cast<double>(l.size());
  stats.joint = stats.paired <= o_.joint_limit;
  if (source >= 0) {
    const auto s = static_cast<std::size_t>(source);
    stats.bodies = classes.rep.size();
    const double reduced =
        static_cast<double>(lists[1 - s].size()) * static_cast<double>(stats.bodies);
    stats.reduced = reduced <= o_.joint_limit;
    stats.joint = stats.joint || stats.reduced;
  }
  if (o_.plan == ExhaustiveOptions::Plan::None) {
    if (stats.reduced)
      reducedPairs(g, static_cast<std::size_t>(source), lists[1 - static_cast<std::size_t>(source)],
                   classes);
    else if (stats.joint)
      enumerateAll(g, lists);
    else if (roles)
      contextFixedPoint(g, stats, *roles, t_alone, alone_parts[roles->t], lists[roles->s],
                        lists[roles->r]);
    else
      fixedPoint(g, lists);
    if (stats.joint && g.front.empty()) closestPass(g, all);
    if (!stats.joint && roles && g.front.empty()) {
      // The fixed point evaluated only some of the pairs: the closest pass may take any.
      for (const std::size_t m : {roles->r, roles->s})
        for (Candidate& c : all[m]) c.first = false;
      closestPass(g, all);
    }
  }
  stats.evaluated = g.evaluated;
  stats.feasible = g.feasible;
  stats.iterations = g.iterations;
  stats.converged = g.converged;
  stats.closest_exact = g.closest_exact;
  R_.closest_exact = R_.closest_exact && g.closest_exact && stats.joint;
  stats.front = g.front.size();
}

// The whole machine from one point per group: the options in actuator order and the additive
// objectives summed in actuator order, as evaluateCandidate's.
Point Search::whole(const std::vector<std::vector<int>>& groups,
                    const std::vector<const Point*>& pick) {
  Point w;
  w.opt.assign(n_, 0);
  w.parts.assign(n_, {});
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t m = 0; m < groups[g].size(); ++m) {
      const auto a = static_cast<std::size_t>(groups[g][m]);
      w.opt[a] = pick[g]->opt[m];
      w.parts[a] = pick[g]->parts[m];
    }
  for (std::size_t j = 0; j < o_.objectives.size(); ++j) {
    const Objective o = o_.objectives[j];
    double v = 0;
    if (o == Objective::PeakDcPower)
      v = pick[0]->values[j];  // one group
    else
      v = additive(w.parts, o, P_);
    w.values.push_back(v);
  }
  return w;
}

Design Search::design(const Options& opt) {
  Design d;
  for (const std::size_t i : opt) d.choice.push_back(decode(i));
  d.evaluation = evaluateCandidate(P_, cat_, d.choice);
  d.objectives = objectiveValues(d.evaluation, o_.objectives);
  ++R_.final_evaluations;
  return d;
}

void Search::combineGroups(const std::vector<std::vector<int>>& groups) {
  std::vector<const std::vector<Point>*> fronts, ranked;
  for (const GroupState& g : group_points_) {
    fronts.push_back(&g.front);
    ranked.push_back(&g.ranked);
  }
  // A whole design whose group part is strictly dominated within its group is strictly
  // dominated, so the product of the groups' fronts holds every non-dominated design.
  std::vector<Point> front;
  product(fronts,
          [&](const std::vector<const Point*>& pick) { insertFront(front, whole(groups, pick)); });
  std::sort(front.begin(), front.end(),
            [](const Point& a, const Point& b) { return a.opt < b.opt; });
  std::vector<std::vector<double>> values;
  for (const Point& p : front) values.push_back(p.values);
  for (const std::size_t i : nonDominated(values)) R_.front.push_back(design(front[i].opt));
  std::sort(R_.front.begin(), R_.front.end(),
            [](const Design& a, const Design& b) { return a.objectives < b.objectives; });
  // The lexicographic order is that of sums, so a design among the best `keep` has each
  // group's part among that group's best `keep`.
  std::vector<Point> best;
  product(ranked, [&](const std::vector<const Point*>& pick) {
    insertRanked(best, whole(groups, pick), o_.keep);
  });
  for (const Point& p : best) R_.ranked.push_back(design(p.opt));
  // The binding utilisation of a whole design is the highest of its groups', lowest when each
  // group's is.
  std::vector<const Point*> closest;
  for (const GroupState& g : group_points_) {
    if (!g.has_closest) return;
    closest.push_back(&g.closest);
  }
  R_.has_closest = true;
  R_.closest = design(whole(groups, closest).opt);
}

}  // namespace detail

ExhaustiveResult exhaustiveSearch(const SelectionProblem& problem, const Catalogue& catalogue,
                                  const ExhaustiveOptions& options) {
  if (options.objectives.empty())
    throw std::invalid_argument("exhaustiveSearch: at least one objective expected");
  if (problem.slots.empty() || catalogue.motors.empty() || catalogue.gearheads.empty() ||
      catalogue.screws.empty())
    return {};
  return detail::Search(problem, catalogue, options).run();
}

}  // namespace hdmm::selection
