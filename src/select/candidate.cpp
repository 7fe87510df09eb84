#include "hdmm/select/candidate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hdmm/select/actuator_evaluation.hpp"
#include "hdmm/study/geometry_check.hpp"
#include "hdmm/study/sample_lanes.hpp"

namespace hdmm::selection {

SelectionProblem selectionProblem(const Model& model, const IkResult& motion,
                                  const std::vector<emla::EmlaParams>& emlas, double payload_kg,
                                  double required_life_h) {
  if (emlas.size() != static_cast<std::size_t>(model.nq()))
    throw std::invalid_argument("selectionProblem: one EMLA per actuator expected");
  SelectionProblem P;
  P.model = &model;
  P.motion = &motion;
  P.payload_kg = payload_kg;
  P.required_life_h = required_life_h;
  std::vector<int> bodies, kept;
  const study::GeometryCheck geometry = study::checkGeometry(model, 0.0);
  for (int a = 0; a < model.nq(); ++a) {
    const Actuator& act = model.actuators[a];
    ActuatorSlot slot;
    slot.actuator = a;
    const study::ActuatorGeometry& range = geometry.actuators[static_cast<std::size_t>(a)];
    slot.stroke_origin_m = range.low.stroke_m;
    slot.stroke_m = range.high.stroke_m - range.low.stroke_m;
    slot.base = emlas[static_cast<std::size_t>(a)];
    // The thrust bearing fixed, the nut guided by the rod in the housing: fixed-supported, the
    // makers' case for an actuator (their factor 2 for buckling, 3.927 for whirling).
    slot.mounting.buckling_fixity = EndFixity::FixedPinned;
    slot.mounting.whirling_support = EndFixity::FixedPinned;
    if (act.kind == ActuatorKind::Linear) {
      slot.barrel_body = static_cast<int>(bodies.size());
      slot.rod_body = slot.barrel_body + 1;
      bodies.push_back(act.barrel_joint);
      bodies.push_back(act.rod_joint);
      slot.pin_length_at_zero_m = act.offset_m;
      slot.rod_frame_offset_m = act.rod_frame_offset_m;
    } else {
      // The links of the prismatic joint. A slot's parameters replace its bodies' (so that a
      // single actuator is evaluated with the others' bodies given), hence no body carries the
      // parts of two actuators: two telescope stages sharing a link are not modelled.
      const auto position = [&bodies, &kept](int body) {
        if (std::find(bodies.begin(), bodies.end(), body) != bodies.end())
          throw std::invalid_argument(
              "selectionProblem: a body carries the parts of two direct actuators (not modelled)");
        bodies.push_back(body);
        kept.push_back(body);
        return static_cast<int>(bodies.size()) - 1;
      };
      const Joint& joint = model.joints[static_cast<std::size_t>(act.joint)];
      slot.moving_body = position(act.joint);
      if (joint.parent > 0) slot.host_body = position(joint.parent);
      // x along the joint axis: the moving body's frame is the joint frame moved by y along it.
      const Eigen::Vector3d axis = joint.screw.head<3>().normalized();
      slot.moving_axis.R =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), axis).toRotationMatrix();
      slot.host_axis = joint.placement * slot.moving_axis;
      slot.joint_offset_m = act.offset_m;
    }
    P.slots.push_back(slot);
  }
  P.regressor = bodyRegressor(model, motion, bodies, kept);
  static std::atomic<std::uint64_t> problems{0};
  P.id = ++problems;
  P.stroke_m.assign(P.slots.size(), std::vector<double>(motion.samples.size()));
  for (std::size_t k = 0; k < motion.samples.size(); ++k)
    for (std::size_t a = 0; a < P.slots.size(); ++a)
      P.stroke_m[a][k] = motion.samples[k].q_m[static_cast<Eigen::Index>(a)];
  return P;
}

std::vector<CheckValue> checksOf(const ActuatorEvaluation& e) {
  std::vector<CheckValue> out;
  out.reserve(13);
  if (e.linear) out.push_back({"fit", "fit", e.fit_utilisation_percent, e.fits});
  for (const study::Limit l : study::kLimits) {
    const study::LimitCheck& c = e.sizing.check(l);
    out.push_back({study::limitName(l), study::limitKey(l), c.utilisation_percent, c.pass, true});
  }
  const auto part = [&out](const PartCheck& p) {
    out.push_back({partLimitName(p.limit), partLimitKey(p.limit), p.utilisation_percent, p.pass});
  };
  for (const PartCheck& p : e.gearhead.checks) part(p);
  for (const PartCheck& p : e.screw.checks) part(p);
  return out;
}

EmlaBodies slotBodies(const ActuatorSlot& slot, const EmlaPartsGeometry& g) {
  if (slot.barrel_body >= 0)
    return emlaBodies(g, slot.stroke_m, slot.pin_length_at_zero_m + slot.stroke_origin_m,
                      slot.rod_frame_offset_m, slot.body);
  const EmlaBodies probe = emlaBodies(g, slot.stroke_m, 0, 0, slot.body);
  return emlaBodies(g, slot.stroke_m, probe.min_pin_length_m, 0, slot.body);
}

