#pragma once
// The exact exhaustive search of a catalogue for the whole machine (docs/method.md, "Exhaustive
// search"): every actuator may take every motor x gearhead x screw of the catalogue, and the
// search returns the Pareto front of the feasible machine designs, the best designs by rank, the
// counts of the rejected ones by reason and the closest candidate when nothing is feasible.
//
// The search never keeps an evaluation it does not need: memory grows with the designs kept
// (the fronts, the ranked lists, one closest design per group), not with the designs evaluated.
//
// Steps, exact but for the fixed point of step 3:
//   1. Screening: the checks that do not depend on the loads (the fit on the mounts, the motor's
//      speed through ratio and lead, the gearhead's input speed, the screw's nut and critical
//      speed) depend on one actuator's option alone and on the motion, so an option that fails
//      one fails in every machine: it is pruned before any load is computed.
//   2. Coupling groups: actuator a's loads depend on the option of actuator b only when b's
//      barrel or rod (or, direct, the links carrying them) loads a (a non-empty regressor block
//      Y[body][a]; the telescope's parts, in the boom, load the lift and the tilt). The groups
//      are the connected components of that relation; an actuator's evaluation depends only on
//      the options of its group, so groups are searched apart.
//   3. Within a group: a member that no other actuator loads (the telescope) is evaluated alone
//      first, and only its options that pass are paired. In a group of two (lift and tilt) the
//      other member sees the self-contained one only through its bodies' inertial parameters,
//      which many options share (the body model does not read the ratio or the lead): it is
//      evaluated once per distinct body (evaluateActuator), its load checks before its chain,
//      and the pairs combined from the two parts. Otherwise the joint enumeration of the
//      product of the options when it is at most `joint_limit`; otherwise a fixed-point
//      iteration (not proven exact; see ExhaustiveResult::Group::converged and the tests against
//      the joint enumeration). In a group of three (lift, tilt, telescope: the telescope's parts
//      in the boom load the lift and the tilt) the fixed point is over the telescope's body
//      classes: given one, the lift and tilt are the reduced pair above, exact; the classes
//      solved are those that come on the front, the front's pairs probed with the classes of
//      the telescope's own front and best alone.
//   4. Across groups: energy, mass and price add up over actuators, so a group's combination
//      strictly dominated by another of the same group is strictly dominated in every machine and
//      is dropped; the front is the non-dominated set of the product of the groups' fronts. The
//      peak DC power (the peak of the summed DC power) does not add up: with it among the
//      objectives the whole machine is one group.
//   5. Closest: a design's binding utilisation is the highest of its groups', so the closest
//      design is made of each group's closest; a group with nothing feasible also evaluates the
//      combinations left out whose every option's lower bound (its screening utilisation, or its
//      utilisation alone) is below the closest found.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hdmm/select/candidate.hpp"
#include "hdmm/select/objectives.hpp"
#include "hdmm/support/cancellation.hpp"

namespace hdmm::selection {

struct ExhaustiveOptions {
  std::vector<Objective> objectives = {Objective::Energy, Objective::Mass, Objective::Price};
  std::size_t keep = 20;  // the ranked designs kept (the front is kept whole)
  // A group is enumerated jointly when the product of its options (after screening and the
  // members judged alone: Group::paired) is at most this; otherwise it is iterated to a fixed
  // point.
  double joint_limit = 1e6;
  std::size_t max_iterations = 20;  // of a fixed point
  // The fixed point over the telescope's body classes (step 3): its deviations probe the front's
  // and ranked pairs with every class, not only those of the telescope's own front and best
  // alone and those on the front (a stronger fixed point, for checking; on the reference problem
  // about twice the cost).
  bool probe_every_class = false;
  // At most this many evaluations in the closest pass of a group with nothing feasible (step 5);
  // beyond, the closest is the best found (ExhaustiveResult::closest_exact false).
  std::uint64_t closest_limit = 20000;
  bool screen = true;  // step 1; false evaluates every option
  // Step 3's reduction by bodies (a two-member group with a self-contained member): false
  // enumerates the pairs jointly instead (for comparison).
  bool reduce_by_bodies = true;
  // What a search would cost, before running it. Screen: steps 1 and 2 only, the screening
  // counts and the groups with their options, no evaluation. Alone: also the members that
  // nothing else loads judged alone (Group::paired then counts the combinations to evaluate).
  enum class Plan { None, Screen, Alone };
  Plan plan = Plan::None;
  // Threads evaluating at once (the joint enumeration, the members judged alone and the closest
  // pass, which shares the closest so far; the fixed point runs on the caller's). Each holds a copy
  // of the problem (its regressor: 8 x 10 x samples x bodies x actuators bytes, 24 MB on the
  // reference duty). evaluateCandidate must be safe to call concurrently.
  std::size_t threads = 1;
  CancellationCheck check;  // called before every evaluation on the caller's thread
};

// One machine design and its full evaluation.
struct Design {
  std::vector<PartChoice> choice;  // one per actuator
  CandidateEvaluation evaluation;  // binding, utilisation, per-actuator checks and margins
  std::vector<double> objectives;  // in the order of ExhaustiveOptions::objectives
};

struct ExhaustiveResult {
  // Feasible and non-dominated, sorted by their objectives (lexicographically); of designs with
  // equal objectives, the first in the order of the choices (actuator 0's motor, gearhead,
  // screw first) is kept, as nonDominated over that order.
  std::vector<Design> front;
  // The best feasible designs, at most `keep`, best first: by their objectives compared
  // lexicographically (the first objective, then the next on a tie), then by choice.
  std::vector<Design> ranked;
  // The design with the lowest binding utilisation of all (feasible or not; in a generic
  // fixed-point group, of those evaluated); when nothing is feasible, the closest and what it
  // misses (evaluation.binding). has_closest is false only when nothing was evaluated (an empty
  // catalogue, or a plan).
  bool has_closest = false;
  Design closest;
  bool closest_exact = true;  // false: a closest pass reached closest_limit, or a fixed point

