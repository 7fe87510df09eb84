#pragma once
// The exhaustive search's state and steps (docs/method.md §8.6), internal to src/select: the
// class Search, its member functions defined by job in exhaustive_search.cpp, option_screening.cpp,
// group_enumeration.cpp, body_class_reduction.cpp, body_class_fixed_point.cpp and closest_pass.cpp.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "hdmm/select/actuator_evaluation.hpp"
#include "hdmm/select/exhaustive_search.hpp"
#include "pareto_points.hpp"

namespace hdmm::selection::detail {

inline double finiteOrInf(double u) {
  return std::isfinite(u) ? u : std::numeric_limits<double>::infinity();
}

inline EmlaParts catalogueParts(const Catalogue& cat, const PartChoice& c) {
  return {&cat.motors.at(c.motor), &cat.gearheads.at(c.gearhead), &cat.screws.at(c.screw)};
}

// Appends to `key` the bit patterns of the parameters in `pi` of `slot`'s bodies among the
// columns `cols` (-0.0 and 0.0 apart, as the products are): options with equal keys give the
// actuator of `cols` the same loads.
inline void appendBodyBits(const BodyRegressor::Columns& cols, const ActuatorSlot& slot,
                           const std::vector<InertialParameters>& pi,
                           std::vector<std::uint64_t>& key) {
  for (const auto& [body, param] : cols.source)
    if (body == slot.barrel_body || body == slot.rod_body || body == slot.host_body ||
        body == slot.moving_body) {
      std::uint64_t bits = 0;
      const double v = pi[static_cast<std::size_t>(body)](param);
      std::memcpy(&bits, &v, sizeof bits);
      key.push_back(bits);
    }
}

class Search {
 public:
  Search(const SelectionProblem& P, const Catalogue& cat, const ExhaustiveOptions& o);
  ExhaustiveResult run();

 private:
  PartChoice decode(std::size_t i) const { return {i / (G_ * S_), (i / S_) % G_, i % S_}; }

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

  struct BodyClasses {
    std::vector<std::size_t> rep;                   // an option of s per class (its first)
    std::vector<std::vector<std::size_t>> members;  // per class: indices into `all[s]` that passed
    std::vector<std::vector<InertialParameters>> pi;  // per class: s's bodies, the rest zero
    std::vector<AdditiveParts> parts;                 // per index of all[s]: its objectives alone
    std::vector<double> u;                            // per index of all[s]: its utilisation alone
    std::vector<std::size_t> opt;                     // per index of all[s]: the option
  };

  // The roles in a group of three (body_class_fixed_point.cpp).
  struct ContextRoles {
    std::size_t t = 0, s = 0, r = 0;  // indices into the members
  };

  // exhaustive_search.cpp: the plan of a group and its search by kind, and the combination across
  // groups.
  ExhaustiveResult::Group groupStats(const std::vector<int>& members) const;
  void searchGroup(std::size_t index, const std::vector<int>& members);
  Point whole(const std::vector<std::vector<int>>& groups, const std::vector<const Point*>& pick);
  Design design(const Options& opt);
  void combineGroups(const std::vector<std::vector<int>>& groups);

  // option_screening.cpp: step 1.
  void screen();

  // group_enumeration.cpp: evaluations, the joint enumeration and the generic fixed point.
  CandidateEvaluation evaluateOn(Worker& w, const std::vector<int>& members, const Options& opt);
  void evaluate(Worker& w, GroupState& g, const Options& opt);
  void enumerateAll(GroupState& g, const std::vector<std::vector<std::size_t>>& lists);
  void fixedPoint(GroupState& g, const std::vector<std::vector<std::size_t>>& lists);

  // body_class_reduction.cpp: the group of two reduced by the self-contained member's bodies.
  int bodySource(const std::vector<int>& members) const;
  BodyClasses bodyClasses(int r, int s, const std::vector<Candidate>& options,
                          const std::vector<AdditiveParts>& parts,
                          const std::vector<InertialParameters>& base = {}) const;
  void reducedPairs(GroupState& g, std::size_t s, const std::vector<std::size_t>& lr,
                    const BodyClasses& classes);

  // body_class_fixed_point.cpp: the fixed point over the body classes in a group of three.
  std::optional<ContextRoles> contextRoles(const std::vector<int>& members) const;
  void contextFixedPoint(GroupState& g, ExhaustiveResult::Group& stats, const ContextRoles& roles,
                         const std::vector<Candidate>& t_options,
                         const std::vector<AdditiveParts>& t_parts,
                         const std::vector<std::size_t>& ls, const std::vector<std::size_t>& lr);

  // closest_pass.cpp: step 5.
  void loadBounds(const std::vector<int>& members, std::vector<std::vector<Candidate>>& all);
  bool loadsAtOrAbove(Worker& w, const std::vector<int>& members, const Options& opt, double u);
  void closestPass(GroupState& g, std::vector<std::vector<Candidate>> all);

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

}  // namespace hdmm::selection::detail