DirectParts directParts(const ActuatorSlot& slot, const EmlaBodies& bodies) {
  // The rod's pin on the axis, this far from the moving body's origin: the pin-to-pin length
  // minus the joint travel, both at the stroke origin.
  SE3d pin = slot.moving_axis;
  pin.p = slot.moving_axis.R.col(0) *
          (bodies.min_pin_length_m - (slot.stroke_origin_m + slot.joint_offset_m));
  return {bodies.barrel.expressedIn(slot.host_axis), bodies.rod.expressedIn(pin)};
}

void setSlotParameters(const ActuatorSlot& slot, const EmlaBodies& bodies,
                       std::vector<InertialParameters>& pi) {
  const auto set = [&pi](int position, const SpatialInertia<double>& inertia) {
    if (position >= 0) pi.at(static_cast<std::size_t>(position)) = toParameters(inertia);
  };
  if (slot.barrel_body >= 0) {
    set(slot.barrel_body, bodies.barrel);
    set(slot.rod_body, bodies.rod);
  } else if (slot.moving_body >= 0) {
    const DirectParts d = directParts(slot, bodies);
    set(slot.host_body, d.host);
    set(slot.moving_body, d.moving);
  }
}

void sizeForDutyStrokes(SelectionProblem& P) {
  for (std::size_t a = 0; a < P.slots.size(); ++a) {
    const auto [low, high] = std::minmax_element(P.stroke_m[a].begin(), P.stroke_m[a].end());
    if (low == P.stroke_m[a].end()) continue;
    P.slots[a].stroke_origin_m = *low;
    P.slots[a].stroke_m = *high - *low;
  }
}

bool CandidateEvaluation::feasible() const {
  for (const ActuatorEvaluation& a : actuators)
    if (!a.pass()) return false;
  return true;
}

namespace {

template <class T>
const T& entry(const std::vector<T>& list, std::size_t i, const char* what) {
  if (i >= list.size())
    throw std::invalid_argument(std::string("evaluateCandidate: ") + what + " index " +
                                std::to_string(i) + " beyond the catalogue's " +
                                std::to_string(list.size()));
  return list[i];
}

// Per thread, the problem's loads that each candidate rewrites in place (no copy per candidate).
struct Workspace {
  std::uint64_t problem = 0;
  study::AffineLoads loads;
  std::vector<double> force_N, dc_power_W;
  std::vector<InertialParameters> pi;
};

Workspace& workspace(const SelectionProblem& P) {
  thread_local Workspace w;
  if (w.problem != P.id) {
    w.loads = P.regressor.base;
    w.problem = P.id;
  }
  return w;
}

}  // namespace

CandidateEvaluation evaluateCandidate(const SelectionProblem& P, const Catalogue& cat,
                                      const std::vector<PartChoice>& choice) {
  std::vector<EmlaParts> parts;
  parts.reserve(choice.size());
  for (const PartChoice& c : choice)
    parts.push_back({&entry(cat.motors, c.motor, "motor"),
                     &entry(cat.gearheads, c.gearhead, "gearhead"),
                     &entry(cat.screws, c.screw, "screw")});
  return evaluateCandidate(P, parts);
}

CandidateEvaluation evaluateCandidate(const SelectionProblem& P,
                                      const std::vector<EmlaParts>& parts) {
  if (parts.size() != P.slots.size())
    throw std::invalid_argument("evaluateCandidate: one part choice per actuator expected");
  for (const EmlaParts& p : parts)
    if (!p.motor || !p.gearhead || !p.screw)
      throw std::invalid_argument("evaluateCandidate: a motor, gearhead and screw per actuator");
  CandidateEvaluation c;
  Workspace& w = workspace(P);
  w.pi.assign(P.regressor.bodies.size(), InertialParameters::Zero());
  for (std::size_t i = 0; i < P.slots.size(); ++i) {
    c.actuators.push_back(partsOnSlot(P, i, parts[i]));
    setSlotParameters(P, i, c.actuators.back(), w.pi);
  }
  loadsWithBodies(P.regressor, w.pi, w.loads);
  w.dc_power_W.assign(w.loads.samples(), 0.0);
  double mix_energy_J = 0;
  for (std::size_t i = 0; i < P.slots.size(); ++i) {
    ActuatorEvaluation& e = c.actuators[i];
    runChain(P, i, w.loads, e, &w.dc_power_W);
    checkLoads(P, i, w.loads, w.force_N, e);
    mix_energy_J += e.mix_energy_J;
    c.energy_J += e.summary.energy_J;
    c.mass_kg += e.mass_kg;
    c.price_EUR += e.price_EUR;
    for (const CheckValue& check : checksOf(e))
      considerBinding(e.emla.name, check.name, check.utilisation_percent, c.binding,
                      c.binding_utilisation_percent);
  }
  for (const double p : w.dc_power_W) c.peak_dc_power_W = std::max(c.peak_dc_power_W, p);
  if (!P.payload_mix.empty()) c.shift_energy_J = study::shiftEnergy_J(P.battery, mix_energy_J);
  return c;
}

}  // namespace hdmm::selection
