#include "hdmm/select/actuator_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hdmm/emla/drivetrain.hpp"
#include "hdmm/study/sample_lanes.hpp"

namespace hdmm::selection {

void setSlotParameters(const SelectionProblem& P, std::size_t slot, const EmlaParts& parts,
                       std::vector<InertialParameters>& pi) {
  const ActuatorSlot& s = P.slots.at(slot);
  setSlotParameters(s, slotBodies(s, partsGeometry(parts)), pi);
}

void setSlotParameters(const SelectionProblem& P, std::size_t slot, const ActuatorEvaluation& e,
                       std::vector<InertialParameters>& pi) {
  setSlotParameters(P.slots.at(slot), e.bodies, pi);
}

void considerBinding(const std::string& actuator, const char* check, double utilisation,
                     std::string& binding, double& binding_utilisation) {
  const double u =
      std::isfinite(utilisation) ? utilisation : std::numeric_limits<double>::infinity();
  if (binding.empty() || u > binding_utilisation) {
    binding = actuator + ": " + check;
    binding_utilisation = u;
  }
}

namespace {

// The bodies whose parameters are the slot's parts (selectionProblem gives no body two slots).
bool ownBody(const ActuatorSlot& slot, int body) {
  return body >= 0 && (body == slot.barrel_body || body == slot.rod_body ||
                       body == slot.host_body || body == slot.moving_body);
}

ScrewMounting slotMounting(const ActuatorSlot& slot, const ScrewEntry& screw) {
  ScrewMounting m = slot.mounting;
  // The nut's length at the origin, growing with the stroke from there (as evaluateCandidate).
  m.unsupported_length_at_zero_stroke_m =
      screw.nut_length_m - slot.stroke_origin_m * m.unsupported_length_per_stroke;
  return m;
}

}  // namespace

ActuatorEvaluation partsOnSlot(const SelectionProblem& P, std::size_t i, const EmlaParts& parts) {
  const ActuatorSlot& slot = P.slots.at(i);
  ActuatorEvaluation e;
  e.parts = parts;
  e.bodies = slotBodies(slot, partsGeometry(e.parts));
  e.fits = e.bodies.rod_tube_length_m >= e.bodies.travel_m;
  e.linear = slot.barrel_body >= 0;
  if (e.linear)  // the shortest retracted length the parts allow, of l_0
    e.fit_utilisation_percent =
        100 * e.bodies.min_pin_length_m / (slot.pin_length_at_zero_m + slot.stroke_origin_m);
  e.emla = assembleEmla(slot.base, e.parts, e.bodies, slot.body, P.assembly);
  e.mass_kg = emlaMass_kg(e.parts, e.bodies);
  e.price_EUR = emlaPrice_EUR(e.parts, e.bodies);
  return e;
}

void checkLoads(const SelectionProblem& P, std::size_t i, const study::AffineLoads& loads,
                std::vector<double>& force, ActuatorEvaluation& e) {
  const ActuatorSlot& slot = P.slots.at(i);
  const auto a = static_cast<std::size_t>(slot.actuator);
  const double m = P.payload_kg;
  const std::size_t n = loads.samples();
  force.resize(n);
  for (std::size_t k = 0; k < n; ++k) force[k] = loads.f0_N[a][k] + m * loads.f1_N_kg[a][k];
  const ScrewDuty duty{force, loads.speed_m_s[a], P.stroke_m[a], loads.dt_s, 0};
  const ScrewLimits screw = screwLimits(*e.parts.screw);
  e.screw = checkScrew(screw, slotMounting(slot, *e.parts.screw), duty, P.required_life_h);
  e.gearhead = checkGearhead(gearheadLimits(*e.parts.gearhead), screw, duty);
}

void runChain(const SelectionProblem& P, std::size_t i, const study::AffineLoads& loads,
              ActuatorEvaluation& e, std::vector<double>* dc_power_sum_W) {
  const auto a = static_cast<std::size_t>(P.slots.at(i).actuator);
  const double m = P.payload_kg;
  // One pass of the chain, eight samples at a time: the metrics, the drive's peaks and the
  // summed DC power.
  const study::SampleLanesRun run = study::runInSampleLanes(e.emla, loads, a, m, P.emla_options,
                                                            P.metric_options, dc_power_sum_W);
  e.summary = run.summary;
  e.sizing = study::sizeActuator(e.emla, loads, a, m, study::asScalars(e.summary), P.emla_options,
                                 0, &run.peaks, false);
  // The payload mix: the chain once more per payload other than the checked one.
  e.mix_energy_J = 0;
  for (const ShiftPayload& mix : P.payload_mix)
    e.mix_energy_J +=
        mix.share * (mix.mass_kg == m ? e.summary.energy_J
                                      : study::runInSampleLanes(e.emla, loads, a, mix.mass_kg,
                                                                P.emla_options, P.metric_options)
                                            .summary.energy_J);
}

OtherBodiesRange otherBodiesRange(const SelectionProblem& P, std::size_t i,
                                  const std::vector<std::vector<InertialParameters>>& sets) {
  const ActuatorSlot& slot = P.slots.at(i);
  const BodyRegressor::Columns& c = P.regressor.columns[static_cast<std::size_t>(slot.actuator)];
  const auto n = static_cast<std::size_t>(c.Y.rows());
  OtherBodiesRange r;
  r.lo_N.assign(n, sets.empty() ? 0.0 : std::numeric_limits<double>::infinity());
  r.hi_N.assign(n, sets.empty() ? 0.0 : -std::numeric_limits<double>::infinity());
  r.magnitude_N.assign(n, 0.0);
  std::vector<double> sum(n), magnitude(n);
  for (const std::vector<InertialParameters>& pi : sets) {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(magnitude.begin(), magnitude.end(), 0.0);
    for (std::size_t col = 0; col < c.source.size(); ++col) {
      const auto [body, param] = c.source[col];
      if (ownBody(slot, body)) continue;
      const double p = pi.at(static_cast<std::size_t>(body))(param);
      for (std::size_t k = 0; k < n; ++k) {
        const double t = c.Y(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(col)) * p;
        sum[k] += t;
        magnitude[k] += std::abs(t);
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      r.lo_N[k] = std::min(r.lo_N[k], sum[k]);
      r.hi_N[k] = std::max(r.hi_N[k], sum[k]);
      r.magnitude_N[k] = std::max(r.magnitude_N[k], magnitude[k]);
    }
  }
  return r;
}

LoadCheckBound loadCheckBound(const SelectionProblem& P, std::size_t i, const EmlaParts& parts,
                              const OtherBodiesRange& range, ActuatorWorkspace& w) {
  const ActuatorSlot& slot = P.slots.at(i);
  const auto a = static_cast<std::size_t>(slot.actuator);
  const BodyRegressor& R = P.regressor;
  const BodyRegressor::Columns& c = R.columns[a];
  const study::AffineLoads& base = R.base;
  const std::size_t n = base.samples();
  const double m = P.payload_kg;
  std::vector<InertialParameters> own(R.bodies.size(), InertialParameters::Zero());
  setSlotParameters(P, i, parts, own);
  // The terms that do not change between the machines, and their magnitudes.
  std::vector<double>& f = w.force_N;
  std::vector<double> magnitude(n);
  f.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    f[k] = base.f0_N[a][k] + m * base.f1_N_kg[a][k];
    magnitude[k] = std::abs(base.f0_N[a][k]) + std::abs(m * base.f1_N_kg[a][k]);
  }
  for (std::size_t col = 0; col < c.source.size(); ++col) {
    const auto [body, param] = c.source[col];
    if (!ownBody(slot, body)) continue;
    const double p = own[static_cast<std::size_t>(body)](param);
    for (std::size_t k = 0; k < n; ++k) {
      const double t = c.Y(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(col)) * p;
      f[k] += t;
      magnitude[k] += std::abs(t);
    }
  }
  if (!c.source.empty())
    for (std::size_t k = 0; k < n; ++k) {
      const double lo = f[k] + range.lo_N[k], hi = f[k] + range.hi_N[k];
      const double margin = 1e-10 * (magnitude[k] + range.magnitude_N[k]);
      f[k] = lo > 0 ? std::max(0.0, lo - margin) : hi < 0 ? std::min(0.0, hi + margin) : 0.0;
    }
  const ScrewDuty duty{f, base.speed_m_s[a], P.stroke_m[a], base.dt_s, 0};
  LoadCheckBound out;
  const ScrewLimits screw = screwLimits(*parts.screw);
  out.screw = checkScrew(screw, slotMounting(slot, *parts.screw), duty, P.required_life_h);
  out.gearhead = checkGearhead(gearheadLimits(*parts.gearhead), screw, duty);
  out.pass = out.screw.pass() && out.gearhead.pass();
  const std::string& name = slot.base.name;
  const auto consider = [&](const PartCheck& p) {
    considerBinding(name, partLimitName(p.limit), p.utilisation_percent, out.binding,
                    out.binding_utilisation_percent);
  };
  for (const PartCheck& p : out.gearhead.checks) consider(p);
  for (const PartCheck& p : out.screw.checks) consider(p);
  return out;
}

SingleActuatorEvaluation evaluateActuator(const SelectionProblem& P, std::size_t i,
                                          const EmlaParts& parts,
                                          const std::vector<InertialParameters>& pi,
                                          ActuatorWorkspace& w, bool stop_on_load_failure) {
  if (i >= P.slots.size()) throw std::invalid_argument("evaluateActuator: no such slot");
  if (!parts.motor || !parts.gearhead || !parts.screw)
    throw std::invalid_argument("evaluateActuator: a motor, gearhead and screw expected");
  if (pi.size() != P.regressor.bodies.size())
    throw std::invalid_argument("evaluateActuator: one parameter vector per regressor body");
  if (w.problem != P.id) {
    w.loads = P.regressor.base;
    w.problem = P.id;
  }
  const ActuatorSlot& slot = P.slots[i];
  SingleActuatorEvaluation out;
  ActuatorEvaluation& e = out.evaluation;
  e = partsOnSlot(P, i, parts);
  w.pi = pi;
  setSlotParameters(P, i, e, w.pi);

  // loadsWithBodies for this actuator alone; its rates only if the chain runs.
  const auto a = static_cast<std::size_t>(slot.actuator);
  study::AffineLoads& loads = w.loads;
  const bool loaded = actuatorLoadWithBodies(P.regressor, w.pi, a, loads);

  // The part checks read the force, speed and stroke only: first, so that a failure can stop.
  checkLoads(P, i, loads, w.force_N, e);
  out.complete = !(stop_on_load_failure && !(e.fits && e.gearhead.pass() && e.screw.pass()));
  if (out.complete) {
    if (loaded) actuatorLoadRates(a, loads);
    runChain(P, i, loads, e, nullptr);
  }

  for (const CheckValue& check : checksOf(e)) {
    if (!out.complete && check.from_chain) continue;  // not computed without the chain
    considerBinding(e.emla.name, check.name, check.utilisation_percent, out.binding,
                    out.binding_utilisation_percent);
  }
  return out;
}

}  // namespace hdmm::selection
