#include "hdmm/select/exhaustive_search.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "hdmm/select/actuator_evaluation.hpp"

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

namespace {

double finiteOrInf(double u) {
  return std::isfinite(u) ? u : std::numeric_limits<double>::infinity();
}

// One load-independent check of step 1: its name, utilisation and verdict.
struct ScreenCheck {
  const char* name = "";
  double utilisation = 0;
  bool pass = true;
};

// The motion's load-independent duty of one actuator: its rod speed and stroke, no force.
struct SpeedDuty {
  std::vector<double> zero, stroke;
  ScrewDuty duty;
  double peak_speed_m_s = 0;
};

SpeedDuty speedDuty(const SelectionProblem& P, int actuator) {
  const auto a = static_cast<std::size_t>(actuator);
  const std::vector<double>& v = P.regressor.base.speed_m_s[a];
  SpeedDuty d;
  d.zero.assign(v.size(), 0.0);
  d.stroke.resize(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    d.stroke[k] = P.stroke_m[a][k];
    d.peak_speed_m_s = std::max(d.peak_speed_m_s, std::abs(v[k]));
  }
  d.duty = ScrewDuty{d.zero, v, d.stroke, P.regressor.base.dt_s, 0};
  return d;
}

// Critical and nut speed of a screw: with no force the life, static load and buckling checks
// pass, and these two are the evaluation's own (checkScrew reads only speed and stroke for them).
std::array<ScreenCheck, 2> screwSpeedChecks(const SelectionProblem& P, int actuator,
                                            const ScrewEntry& screw, const SpeedDuty& d) {
  const ActuatorSlot& slot = P.slots[static_cast<std::size_t>(actuator)];
  ScrewMounting m = slot.mounting;
  // The nut's length at the origin, growing with the stroke from there (as evaluateCandidate).
  m.unsupported_length_at_zero_stroke_m =
      screw.nut_length_m - slot.stroke_origin_m * m.unsupported_length_per_stroke;
  const ScrewCheck c = checkScrew(screwLimits(screw), m, d.duty, P.required_life_h);
  std::array<ScreenCheck, 2> out;
  std::size_t i = 0;
  for (const PartLimit l : {PartLimit::ScrewCriticalSpeed, PartLimit::ScrewNutSpeed}) {
    const PartCheck& p = c.check(l);
    out[i++] = {partLimitName(l), finiteOrInf(p.utilisation_percent), p.pass};
  }
  return out;
}

ScreenCheck gearheadSpeedCheck(const GearheadEntry& g, const ScrewEntry& s, const SpeedDuty& d) {
  const GearheadCheck c = checkGearhead(gearheadLimits(g), screwLimits(s), d.duty);
  const PartCheck& p = c.check(PartLimit::GearheadInputSpeed);
  return {partLimitName(PartLimit::GearheadInputSpeed), finiteOrInf(p.utilisation_percent), p.pass};
}

// The fit and the motor's speed (the sizing's speed check: peak load speed against
// w_max / (motor speed per load speed)), which need the assembled EMLA. Also the EMLA's mass.
std::array<ScreenCheck, 2> assemblyChecks(const SelectionProblem& P, int actuator,
                                          const EmlaParts& parts, const SpeedDuty& d,
                                          double& mass_kg) {
  const ActuatorSlot& slot = P.slots[static_cast<std::size_t>(actuator)];
  const EmlaBodies bodies = slotBodies(slot, partsGeometry(parts));
  mass_kg = emlaMass_kg(parts, bodies);
  std::array<ScreenCheck, 2> out;
  const bool fits = bodies.rod_tube_length_m >= bodies.travel_m;
  out[0] = {"fit",
            slot.barrel_body >= 0 ? finiteOrInf(100 * bodies.min_pin_length_m /
                                                (slot.pin_length_at_zero_m + slot.stroke_origin_m))
                                  : 0.0,
            fits};
  if (!fits) {
    out[1] = {study::limitName(study::Limit::Speed), 0, true};  // not assembled: no bound
    return out;
  }
  const emla::EmlaParams e = assembleEmla(slot.base, parts, bodies, slot.body, P.assembly);
  study::LimitCheck speed;
  speed.required = d.peak_speed_m_s;
  speed.available = e.motor.max_speed_rad_s / e.motorPerLoad_rad_m();
  study::judge(speed);
  out[1] = {study::limitName(study::Limit::Speed), finiteOrInf(speed.utilisation_percent),
            speed.pass};
  return out;
}

ScreenResult combine(const std::string& actuator, std::initializer_list<const ScreenCheck*> cs) {
  ScreenResult r;
  double worst_failing = -1;
  for (const ScreenCheck* c : cs) {
    r.utilisation_percent = std::max(r.utilisation_percent, c->utilisation);
    if (!c->pass && c->utilisation > worst_failing) {
      worst_failing = c->utilisation;
      r.pass = false;
      r.reason = actuator + ": " + c->name;
    }
  }
  return r;
}

EmlaParts catalogueParts(const Catalogue& cat, const PartChoice& c) {
  return {&cat.motors.at(c.motor), &cat.gearheads.at(c.gearhead), &cat.screws.at(c.screw)};
}

}  // namespace

