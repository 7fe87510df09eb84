#pragma once
// One actuator of a machine design evaluated on its own: the same steps as evaluateCandidate for
// that actuator (its bodies from its parts, its loads from the regressor with every body's
// inertial parameters, the EMLA chain, the sizing and the part checks), without the others'
// chains. An actuator's evaluation in evaluateCandidate depends on the other actuators only
// through their bodies' inertial parameters in its loads, so given those parameters this is
// that evaluation, to the bit (tests/select/test_actuator_evaluation.cpp checks it).
// Not the peak DC power, which sums over every actuator.
#include <string>
#include <vector>

#include "hdmm/select/candidate.hpp"

namespace hdmm::selection {

// A thread's buffers: a copy of the problem's loads whose one actuator's series are rewritten.
struct ActuatorWorkspace {
  std::uint64_t problem = 0;  // SelectionProblem::id of `loads`
  study::AffineLoads loads;
  std::vector<InertialParameters> pi;
  std::vector<double> force_N;
};

struct SingleActuatorEvaluation {
  ActuatorEvaluation evaluation;
  // The highest utilisation of its checks, named as evaluateCandidate names the binding.
  std::string binding;
  double binding_utilisation_percent = 0;
  // False: a load check failed and the EMLA chain was not run (`stop_on_load_failure`); the
  // summary and sizing are then empty, the evaluation fails, and the binding is of the checks
  // that were computed: a lower bound of the full evaluation's.
  bool complete = true;
};

// Slot `slot` of `problem` with `parts`; `pi[i]` the inertial parameters of regressor body i
// (those of the slot's own bodies, a linear actuator's barrel and rod or a direct one's host and
// moving body, are replaced by its parts'). The fit and the checks
// that read only the loads (the gearhead's and the screw's) come first; with
// `stop_on_load_failure`, one of them failing ends the evaluation there (it cannot pass).
SingleActuatorEvaluation evaluateActuator(const SelectionProblem& problem, std::size_t slot,
                                          const EmlaParts& parts,
                                          const std::vector<InertialParameters>& pi,
                                          ActuatorWorkspace& workspace,
                                          bool stop_on_load_failure = false);

// A bound of one actuator's load checks over several machines at once (docs/method.md §8.6).
// Its force is F_k = f0_k + Y_k p + m f1_k, where the entries of p from the other actuators'
// bodies differ between the machines: per sample, their term spans [lo_k, hi_k] over the given
// parameter sets. The force nearest zero in that range, with its sign (zero when the range holds
// zero), and moved towards zero by 1e-10 of the sum of the terms' magnitudes (far beyond the
// rounding of any order of summation), is at most every machine's |F_k| at the same sign. The
// gearhead's and the screw's checks are monotone in |F_k| at a fixed sign (peak and cubic means
// of |F| or |T|, the torque's branch set by the sign of F v, compression by the sign of F), so a
// check that fails on this force fails in every one of the machines, and its utilisation is a
// lower bound of theirs.
struct OtherBodiesRange {
  std::vector<double> lo_N, hi_N, magnitude_N;  // per sample
};
// The range over `sets` (each sized to the regressor's bodies; the slot's own entries unused).
OtherBodiesRange otherBodiesRange(const SelectionProblem& problem, std::size_t slot,
                                  const std::vector<std::vector<InertialParameters>>& sets);

struct LoadCheckBound {
  GearheadCheck gearhead;
  ScrewCheck screw;
  bool pass = true;     // false: fails in every machine of the range
  std::string binding;  // the highest of these checks, named as evaluateActuator's
  double binding_utilisation_percent = 0;
};
LoadCheckBound loadCheckBound(const SelectionProblem& problem, std::size_t slot,
                              const EmlaParts& parts, const OtherBodiesRange& range,
                              ActuatorWorkspace& workspace);

// The inertial parameters of slot `slot`'s bodies with `parts` written into pi (sized to the
// regressor's bodies): setSlotParameters of candidate.hpp.
void setSlotParameters(const SelectionProblem& problem, std::size_t slot, const EmlaParts& parts,
                       std::vector<InertialParameters>& pi);

// The steps of one actuator's evaluation, shared by evaluateCandidate and evaluateActuator so
// that the two give the same numbers by construction.
//   partsOnSlot: the parts' bodies, their fit, the EMLA assembled, its mass and price;
//   checkLoads:  the gearhead's and the screw's checks on the force f0 + m f1 of `loads`
//                (force_buffer: the force series, reused);
//   runChain:    the EMLA chain at the problem's payload (summary, sizing) and at the payload
//                mix's (mix_energy_J); dc_power_sum_W, when not null, gets its DC power added.
ActuatorEvaluation partsOnSlot(const SelectionProblem& problem, std::size_t slot,
                               const EmlaParts& parts);
// The slot's bodies of `e` into pi.
void setSlotParameters(const SelectionProblem& problem, std::size_t slot,
                       const ActuatorEvaluation& e, std::vector<InertialParameters>& pi);
void checkLoads(const SelectionProblem& problem, std::size_t slot, const study::AffineLoads& loads,
                std::vector<double>& force_buffer, ActuatorEvaluation& e);
void runChain(const SelectionProblem& problem, std::size_t slot, const study::AffineLoads& loads,
              ActuatorEvaluation& e, std::vector<double>* dc_power_sum_W);
// Keeps the first check of the highest utilisation, a non-finite one counted as infinite, named
// "<actuator>: <check>".
void considerBinding(const std::string& actuator, const char* check, double utilisation_percent,
                     std::string& binding, double& binding_utilisation_percent);

}  // namespace hdmm::selection
