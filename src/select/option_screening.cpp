// Step 1 of the exhaustive search (docs/method.md §8.6): the checks that do not depend on the
// loads, for one option (screenOption) and for every option of every actuator (Search::screen,
// with the per-screw and per-(gearhead, screw) checks computed once).
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "exhaustive_search_detail.hpp"
#include "hdmm/select/exhaustive_search.hpp"

namespace hdmm::selection::detail {

namespace {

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

}  // namespace

// Step 1, with the per-screw and per-(gearhead, screw) checks computed once.
void Search::screen() {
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

}  // namespace hdmm::selection::detail

namespace hdmm::selection {

ScreenResult screenOption(const SelectionProblem& P, const Catalogue& cat, int actuator,
                          const PartChoice& choice) {
  const EmlaParts parts = detail::catalogueParts(cat, choice);
  const detail::SpeedDuty d = detail::speedDuty(P, actuator);
  const auto screw = detail::screwSpeedChecks(P, actuator, *parts.screw, d);
  const detail::ScreenCheck gear = detail::gearheadSpeedCheck(*parts.gearhead, *parts.screw, d);
  double mass = 0;
  const auto assembly = detail::assemblyChecks(P, actuator, parts, d, mass);
  return detail::combine(P.slots[static_cast<std::size_t>(actuator)].base.name,
                         {&assembly[0], &assembly[1], &gear, &screw[0], &screw[1]});
}

}  // namespace hdmm::selection