ScreenResult screenOption(const SelectionProblem& P, const Catalogue& cat, int actuator,
                          const PartChoice& choice) {
  const EmlaParts parts = catalogueParts(cat, choice);
  const SpeedDuty d = speedDuty(P, actuator);
  const auto screw = screwSpeedChecks(P, actuator, *parts.screw, d);
  const ScreenCheck gear = gearheadSpeedCheck(*parts.gearhead, *parts.screw, d);
  double mass = 0;
  const auto assembly = assemblyChecks(P, actuator, parts, d, mass);
  return combine(P.slots[static_cast<std::size_t>(actuator)].base.name,
                 {&assembly[0], &assembly[1], &gear, &screw[0], &screw[1]});
}

namespace {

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

bool pointLess(const Point& a, const Point& b) {
  if (a.values != b.values) return a.values < b.values;
  return a.opt < b.opt;
}

// The non-dominated set, keeping points of equal values (ties are resolved at the end).
void insertFront(std::vector<Point>& front, const Point& p) {
  for (const Point& q : front)
    if (q.opt == p.opt || dominates(q.values, p.values)) return;
  std::erase_if(front, [&p](const Point& q) { return dominates(p.values, q.values); });
  front.push_back(p);
}

// The `keep` best by pointLess, sorted.
void insertRanked(std::vector<Point>& ranked, const Point& p, std::size_t keep) {
  if (keep == 0) return;
  if (ranked.size() == keep && !pointLess(p, ranked.back())) return;
  for (const Point& q : ranked)
    if (q.opt == p.opt) return;
  ranked.insert(std::upper_bound(ranked.begin(), ranked.end(), p, pointLess), p);
  if (ranked.size() > keep) ranked.pop_back();
}

AdditiveParts additiveParts(const ActuatorEvaluation& e) {
  return {e.summary.energy_J, e.mass_kg, e.price_EUR, e.mix_energy_J};
}

// An objective that sums over the actuators, from their parts summed in actuator order as
// evaluateCandidate sums them (the energy per shift is affine in the mix energies' sum).
std::size_t partIndex(Objective o) {
  return o == Objective::Energy ? 0 : o == Objective::Mass ? 1 : o == Objective::Price ? 2 : 3;
}

double additive(const std::vector<AdditiveParts>& parts, Objective o, const SelectionProblem& P) {
  const std::size_t i = partIndex(o);
  double v = 0;
  for (const AdditiveParts& part : parts) v += part[i];
  return o == Objective::ShiftEnergy ? study::shiftEnergy_J(P.battery, v) : v;
}

class Search {
 public:
  Search(const SelectionProblem& P, const Catalogue& cat, const ExhaustiveOptions& o)
      : P_(P), cat_(cat), o_(o), n_(P.slots.size()) {
    G_ = cat.gearheads.size();
    S_ = cat.screws.size();
    per_actuator_ = static_cast<std::uint64_t>(cat.motors.size() * G_ * S_);
    peak_dc_ = std::find(o.objectives.begin(), o.objectives.end(), Objective::PeakDcPower) !=
               o.objectives.end();
  }

