#pragma once
// Multi-objective search of the whole machine's EMLA parts with NSGA-II (pagmo2), docs/method.md
// §8.7. The design variables of each actuator are its catalogue indices (motor, gearhead,
// screw: pagmo integer dimensions) and, as options, continuous ones: the gear ratio within the
// chosen gearhead's frame, the screw lead as a factor on the chosen screw's, and a torque scale
// on the chosen motor by the family laws of docs/catalogue-sample.md §2. Infeasible designs are
// put behind every feasible one by a penalty that orders them by their violation (pagmo's
// NSGA-II has no constraints). The same seed gives the same front, serial or on threads.
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hdmm/select/candidate.hpp"
#include "hdmm/select/objectives.hpp"
#include "hdmm/support/cancellation.hpp"

namespace hdmm::selection {

// ---- Parts off the catalogue (the rules of docs/method.md §8.7) ----

// The motor of `m` with its continuous torque scaled by k at the same winding, flange and drive
// (K_E, pole pairs and maximum speed kept): currents ~ k, R ~ k^-1.325, L ~ k^-1.032,
// J ~ k^1.562, mass and length ~ k^0.74, iron loss ~ k^0.8, viscous ~ k^0.6, price + 95 EUR/Nm
// of added torque. k = 1 gives `m` itself.
MotorEntry scaledMotor(const MotorEntry& m, double k);

// The ratios of the frame of catalogue gearhead `g` (the gearheads of its mass and length):
// {lowest, highest}.
std::pair<double, double> frameRatioRange(const Catalogue& catalogue, std::size_t g);

// A gearhead of the frame of catalogue gearhead `g` at `ratio` (within frameRatioRange): every
// number linear in the ratio between the frame's two neighbouring ratios. At the ratio of `g`
// it is `g` itself.
GearheadEntry gearheadAtRatio(const Catalogue& catalogue, std::size_t g, double ratio);

// The screw `s` ground to `lead_m`: efficiencies, ratings, masses, speed limit and price kept.
ScrewEntry screwWithLead(const ScrewEntry& s, double lead_m);

// ---- Designs ----

// One actuator of a design: its catalogue entries and its continuous values (the catalogue's
// when the search does not vary them).
struct ActuatorDesign {
  PartChoice choice;
  double gear_ratio = 0;   // of the gearhead used
  double lead_m = 0;       // of the screw used
  double motor_scale = 1;  // torque scale k on the catalogue motor
};

// The catalogue's values for `choice` (ratio and lead of the entries, k = 1).
std::vector<ActuatorDesign> catalogueDesign(const Catalogue& catalogue,
                                            const std::vector<PartChoice>& choice);

// The parts of a design, owned (one entry of each kind per actuator, built by the rules above).
struct DesignParts {
  std::vector<MotorEntry> motors;
  std::vector<GearheadEntry> gearheads;
  std::vector<ScrewEntry> screws;
  std::vector<EmlaParts> emlaParts() const;  // pointers into this object
};

DesignParts designParts(const Catalogue& catalogue, const std::vector<ActuatorDesign>& design);

// ---- The search ----

// The catalogue entries one actuator may take (indices); an empty list allows every entry.
struct AllowedParts {
  std::vector<std::size_t> motors, gearheads, screws;
};

struct ContinuousVariables {
  bool gear_ratio = false;  // within the chosen gearhead's frame
  bool screw_lead = false;  // lead = s x the chosen screw's, s in [lead_scale_min, lead_scale_max]
  double lead_scale_min = 0.5, lead_scale_max = 2.0;
  bool motor_scale = false;  // torque scale k in [motor_scale_min, motor_scale_max]
  double motor_scale_min = 0.5, motor_scale_max = 2.0;
};

struct Nsga2Options {
  std::vector<Objective> objectives = {Objective::Energy, Objective::Mass, Objective::Price,
                                       Objective::PeakDcPower};  // at least two, distinct
  std::vector<AllowedParts> allowed;  // one per actuator, or empty: every entry for each
  ContinuousVariables continuous;
  std::size_t population = 64;  // a multiple of 4, at least 8
  unsigned generations = 100;
  unsigned seed = 1;
  bool threads = true;  // evaluate each generation's new vectors on threads (same result)
  // pagmo::nsga2's operators: crossover probability and distribution index (SBX), mutation
  // probability and distribution index (polynomial); 0 mutation: 1 / dimensions.
  double crossover_probability = 0.95, crossover_eta = 10;
  double mutation_probability = 0, mutation_eta = 50;
  std::size_t cache_size = 4096;  // evaluated decision vectors remembered (FIFO), 0: none
  // The archive: the feasible non-dominated designs of every evaluation, not only of the final
  // population (whose crowding may drop front points), at most this many; 0: none.
  std::size_t archive_size = 2048;
  CancellationCheck cancel;  // called before the first and after each generation
};

struct Nsga2Design {
  std::vector<ActuatorDesign> actuators;
  std::shared_ptr<const DesignParts> parts;  // what evaluation.actuators[i].parts points to
  CandidateEvaluation evaluation;
  std::vector<double> objectives;  // of Nsga2Options::objectives, in their order
};

struct Nsga2Result {
  // The feasible non-dominated designs of the archive and the final population, by the first
  // objective.
  std::vector<Nsga2Design> front;
  // When no member is feasible: the one of the least violation (its binding check is what it
  // misses).
  std::optional<Nsga2Design> closest;
  std::size_t fitness_calls = 0;  // by pagmo
  // Candidate evaluations run: fitness calls not in the cache, the scale reference and the
  // front's final evaluation; the same serial or on threads.
  std::size_t evaluations = 0;
  std::size_t feasible_in_population = 0;
  // The fitness calls' own evaluations (cache misses), the feasible ones, and the infeasible
  // ones by their binding check ("lift: screw L10 life"): fitness_evaluations = feasible +
  // the sum of rejected. The same serial or on threads (batch_fitness).
  std::size_t fitness_evaluations = 0, feasible_evaluations = 0;
  std::map<std::string, std::size_t> rejected;
  std::size_t archive_refused = 0;  // non-dominated points not taken: the archive was full
  unsigned generations = 0;
};

// NSGA-II over `catalogue` for `problem` (both must outlive the call). Throws
// std::invalid_argument for bad options; what `options.cancel` throws passes through.
Nsga2Result runNsga2(const SelectionProblem& problem, const Catalogue& catalogue,
                     const Nsga2Options& options = {});

// The pagmo user-defined problem (UDP) of the search: decision vector = the continuous
// variables, then the integer ones (pagmo's order), of the actuators in turn; dimensions with
// one value only are left out. Fitness: the objectives mapped by the penalty of §8.7.
class Nsga2Problem {
 public:
  Nsga2Problem() = default;  // pagmo's requirement; unusable
  Nsga2Problem(const SelectionProblem& problem, const Catalogue& catalogue,
               const Nsga2Options& options);

  std::vector<double> fitness(const std::vector<double>& x) const;
  // fitness() of each vector in turn, the new ones evaluated on threads: the same values,
  // cache, archive and counts (pagmo's member_bfe calls it).
  std::vector<double> batch_fitness(const std::vector<double>& dvs) const;
  std::pair<std::vector<double>, std::vector<double>> get_bounds() const;
  std::size_t get_nobj() const;
  std::size_t get_nix() const;
  std::string get_name() const { return "hdmm EMLA selection"; }

  std::vector<ActuatorDesign> decode(const std::vector<double>& x) const;
  // The penalised fitness of an evaluation: feasible f/(|f| + s) in (-1, 1), infeasible 1 + V.
  std::vector<double> penalised(const CandidateEvaluation& c) const;
  std::size_t evaluations() const;
  const std::vector<double>& scales() const;
  // The archive (decision vector -> penalised fitness) and the counts of the evaluations so far.
  std::map<std::vector<double>, std::vector<double>> archive() const;
  void counts(Nsga2Result& r) const;

 private:
  struct State;
  State& state() const;
  std::shared_ptr<State> state_;  // shared by pagmo's copies (batch_fitness on threads)
};

}  // namespace hdmm::selection
