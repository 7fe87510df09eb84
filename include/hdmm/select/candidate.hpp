#pragma once
// One machine design of a selection, evaluated in full on the study's motion at one payload:
// every actuator's barrel and rod from the body model of its parts, their weight and inertia in
// the closed-chain loads through the regressor (so the tilt EMLA's weight loads the lift, and
// the telescope's loads the lift and the tilt), every EMLA assembled from its parts, the EMLA
// chain and metrics of the study, the motor and drive limits of the sizing (study/sizing.hpp) and
// the part checks (part_checks.hpp). A linear actuator's barrel and rod replace the model's; a
// direct actuator's (the telescope's EMLA inside the boom) add to the links that carry them.
#include <cstdint>
#include <string>
#include <vector>

#include "hdmm/select/body_regressor.hpp"
#include "hdmm/select/emla_assembly.hpp"
#include "hdmm/study/payload_study.hpp"
#include "hdmm/study/sizing.hpp"

namespace hdmm::selection {

// One payload of a shift's mix: its mass and the share of the shift's cycles that carry it.
struct ShiftPayload {
  double mass_kg = 0, share = 1;
};

// Where one actuator's parts go, and what they do not set.
struct ActuatorSlot {
  int actuator = -1;                    // in the model
  int barrel_body = -1, rod_body = -1;  // positions in the regressor's bodies; -1: direct
  // The EMLA's travel, from the stroke stroke_origin_m where it is retracted: by default the
  // mechanism's usable stroke range (its stroke limits cut to its joint limits, as `hdmm check`).
  double stroke_m = 0, stroke_origin_m = 0;
  // The mounts' pin-to-pin length at stroke 0 (an EMLA retracted at the origin is that plus the
  // origin long), and where the rod's pin lies in its frame.
  double pin_length_at_zero_m = 0, rod_frame_offset_m = 0;
  // Direct only (a prismatic joint, y = q + joint_offset_m): the positions in the regressor's
  // bodies of the joint's parent, the host that holds the barrel (-1: the fixed base, which no
  // weight loads), and of its child, the moving body that holds the rod; the EMLA's axis frame
  // in each (x along the joint axis, origin at the joint's origin at y = 0 in the host, at the
  // moving body's origin in it). See directParts.
  int host_body = -1, moving_body = -1;
  SE3d host_axis, moving_axis;
  double joint_offset_m = 0;
  emla::EmlaParams base;  // the config's EMLA: gearbox, bus voltage, screw viscous term
  ScrewMounting mounting;
  BodyModelOptions body;
};

struct SelectionProblem {
  const Model* model = nullptr;
  const IkResult* motion = nullptr;
  BodyRegressor regressor;
  // The identity of the regressor, for the per-thread copy of its loads that candidates
  // rewrite: unique per selectionProblem() call, shared by copies.
  std::uint64_t id = 0;
  std::vector<std::vector<double>> stroke_m;  // [actuator][sample], of the motion
  std::vector<ActuatorSlot> slots;            // one per actuator, in model order
  double payload_kg = 0;                      // the worst of the range: its largest
  double required_life_h = 0;
  // The payloads a shift carries, each with its share of the shift's cycles (shares sum to 1),
  // and the battery that supplies them: when not empty, every candidate's energy per shift
  // (CandidateEvaluation::shift_energy_J) at that mix. Empty: not evaluated (each payload costs one
  // more pass of the chain per actuator).
  std::vector<ShiftPayload> payload_mix;
  study::BatteryOptions battery;
  emla::EvaluationOptions emla_options;
  study::MetricOptions metric_options;
  AssemblyOptions assembly;
};

// The problem of `model` on `motion`: the regressor of every linear actuator's barrel and rod
// and of the links that carry a direct actuator's parts (their model inertia kept in its base),
// a slot per actuator with the EMLA of `emlas` as its base.
SelectionProblem selectionProblem(const Model& model, const IkResult& motion,
                                  const std::vector<emla::EmlaParams>& emlas, double payload_kg,
                                  double required_life_h);

// The bodies of `g`'s parts in `slot`: on its mounts (linear), or, for a direct actuator, on a
// rod tube just as long as the travel.
EmlaBodies slotBodies(const ActuatorSlot& slot, const EmlaPartsGeometry& g);

// A direct actuator's parts in the bodies that carry them, along the joint axis: the barrel
// fixed in the host with its base pin at the joint's origin (the rear of the slide), the rod in
// the moving body with its pin where the EMLA retracted at the stroke origin reaches, so that
// the pin-to-pin length is bodies.min_pin_length_m + q - stroke_origin_m. `host` is in the host's
// frame, `moving` in the moving body's.
struct DirectParts {
  SpatialInertia<double> host, moving;
};
DirectParts directParts(const ActuatorSlot& slot, const EmlaBodies& bodies);

// Writes the inertial parameters of `bodies`, the parts of `slot`, into pi (sized to the
// regressor's bodies) at the bodies that carry them: a linear actuator's barrel and rod, a direct
// one's host and moving body (kept bodies: added to their model inertia by the regressor's base).
void setSlotParameters(const ActuatorSlot& slot, const EmlaBodies& bodies,
                       std::vector<InertialParameters>& pi);

// Sizes every actuator for the strokes the duty uses, from its smallest to its largest stroke
// on the motion, instead of the mechanism's usable range: an EMLA retracted at the duty's
// smallest stroke, with end stops there and at the largest. Shorter EMLAs fit tighter mounts;
// the machine then reaches only what the duty reaches.
void sizeForDutyStrokes(SelectionProblem& problem);

// One motor, gearhead and screw per actuator (indices into the catalogue).
struct PartChoice {
  std::size_t motor = 0, gearhead = 0, screw = 0;
  bool operator==(const PartChoice&) const = default;
};

struct ActuatorEvaluation {
  EmlaParts parts;
  emla::EmlaParams emla;
  EmlaBodies bodies;
  bool linear = true;  // false: a direct actuator (no mounts to fit)
  bool fits = true;    // the mounts leave the rod tube at least the travel
  // The shortest retracted length the parts allow, in % of the mounts' l_0 (linear only).
  double fit_utilisation_percent = 0;
  study::MetricSummary<double> summary;
  double mix_energy_J = 0;  // per cycle at the payload mix: sum_i share_i E_cycle(m_i); 0 if none
  study::ActuatorSizing sizing;  // motor and drive: peak current, thermal, speed, voltage
  GearheadCheck gearhead;
  ScrewCheck screw;
  double mass_kg = 0, price_EUR = 0;
  bool pass() const { return fits && sizing.pass() && gearhead.pass() && screw.pass(); }
};

// One check of one actuator as the selection reports it.
struct CheckValue {
  const char* name;  // "screw L10 life"
  const char* key;   // "screw_l10_life"
  double utilisation_percent;
  bool pass;
  bool from_chain = false;  // one of the sizing's four: computed from the EMLA chain's run
};

// Every check of one actuator in a fixed order: the fit (linear actuators), the four motor and
// drive limits of the sizing, the gearhead's three and the screw's five.
std::vector<CheckValue> checksOf(const ActuatorEvaluation& e);

struct CandidateEvaluation {
  std::vector<ActuatorEvaluation> actuators;
  double energy_J = 0;         // per cycle at the battery, all actuators
  double peak_dc_power_W = 0;  // of the summed DC power of all actuators
  // Drawn from the battery per shift at the payload mix (problem.payload_mix, 0 when empty):
  //   E_shift = (n_cycles sum_a mix_energy_J_a + P_aux T_shift) / (eta_battery eta_converter),
  // the energy that study/sizing.hpp's battery capacity then divides by the depth of discharge.
  double shift_energy_J = 0;
  double mass_kg = 0, price_EUR = 0;
  bool feasible() const;
  // The highest utilisation of every check of every actuator, named "lift: screw L10 life";
  // "lift: fit" when the parts do not fit the mounts.
  std::string binding;
  double binding_utilisation_percent = 0;
};

CandidateEvaluation evaluateCandidate(const SelectionProblem& problem, const Catalogue& catalogue,
                                      const std::vector<PartChoice>& choice);

// The same for parts that need not be in a catalogue (a gearhead of a continuous ratio, a scaled
// motor): one set per actuator, none null.
CandidateEvaluation evaluateCandidate(const SelectionProblem& problem,
                                      const std::vector<EmlaParts>& parts);

}  // namespace hdmm::selection