  ExhaustiveResult run() {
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

 private:
  PartChoice decode(std::size_t i) const { return {i / (G_ * S_), (i / S_) % G_, i % S_}; }

  // Step 1, with the per-screw and per-(gearhead, screw) checks computed once.
  void screen() {
    R_.options.assign(n_, per_actuator_);
    R_.screened.assign(n_, 0);
    R_.designs = std::pow(static_cast<double>(per_actuator_), static_cast<double>(n_));
    survivors_.assign(n_, {});
    survivor_bound_.assign(n_, {});
    screened_out_.assign(n_, {});
    lightest_.assign(n_, 0);
    for (std::size_t a = 0; a < n_; ++a) {
      const int act = static_cast<int>(a);
      const std::string& name = P_.slots[a].base.name;
      const SpeedDuty d = speedDuty(P_, act);
      std::vector<std::array<ScreenCheck, 2>> screw(S_);
      for (std::size_t s = 0; s < S_; ++s) screw[s] = screwSpeedChecks(P_, act, cat_.screws[s], d);
      std::vector<ScreenCheck> gear(G_ * S_);
      for (std::size_t g = 0; g < G_; ++g)
        for (std::size_t s = 0; s < S_; ++s)
          gear[g * S_ + s] = gearheadSpeedCheck(cat_.gearheads[g], cat_.screws[s], d);
      double lightest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < per_actuator_; ++i) {
        const PartChoice c = decode(i);
        double mass = 0;
        const auto assembly = assemblyChecks(P_, act, catalogueParts(cat_, c), d, mass);
        const std::size_t gs = c.gearhead * S_ + c.screw;
        const ScreenResult r = combine(
            name, {&assembly[0], &assembly[1], &gear[gs], &screw[c.screw][0], &screw[c.screw][1]});
        if (!o_.screen || r.pass) {
          survivors_[a].push_back(i);
          survivor_bound_[a].push_back(r.utilisation_percent);
          if (mass < lightest) {
            lightest = mass;
            lightest_[a] = i;
          }
        } else {
          screened_out_[a].push_back({i, r.utilisation_percent});
          ++R_.pruned[r.reason];
        }
      }
      // An actuator whose every option fails keeps them all, so that the closest is named.
      if (survivors_[a].empty()) {
        for (const auto& [i, u] : screened_out_[a]) {
          survivors_[a].push_back(i);
          survivor_bound_[a].push_back(u);
        }
        lightest_[a] = survivors_[a].front();
        for (auto& [reason, count] : R_.pruned)
          if (reason.starts_with(name + ": ")) count = 0;
        std::erase_if(R_.pruned, [](const auto& kv) { return kv.second == 0; });
        screened_out_[a].clear();
      }
      R_.screened[a] = survivors_[a].size();
    }
  }

  struct GroupState {
    std::vector<int> members;
    std::vector<Point> front, ranked;
    bool has_closest = false;
    Point closest;
    double closest_u = std::numeric_limits<double>::infinity();
    std::uint64_t evaluated = 0, feasible = 0;
    std::size_t iterations = 0;
    bool converged = true, closest_exact = true;

    // The lowest binding utilisation, the first choice of equal ones.
    void offerClosest(const Point& p, double u) {
      if (!has_closest || u < closest_u || (u == closest_u && p.opt < closest.opt)) {
        has_closest = true;
        closest_u = u;
        closest = p;
      }
    }
    void merge(const GroupState& o, std::size_t keep) {
      for (const Point& p : o.front) insertFront(front, p);
      for (const Point& p : o.ranked) insertRanked(ranked, p, keep);
      if (o.has_closest) offerClosest(o.closest, o.closest_u);
      evaluated += o.evaluated;
      feasible += o.feasible;
    }
  };