  struct Group {
    std::vector<int> actuators;  // coupled through their bodies' loads
    double options = 0;          // the product of their options after screening
    // The product paired: a member that no other actuator loads is judged alone first, and only
    // its options that pass alone are paired with the others'.
    double paired = 0;
    bool joint = true;  // enumerated jointly (paired <= joint_limit); false: a fixed point
    // Reduced by bodies (step 3): the dependent member evaluated once per distinct body of the
    // self-contained one (`bodies` of them) instead of once per pair. In the fixed point of a
    // group of three, `bodies` counts the self-contained member's classes.
    bool reduced = false;
    std::size_t bodies = 0;
    // The context fixed point of a group of three (lift, tilt, telescope; step 3): `bodies`
    // counts the telescope's classes of equal bodies, `contexts` those solved in full.
    std::size_t contexts = 0;
    std::size_t iterations = 0;   // of the fixed point
    bool converged = true;        // the fixed point's contexts stopped changing
    bool closest_exact = true;    // the closest pass ended within closest_limit
    std::uint64_t evaluated = 0;  // of its combinations and of its members alone
    std::uint64_t feasible = 0;
    std::size_t front = 0;  // the group's combinations not strictly dominated within it
  };
  std::vector<Group> groups;

  std::vector<std::uint64_t> options;           // per actuator: motors x gearheads x screws
  std::vector<std::uint64_t> screened;          // per actuator: the options left by screening
  double designs = 0;                           // the product of the options: the whole space
  std::map<std::string, std::uint64_t> pruned;  // options screened out, by the failing check
  // Evaluations of a group's combination (its actuators only), of a self-contained member
  // alone, or, in a reduced group, of the other member with one body of the self-contained
  // one; and those that failed, by their binding check ("lift: screw L10 life"; of the checks
  // computed for one stopped at a failed load check): evaluated = feasible + passed_alone + the
  // sum of rejected. A fixed point may evaluate a combination more than once; each evaluation
  // counts.
  std::uint64_t evaluated = 0, feasible = 0, passed_alone = 0;
  // Feasible machine designs: the product of the groups' feasible combinations (a machine is
  // feasible when each group's part is); of those evaluated where a group is a fixed point,
  // counted per evaluation (one found by a deviation and again in a class solved later counts
  // twice).
  double feasible_designs = 0;
  std::map<std::string, std::uint64_t> rejected;
  std::uint64_t final_evaluations = 0;  // of the designs returned, in full
};

// The search of `catalogue` for `problem`. Throws std::invalid_argument on empty objectives.
ExhaustiveResult exhaustiveSearch(const SelectionProblem& problem, const Catalogue& catalogue,
                                  const ExhaustiveOptions& options = {});

// loads[a]: the actuators whose bodies (barrel or rod, or a direct actuator's host and moving
// body) load actuator a, from the regressor's non-empty blocks, a itself included when its own
// bodies load it.
std::vector<std::vector<int>> bodyLoadDependencies(const SelectionProblem& problem);

// The coupling groups of step 2, each in actuator order, ordered by their first actuator.
std::vector<std::vector<int>> couplingGroups(const SelectionProblem& problem);

// Step 1 for one option of one actuator: pass, or the name of the failing check of the highest
// utilisation ("lift: screw nut speed"); and the highest utilisation of the screened checks (a
// lower bound of the option's binding utilisation in every machine).
struct ScreenResult {
  bool pass = true;
  std::string reason;
  double utilisation_percent = 0;
};
ScreenResult screenOption(const SelectionProblem& problem, const Catalogue& catalogue, int actuator,
                          const PartChoice& choice);

}  // namespace hdmm::selection