  // One thread's evaluations: its own restricted problem and counts.
  struct Worker {
    SelectionProblem sub;
    std::vector<int> members;
    bool checks = false;  // calls the cancellation check (the caller's thread only)
    std::uint64_t evaluated = 0, feasible = 0, passed_alone = 0;
    std::map<std::string, std::uint64_t> rejected;
    ActuatorWorkspace single;  // evaluateActuator's buffers
  };
  struct Stopped {};  // another thread failed or was cancelled

  CandidateEvaluation evaluateOn(Worker& w, const std::vector<int>& members, const Options& opt) {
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

  void evaluate(Worker& w, GroupState& g, const Options& opt) {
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

  // f(worker, begin, end) on `threads` contiguous parts of [0, n), one per worker; the first
  // failure (the cancellation's included) stops the others and is rethrown.
  template <class F>
  void parallelFor(std::uint64_t n, F f) {
    const std::size_t t = std::min<std::uint64_t>(workers_.size(), std::max<std::uint64_t>(n, 1));
    if (t <= 1) {
      f(workers_[0], std::uint64_t{0}, n);
      return;
    }
    std::vector<std::exception_ptr> errors(t);
    std::vector<std::thread> threads;
    const auto part = [&](std::size_t i) {
      try {
        f(workers_[i], n * i / t, n * (i + 1) / t);
      } catch (const Stopped&) {
      } catch (...) {
        errors[i] = std::current_exception();
        stop_ = true;
      }
    };
    try {
      for (std::size_t i = 1; i < t; ++i) threads.emplace_back(part, i);
    } catch (...) {  // no thread to spare: stop and join those started before unwinding
      stop_ = true;
      for (std::thread& th : threads) th.join();
      throw;
    }
    part(0);
    for (std::thread& th : threads) th.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
  }

  // The product of lists[m] over the members in lexicographic order (the last member fastest),
  // on every worker; the partial results merged into g.
  void enumerateAll(GroupState& g, const std::vector<std::vector<std::size_t>>& lists) {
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

  void fixedPoint(GroupState& g, const std::vector<std::vector<std::size_t>>& lists) {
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

  ExhaustiveResult::Group groupStats(const std::vector<int>& members) const {
    ExhaustiveResult::Group stats;
    stats.actuators = members;
    stats.options = 1;
    for (const int m : members)
      stats.options *= static_cast<double>(survivors_[static_cast<std::size_t>(m)].size());
    stats.paired = stats.options;  // an upper bound until the members are judged alone
    stats.joint = stats.options <= o_.joint_limit;
    return stats;
  }

  // No other actuator's bodies load actuator a.
  bool selfContained(int a) const {
    for (const int b : loads_[static_cast<std::size_t>(a)])
      if (b != a) return false;
    return true;
  }

  // An option with a lower bound of its binding utilisation in any combination; `first`: among
  // the options of the first pass.
  struct Candidate {
    std::size_t opt = 0;
    double bound = 0;
    bool first = false;
  };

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
  int bodySource(const std::vector<int>& members) const {
    if (!o_.reduce_by_bodies || peak_dc_ || members.size() != 2) return -1;
    const bool s0 = selfContained(members[0]), s1 = selfContained(members[1]);
    if (s0 == s1) return -1;
    return s0 ? 0 : 1;
  }

  struct BodyClasses {
    std::vector<std::size_t> rep;                   // an option of s per class (its first)
    std::vector<std::vector<std::size_t>> members;  // per class: indices into `all[s]` that passed
    std::vector<std::vector<InertialParameters>> pi;  // per class: s's bodies, the rest zero
    std::vector<AdditiveParts> parts;                 // per index of all[s]: its objectives alone
    std::vector<double> u;                            // per index of all[s]: its utilisation alone
    std::vector<std::size_t> opt;                     // per index of all[s]: the option
  };

  // The options of s that passed alone, in classes of equal parameters in r's columns.
  // `base`: the parameters of the other bodies (empty: zero), those of s's written over.
  BodyClasses bodyClasses(int r, int s, const std::vector<Candidate>& options,
                          const std::vector<AdditiveParts>& parts,
                          const std::vector<InertialParameters>& base = {}) const {
    BodyClasses out;
    const ActuatorSlot& slot = P_.slots[static_cast<std::size_t>(s)];
    const BodyRegressor::Columns& cols =
        P_.regressor
            .columns[static_cast<std::size_t>(P_.slots[static_cast<std::size_t>(r)].actuator)];
    std::map<std::vector<std::uint64_t>, std::size_t> index;
    std::vector<InertialParameters> pi =
        base.empty() ? std::vector<InertialParameters>(P_.regressor.bodies.size(),
                                                       InertialParameters::Zero())
                     : base;
    for (std::size_t j = 0; j < options.size(); ++j) {
      out.parts.push_back(j < parts.size() ? parts[j] : AdditiveParts{});
      out.u.push_back(options[j].bound);
      out.opt.push_back(options[j].opt);
      if (!options[j].first) continue;
      setSlotParameters(P_, static_cast<std::size_t>(s),
                        catalogueParts(cat_, decode(options[j].opt)), pi);
      std::vector<std::uint64_t> key;  // bit patterns: -0.0 and 0.0 apart, as the products are
      for (const auto& [body, param] : cols.source)
        if (body == slot.barrel_body || body == slot.rod_body || body == slot.host_body ||
            body == slot.moving_body) {
          std::uint64_t bits = 0;
          const double v = pi[static_cast<std::size_t>(body)](param);
          std::memcpy(&bits, &v, sizeof bits);
          key.push_back(bits);
        }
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

  // f is dominated with margin by q: q no worse in every objective and better in one by more
  // than the rounding of adding any other part of at most `other` (in magnitude) to both, so that
  // every sum with f is strictly dominated by the same sum with q: with x < y exact and
  // y - x > ulp(max(|x|, |y|)) (at most 2^-52 (max(|f|, |q|) + other)), fl(x) < fl(y); rounding
  // is monotone, so x <= y gives fl(x) <= fl(y). (An energy may be negative: hence |q|.)
  static bool dominatesWithMargin(const std::vector<double>& q, const std::vector<double>& f,
                                  const std::vector<double>& other,
                                  const std::vector<char>& strict) {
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
  static std::vector<std::size_t> marginFront(const std::vector<std::vector<double>>& values,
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

  // The pairs of a reduced group: r (the other member) evaluated with each class's bodies, then
  // every pair of a class combined from r's evaluation and s's alone. Only pairs of s options
  // that passed alone (the rest are the closest pass's).
  void reducedPairs(GroupState& g, std::size_t s, const std::vector<std::size_t>& lr,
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
  struct ContextRoles {
    std::size_t t = 0, s = 0, r = 0;  // indices into the members
  };
  std::optional<ContextRoles> contextRoles(const std::vector<int>& members) const {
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

  void contextFixedPoint(GroupState& g, ExhaustiveResult::Group& stats, const ContextRoles& roles,
                         const std::vector<Candidate>& t_options,
                         const std::vector<AdditiveParts>& t_parts,
                         const std::vector<std::size_t>& ls, const std::vector<std::size_t>& lr) {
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
      for (const int a : {act_r, act_s})
        for (const auto& [body, param] :
             P_.regressor
                 .columns[static_cast<std::size_t>(P_.slots[static_cast<std::size_t>(a)].actuator)]
                 .source)
          if (body == tslot.barrel_body || body == tslot.rod_body || body == tslot.host_body ||
              body == tslot.moving_body) {
            std::uint64_t bits = 0;
            const double v = pi[static_cast<std::size_t>(body)](param);
            std::memcpy(&bits, &v, sizeof bits);
            key.push_back(bits);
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
          s_parts[j] = {x.summary.energy_J, x.mass_kg, x.price_EUR, x.mix_energy_J};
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
      const AdditiveParts pr{xr.summary.energy_J, xr.mass_kg, xr.price_EUR, xr.mix_energy_J},
          ps{xs.summary.energy_J, xs.mass_kg, xs.price_EUR, xs.mix_energy_J};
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
        const auto it =
            std::lower_bound(t_options.begin(), t_options.end(), p.opt[roles.t],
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

  void searchGroup(std::size_t index, const std::vector<int>& members) {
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
        reducedPairs(g, static_cast<std::size_t>(source),
                     lists[1 - static_cast<std::size_t>(source)], classes);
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

  // Nothing feasible in a group: only combinations whose every option's bound is below the
  // closest found can be closer; evaluate those the first pass left out. Each list in ascending
  // bound, the members with bounds (judged alone, or screened out) outermost, so that the
  // closest tightens early and the rest is skipped unevaluated.
  // A member that others load: each option's bound raised to the highest utilisation of its
  // load checks on the range of every option of the others (loadCheckBound over the sum of the
  // per-member ranges, which holds every machine's term; the margins add up too), a lower bound
  // of its binding utilisation in every combination.
  void loadBounds(const std::vector<int>& members, std::vector<std::vector<Candidate>>& all) {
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
          std::vector<InertialParameters> pi(P_.regressor.bodies.size(),
                                             InertialParameters::Zero());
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
  bool loadsAtOrAbove(Worker& w, const std::vector<int>& members, const Options& opt, double u) {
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

  void closestPass(GroupState& g, std::vector<std::vector<Candidate>> all) {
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

  // The whole machine from one point per group: the options in actuator order and the additive
  // objectives summed in actuator order, as evaluateCandidate's.
  Point whole(const std::vector<std::vector<int>>& groups, const std::vector<const Point*>& pick) {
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

  Design design(const Options& opt) {
    Design d;
    for (const std::size_t i : opt) d.choice.push_back(decode(i));
    d.evaluation = evaluateCandidate(P_, cat_, d.choice);
    d.objectives = objectiveValues(d.evaluation, o_.objectives);
    ++R_.final_evaluations;
    return d;
  }

  void combineGroups(const std::vector<std::vector<int>>& groups) {
    std::vector<const std::vector<Point>*> fronts, ranked;
    for (const GroupState& g : group_points_) {
      fronts.push_back(&g.front);
      ranked.push_back(&g.ranked);
    }
    // A whole design whose group part is strictly dominated within its group is strictly
    // dominated, so the product of the groups' fronts holds every non-dominated design.
    std::vector<Point> front;
    product(fronts, [&](const std::vector<const Point*>& pick) {
      insertFront(front, whole(groups, pick));
    });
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

  const SelectionProblem& P_;
  const Catalogue& cat_;
  const ExhaustiveOptions& o_;
  std::size_t n_ = 0, G_ = 0, S_ = 0;
  std::uint64_t per_actuator_ = 0;
  bool peak_dc_ = false;
  std::vector<std::vector<std::size_t>> survivors_;  // option indices, ascending
  std::vector<std::vector<double>> survivor_bound_;  // their screening utilisation
  std::vector<std::vector<std::pair<std::size_t, double>>> screened_out_;  // with their bound
  std::vector<std::size_t> lightest_;
  std::vector<std::vector<int>> loads_;
  // Each evaluates on the problem restricted to a group's slots: a group is closed under
  // "loads", so its actuators' evaluations are those of the whole machine.
  std::vector<Worker> workers_;
  std::atomic<bool> stop_{false};
  std::vector<GroupState> group_points_;
  ExhaustiveResult R_;
};

}  // namespace

ExhaustiveResult exhaustiveSearch(const SelectionProblem& problem, const Catalogue& catalogue,
                                  const ExhaustiveOptions& options) {
  if (options.objectives.empty())
    throw std::invalid_argument("exhaustiveSearch: at least one objective expected");
  if (problem.slots.empty() || catalogue.motors.empty() || catalogue.gearheads.empty() ||
      catalogue.screws.empty())
    return {};
  return Search(problem, catalogue, options).run();
}

}  // namespace hdmm::selection
