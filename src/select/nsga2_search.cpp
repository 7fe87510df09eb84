#include "hdmm/select/nsga2_search.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace hdmm::selection {

namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void requirePositive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " must be positive and finite, got " +
                                formatNumber(v));
}

bool sameFrame(const GearheadEntry& a, const GearheadEntry& b) {
  return a.mass_kg == b.mass_kg && a.length_m == b.length_m;
}

// The frame of gearhead g, by ratio (of equal ratios the first in catalogue order).
std::vector<const GearheadEntry*> frameOf(const Catalogue& cat, std::size_t g) {
  if (g >= cat.gearheads.size())
    throw std::invalid_argument("gearhead index " + std::to_string(g) + " beyond the catalogue's " +
                                std::to_string(cat.gearheads.size()));
  std::vector<const GearheadEntry*> frame;
  for (const GearheadEntry& e : cat.gearheads)
    if (sameFrame(e, cat.gearheads[g])) frame.push_back(&e);
  std::stable_sort(frame.begin(), frame.end(), [](const GearheadEntry* a, const GearheadEntry* b) {
    return a->gear.ratio < b->gear.ratio;
  });
  return frame;
}

double lerp(double a, double b, double t) { return a + t * (b - a); }

}  // namespace

MotorEntry scaledMotor(const MotorEntry& m, double k) {
  requirePositive(k, "motor scale");
  if (k == 1) return m;
  MotorEntry s = m;
  emla::MotorParams& p = s.motor;
  // Continuous torque at the same flux linkage: M0 = 1.5 n_p psi I_rated.
  const double M0 = 1.5 * p.pole_pairs * p.pm_flux_linkage_Wb * p.rated_current_A;
  p.rated_current_A *= k;
  p.peak_current_A *= k;
  p.stator_resistance_ohm *= std::pow(k, 0.675 - 2.0);   // P_cu0 ~ M0^0.675 at I0 ~ M0
  p.d_inductance_H *= std::pow(k, 0.293 + 0.675 - 2.0);  // tau_e ~ M0^0.293
  p.q_inductance_H *= std::pow(k, 0.293 + 0.675 - 2.0);
  p.rotor_inertia_kg_m2 *= std::pow(k, 1.562);
  p.viscous_friction_N_m_s_rad *= std::pow(k, 0.6);
  p.hysteresis_W_s_rad *= std::pow(k, 0.8);
  p.eddy_W_s2_rad2 *= std::pow(k, 0.8);
  s.mass_kg *= std::pow(k, 0.74);
  s.length_m *= std::pow(k, 0.74);  // a longer stack at the same flange
  s.price_EUR += 95.0 * (k - 1) * M0;
  s.id = m.id + " x" + formatNumber(k);
  s.source = {Basis::Derived,
              "torque scale " + formatNumber(k) + " on " + m.id +
                  " by the family laws of docs/catalogue-sample.md section 2 (docs/method.md 8.7)"};
  s.notes.clear();
  return s;
}

std::pair<double, double> frameRatioRange(const Catalogue& cat, std::size_t g) {
  const auto frame = frameOf(cat, g);
  return {frame.front()->gear.ratio, frame.back()->gear.ratio};
}

GearheadEntry gearheadAtRatio(const Catalogue& cat, std::size_t g, double ratio) {
  const auto frame = frameOf(cat, g);
  const GearheadEntry& own = cat.gearheads[g];
  if (ratio == own.gear.ratio) return own;
  if (!(ratio >= frame.front()->gear.ratio && ratio <= frame.back()->gear.ratio))
    throw std::invalid_argument("gear ratio " + formatNumber(ratio) + " outside the frame of " +
                                own.id + " (" + formatNumber(frame.front()->gear.ratio) + " to " +
                                formatNumber(frame.back()->gear.ratio) + ")");
  std::size_t i = 0;
  while (i + 2 < frame.size() && frame[i + 1]->gear.ratio <= ratio) ++i;
  const GearheadEntry& a = *frame[i];
  const GearheadEntry& b = *frame[i + 1];
  if (ratio == a.gear.ratio) return a;
  if (ratio == b.gear.ratio) return b;
  const double t = (ratio - a.gear.ratio) / (b.gear.ratio - a.gear.ratio);
  GearheadEntry e = own;
  e.gear.ratio = ratio;
  e.gear.efficiency_forward = lerp(a.gear.efficiency_forward, b.gear.efficiency_forward, t);
  e.gear.efficiency_backward = lerp(a.gear.efficiency_backward, b.gear.efficiency_backward, t);
  e.gear.inertia_kg_m2 = lerp(a.gear.inertia_kg_m2, b.gear.inertia_kg_m2, t);
  e.gear.viscous_N_m_s_rad = lerp(a.gear.viscous_N_m_s_rad, b.gear.viscous_N_m_s_rad, t);
  e.gear.stiffness_N_m_rad = lerp(a.gear.stiffness_N_m_rad, b.gear.stiffness_N_m_rad, t);
  e.rated_output_torque_N_m = lerp(a.rated_output_torque_N_m, b.rated_output_torque_N_m, t);
  e.peak_output_torque_N_m = lerp(a.peak_output_torque_N_m, b.peak_output_torque_N_m, t);
  e.max_input_speed_rad_s = lerp(a.max_input_speed_rad_s, b.max_input_speed_rad_s, t);
  e.price_EUR = lerp(a.price_EUR, b.price_EUR, t);
  e.id = own.id + " at i = " + formatNumber(ratio);
  e.source = {Basis::Derived,
              "linear in the ratio between " + a.id + " and " + b.id + " (docs/method.md 8.7)"};
  e.notes.clear();
  return e;
}

ScrewEntry screwWithLead(const ScrewEntry& s, double lead_m) {
  requirePositive(lead_m, "screw lead");
  if (lead_m == s.lead_m) return s;
  ScrewEntry e = s;
  e.lead_m = lead_m;
  e.id = s.id + " at lead " + formatNumber(lead_m) + " m";
  e.source = {Basis::Derived, "lead changed, all else of " + s.id + " kept (docs/method.md 8.7)"};
  e.notes.clear();
  return e;
}

std::vector<ActuatorDesign> catalogueDesign(const Catalogue& cat,
                                            const std::vector<PartChoice>& choice) {
  std::vector<ActuatorDesign> d;
  for (const PartChoice& c : choice) {
    if (c.gearhead >= cat.gearheads.size() || c.screw >= cat.screws.size() ||
        c.motor >= cat.motors.size())
      throw std::invalid_argument("catalogueDesign: a choice beyond the catalogue");
    d.push_back({c, cat.gearheads[c.gearhead].gear.ratio, cat.screws[c.screw].lead_m, 1.0});
  }
  return d;
}

std::vector<EmlaParts> DesignParts::emlaParts() const {
  std::vector<EmlaParts> p;
  for (std::size_t i = 0; i < motors.size(); ++i)
    p.push_back({&motors[i], &gearheads[i], &screws[i]});
  return p;
}

DesignParts designParts(const Catalogue& cat, const std::vector<ActuatorDesign>& design) {
  DesignParts parts;
  for (const ActuatorDesign& a : design) {
    if (a.choice.motor >= cat.motors.size() || a.choice.screw >= cat.screws.size())
      throw std::invalid_argument("designParts: a choice beyond the catalogue");
    parts.motors.push_back(scaledMotor(cat.motors[a.choice.motor], a.motor_scale));
    parts.gearheads.push_back(gearheadAtRatio(cat, a.choice.gearhead, a.gear_ratio));
    parts.screws.push_back(screwWithLead(cat.screws[a.choice.screw], a.lead_m));
  }
  return parts;
}

// ---- The pagmo problem ----

namespace {

// Where an actuator's variables sit in the decision vector; -1: fixed.
struct Layout {
  int ratio = -1, lead = -1, scale = -1, motor = -1, gearhead = -1, screw = -1;
};

std::vector<std::size_t> allOf(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

void checkIndices(const std::vector<std::size_t>& list, std::size_t n, const char* what) {
  for (const std::size_t i : list)
    if (i >= n)
      throw std::invalid_argument(std::string("runNsga2: allowed ") + what + " index " +
                                  std::to_string(i) + " beyond the catalogue's " +
                                  std::to_string(n));
}

constexpr double kMaxViolation = 1e9;

}  // namespace

struct Nsga2Problem::State {
  const SelectionProblem* problem = nullptr;
  const Catalogue* catalogue = nullptr;
  std::vector<Objective> objectives;
  ContinuousVariables continuous;
  std::vector<AllowedParts> allowed;  // resolved: no empty list
  std::vector<Layout> layout;
  std::vector<std::pair<double, double>> frame_range;  // per catalogue gearhead
  std::vector<double> lb, ub, scales;
  std::size_t nix = 0;
  std::size_t cache_size = 0;
  std::mutex mutex;
  std::map<std::vector<double>, std::vector<double>> cache;
  std::deque<std::vector<double>> order;
  std::atomic<std::size_t> evaluations{0};
  // Fed by fitness() under the mutex. The archive is keyed by the decision vector and keeps,
  // of equal fitness, the smallest vector, so that its content does not depend on the order of
  // the evaluations (pagmo's threads) unless it fills up.
  std::size_t archive_size = 0, archive_refused = 0;
  std::map<std::vector<double>, std::vector<double>> archive;
  std::size_t fitness_evaluations = 0, feasible_evaluations = 0;
  std::map<std::string, std::size_t> rejected;

  // An evaluation's outcome: feasible, or its binding check.
  struct Outcome {
    bool feasible = false;
    std::string binding;
  };
  void record(const std::vector<double>& x, const std::vector<double>& f, const Outcome& c) {
    ++fitness_evaluations;
    if (!c.feasible) {
      ++rejected[c.binding];
      return;
    }
    ++feasible_evaluations;
    if (archive_size == 0) return;
    for (const auto& [ax, af] : archive)
      if (dominates(af, f) || (af == f && ax < x)) return;
    for (auto it = archive.begin(); it != archive.end();)
      it = dominates(f, it->second) || it->second == f ? archive.erase(it) : std::next(it);
    if (archive.size() < archive_size)
      archive.emplace(x, f);
    else
      ++archive_refused;
  }

  CandidateEvaluation evaluate(const std::vector<ActuatorDesign>& design) {
    const DesignParts parts = designParts(*catalogue, design);
    ++evaluations;
    return evaluateCandidate(*problem, parts.emlaParts());
  }
};

Nsga2Problem::Nsga2Problem(const SelectionProblem& problem, const Catalogue& cat,
                           const Nsga2Options& o)
    : state_(std::make_shared<State>()) {
  State& S = *state_;
  const std::size_t n = problem.slots.size();
  if (o.objectives.size() < 2)
    throw std::invalid_argument("runNsga2: at least two objectives expected");
  for (std::size_t i = 0; i < o.objectives.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (o.objectives[i] == o.objectives[j])
        throw std::invalid_argument(std::string("runNsga2: objective ") +
                                    objectiveKey(o.objectives[i]) + " given twice");
  if (!o.allowed.empty() && o.allowed.size() != n)
    throw std::invalid_argument("runNsga2: allowed parts for " + std::to_string(o.allowed.size()) +
                                " actuators, the problem has " + std::to_string(n));
  if (cat.motors.empty() || cat.gearheads.empty() || cat.screws.empty())
    throw std::invalid_argument("runNsga2: the catalogue lacks motors, gearheads or screws");
  const ContinuousVariables& c = o.continuous;
  if (c.screw_lead) {
    requirePositive(c.lead_scale_min, "lead_scale_min");
    if (!(c.lead_scale_max >= c.lead_scale_min) || !std::isfinite(c.lead_scale_max))
      throw std::invalid_argument("runNsga2: lead_scale_max below lead_scale_min");
  }
  if (c.motor_scale) {
    requirePositive(c.motor_scale_min, "motor_scale_min");
    if (!(c.motor_scale_max >= c.motor_scale_min) || !std::isfinite(c.motor_scale_max))
      throw std::invalid_argument("runNsga2: motor_scale_max below motor_scale_min");
  }
  S.problem = &problem;
  S.catalogue = &cat;
  S.objectives = o.objectives;
  S.continuous = c;
  S.cache_size = o.cache_size;
  S.archive_size = o.archive_size;
  for (std::size_t g = 0; g < cat.gearheads.size(); ++g)
    S.frame_range.push_back(frameRatioRange(cat, g));
  for (std::size_t a = 0; a < n; ++a) {
    AllowedParts p = o.allowed.empty() ? AllowedParts{} : o.allowed[a];
    checkIndices(p.motors, cat.motors.size(), "motor");
    checkIndices(p.gearheads, cat.gearheads.size(), "gearhead");
    checkIndices(p.screws, cat.screws.size(), "screw");
    if (p.motors.empty()) p.motors = allOf(cat.motors.size());
    if (p.gearheads.empty()) p.gearheads = allOf(cat.gearheads.size());
    if (p.screws.empty()) p.screws = allOf(cat.screws.size());
    S.allowed.push_back(std::move(p));
  }
  // Continuous dimensions first, then the integer ones (pagmo's order).
  S.layout.resize(n);
  auto add = [&S](int& at, double lo, double hi) {
    at = static_cast<int>(S.lb.size());
    S.lb.push_back(lo);
    S.ub.push_back(hi);
  };
  for (std::size_t a = 0; a < n; ++a) {
    const AllowedParts& p = S.allowed[a];
    if (c.gear_ratio && std::any_of(p.gearheads.begin(), p.gearheads.end(), [&S](std::size_t g) {
          return S.frame_range[g].first < S.frame_range[g].second;
        }))
      add(S.layout[a].ratio, 0.0, 1.0);
    if (c.screw_lead && c.lead_scale_min < c.lead_scale_max)
      add(S.layout[a].lead, c.lead_scale_min, c.lead_scale_max);
    if (c.motor_scale && c.motor_scale_min < c.motor_scale_max)
      add(S.layout[a].scale, c.motor_scale_min, c.motor_scale_max);
  }
  const std::size_t ncont = S.lb.size();
  for (std::size_t a = 0; a < n; ++a) {
    const AllowedParts& p = S.allowed[a];
    if (p.motors.size() > 1) add(S.layout[a].motor, 0, static_cast<double>(p.motors.size() - 1));
    if (p.gearheads.size() > 1)
      add(S.layout[a].gearhead, 0, static_cast<double>(p.gearheads.size() - 1));
    if (p.screws.size() > 1) add(S.layout[a].screw, 0, static_cast<double>(p.screws.size() - 1));
  }
  S.nix = S.lb.size() - ncont;
  if (S.lb.empty()) throw std::invalid_argument("runNsga2: nothing to vary");
  // The scales of the feasible map: the magnitudes of the objectives of the first allowed
  // parts (catalogue values), 1 where that is zero or not finite.
  std::vector<PartChoice> first;
  for (const AllowedParts& p : S.allowed)
    first.push_back({p.motors.front(), p.gearheads.front(), p.screws.front()});
  const std::vector<ActuatorDesign> reference = catalogueDesign(cat, first);
  const std::vector<double> f = objectiveValues(S.evaluate(reference), S.objectives);
  for (const double v : f) S.scales.push_back(std::isfinite(v) && v != 0 ? std::abs(v) : 1.0);
}

Nsga2Problem::State& Nsga2Problem::state() const {
  if (!state_) throw std::logic_error("Nsga2Problem: default-constructed");
  return *state_;
}

std::vector<ActuatorDesign> Nsga2Problem::decode(const std::vector<double>& x) const {
  const State& S = state();
  if (x.size() != S.lb.size())
    throw std::invalid_argument("Nsga2Problem: a decision vector of " + std::to_string(x.size()) +
                                " values, " + std::to_string(S.lb.size()) + " expected");
  auto index = [&x](int at, const std::vector<std::size_t>& list) {
    if (at < 0) return list.front();
    const double v = std::clamp(std::round(x[static_cast<std::size_t>(at)]), 0.0,
                                static_cast<double>(list.size() - 1));
    return list[static_cast<std::size_t>(v)];
  };
  auto value = [&x](int at, bool on, double fixed) {
    if (at >= 0) return x[static_cast<std::size_t>(at)];
    return on ? fixed : 1.0;
  };
  std::vector<ActuatorDesign> d(S.layout.size());
  for (std::size_t a = 0; a < S.layout.size(); ++a) {
    const Layout& L = S.layout[a];
    const AllowedParts& p = S.allowed[a];
    ActuatorDesign& e = d[a];
    e.choice = {index(L.motor, p.motors), index(L.gearhead, p.gearheads), index(L.screw, p.screws)};
    const GearheadEntry& g = S.catalogue->gearheads[e.choice.gearhead];
    e.gear_ratio = g.gear.ratio;
    if (L.ratio >= 0) {
      const auto [lo, hi] = S.frame_range[e.choice.gearhead];
      const double u = std::clamp(x[static_cast<std::size_t>(L.ratio)], 0.0, 1.0);
      if (lo < hi) e.gear_ratio = std::clamp(lo * std::pow(hi / lo, u), lo, hi);
    }
    const double s = value(L.lead, S.continuous.screw_lead, S.continuous.lead_scale_min);
    e.lead_m = S.catalogue->screws[e.choice.screw].lead_m * s;
    e.motor_scale = value(L.scale, S.continuous.motor_scale, S.continuous.motor_scale_min);
  }
  return d;
}

std::vector<double> Nsga2Problem::penalised(const CandidateEvaluation& c) const {
  const State& S = state();
  std::vector<double> h = objectiveValues(c, S.objectives);
  if (c.feasible()) {
    for (std::size_t i = 0; i < h.size(); ++i) h[i] = h[i] / (std::abs(h[i]) + S.scales[i]);
    return h;
  }
  double v = c.binding_utilisation_percent / 100.0 - 1.0;
  v = std::isnan(v) ? kMaxViolation : std::clamp(v, 0.0, kMaxViolation);
  std::fill(h.begin(), h.end(), 1.0 + v);
  return h;
}

std::vector<double> Nsga2Problem::fitness(const std::vector<double>& x) const {
  State& S = state();
  if (S.cache_size > 0) {
    const std::lock_guard<std::mutex> lock(S.mutex);
    const auto it = S.cache.find(x);
    if (it != S.cache.end()) return it->second;
  }
  const CandidateEvaluation c = S.evaluate(decode(x));
  std::vector<double> f = penalised(c);
  const std::lock_guard<std::mutex> lock(S.mutex);
  S.record(x, f, {c.feasible(), c.binding});
  if (S.cache_size > 0) {
    if (S.cache.emplace(x, f).second) {
      S.order.push_back(x);
      if (S.order.size() > S.cache_size) {
        S.cache.erase(S.order.front());
        S.order.pop_front();
      }
    }
  }
  return f;
}

// fitness() on each vector in turn, the cache misses evaluated on threads: which vectors miss,
// the cache left and the order of record() are those of the calls in turn, so every count and
// the archive are the serial run's, whatever the threads' timing.
std::vector<double> Nsga2Problem::batch_fitness(const std::vector<double>& dvs) const {
  State& S = state();
  const std::size_t nx = S.lb.size(), nf = S.objectives.size();
  if (dvs.size() % nx != 0)
    throw std::invalid_argument("Nsga2Problem: a batch of " + std::to_string(dvs.size()) +
                                " values, not a multiple of " + std::to_string(nx));
  const std::size_t n = dvs.size() / nx;
  std::vector<std::vector<double>> xs(n);
  for (std::size_t i = 0; i < n; ++i)
    xs[i].assign(dvs.begin() + static_cast<std::ptrdiff_t>(i * nx),
                 dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * nx));
  // The cache as the calls in turn would leave it, a miss's entry empty until evaluated.
  std::map<std::vector<double>, std::vector<double>> cache;
  std::deque<std::vector<double>> order;
  {
    const std::lock_guard<std::mutex> lock(S.mutex);
    cache = S.cache;
    order = S.order;
  }
  std::vector<std::size_t> misses;      // indices into xs, in turn
  std::vector<std::size_t> from(n, n);  // a call served by miss from[i] of this batch
  std::map<std::vector<double>, std::size_t> pending;  // a miss's vector -> its index in misses
  std::vector<std::vector<double>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = S.cache_size > 0 ? cache.find(xs[i]) : cache.end();
    if (it != cache.end()) {
      if (it->second.empty())
        from[i] = pending.at(xs[i]);
      else
        out[i] = it->second;
      continue;
    }
    from[i] = misses.size();
    pending[xs[i]] = misses.size();
    misses.push_back(i);
    if (S.cache_size > 0) {
      cache.emplace(xs[i], std::vector<double>{});
      order.push_back(xs[i]);
      if (order.size() > S.cache_size) {
        cache.erase(order.front());
        order.pop_front();
      }
    }
  }
  std::vector<State::Outcome> outcomes(misses.size());  // not the evaluations: they are large
  std::vector<std::vector<double>> values(misses.size());
  // On TBB's pool, as pagmo's thread_bfe: its threads outlive the batch, and so do their
  // evaluation workspaces (candidate.cpp).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, misses.size()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t j = range.begin(); j != range.end(); ++j) {
                        const CandidateEvaluation c = S.evaluate(decode(xs[misses[j]]));
                        values[j] = penalised(c);
                        outcomes[j] = {c.feasible(), c.binding};
                      }
                    });
  for (auto& [x, f] : cache)
    if (f.empty()) f = values[pending.at(x)];
  std::vector<double> result;
  result.reserve(n * nf);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double>& f = from[i] < n ? values[from[i]] : out[i];
    result.insert(result.end(), f.begin(), f.end());
  }
  const std::lock_guard<std::mutex> lock(S.mutex);
  for (std::size_t j = 0; j < misses.size(); ++j) S.record(xs[misses[j]], values[j], outcomes[j]);
  S.cache = std::move(cache);
  S.order = std::move(order);
  return result;
}

std::pair<std::vector<double>, std::vector<double>> Nsga2Problem::get_bounds() const {
  return {state().lb, state().ub};
}
std::size_t Nsga2Problem::get_nobj() const { return state().objectives.size(); }
std::size_t Nsga2Problem::get_nix() const { return state().nix; }
std::size_t Nsga2Problem::evaluations() const { return state().evaluations; }
const std::vector<double>& Nsga2Problem::scales() const { return state().scales; }
std::map<std::vector<double>, std::vector<double>> Nsga2Problem::archive() const {
  State& S = state();
  const std::lock_guard<std::mutex> lock(S.mutex);
  return S.archive;
}
void Nsga2Problem::counts(Nsga2Result& r) const {
  State& S = state();
  const std::lock_guard<std::mutex> lock(S.mutex);
  r.fitness_evaluations = S.fitness_evaluations;
  r.feasible_evaluations = S.feasible_evaluations;
  r.rejected = S.rejected;
  r.archive_refused = S.archive_refused;
}

// ---- The run ----

Nsga2Result runNsga2(const SelectionProblem& problem, const Catalogue& catalogue,
                     const Nsga2Options& o) {
  if (o.population < 8 || o.population % 4 != 0)
    throw std::invalid_argument("runNsga2: population " + std::to_string(o.population) +
                                ", a multiple of 4 of at least 8 expected");
  if (!(o.crossover_probability >= 0 && o.crossover_probability < 1))
    throw std::invalid_argument("runNsga2: crossover probability in [0, 1) expected");
  if (!(o.mutation_probability >= 0 && o.mutation_probability <= 1))
    throw std::invalid_argument("runNsga2: mutation probability in [0, 1] expected");
  if (!(o.crossover_eta >= 1 && o.crossover_eta < 100 && o.mutation_eta >= 1 &&
        o.mutation_eta <= 100))
    throw std::invalid_argument("runNsga2: distribution indices in [1, 100) expected");
  checkCancelled(o.cancel);
  const Nsga2Problem udp(problem, catalogue, o);
  const pagmo::problem prob(udp);
  const double m = o.mutation_probability > 0 ? o.mutation_probability
                                              : 1.0 / static_cast<double>(prob.get_nx());
  pagmo::nsga2 algo(1u, o.crossover_probability, o.crossover_eta, m, o.mutation_eta, o.seed);
  pagmo::population pop;
  if (o.threads) {
    const pagmo::bfe bfe{pagmo::member_bfe{}};  // batch_fitness: its misses on threads
    algo.set_bfe(bfe);
    pop = pagmo::population(prob, bfe, o.population, o.seed);
  } else {
    pop = pagmo::population(prob, o.population, o.seed);
  }
  Nsga2Result r;
  for (unsigned g = 0; g < o.generations; ++g) {
    checkCancelled(o.cancel);
    pop = algo.evolve(std::move(pop));
    ++r.generations;
  }
  checkCancelled(o.cancel);

  // The feasible members (penalised fitness below 1) of the archive and of the population,
  // distinct, their non-dominated ones (the map is increasing in each objective), evaluated
  // again in full.
  const auto& xs = pop.get_x();
  const auto& fs = pop.get_f();
  std::vector<std::vector<double>> x_feasible, f_feasible;
  std::set<std::vector<double>> seen;
  for (const auto& [x, f] : udp.archive()) {  // pagmo's copies share udp's state
    seen.insert(x);
    x_feasible.push_back(x);
    f_feasible.push_back(f);
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!std::all_of(fs[i].begin(), fs[i].end(), [](double v) { return v < 1; })) continue;
    ++r.feasible_in_population;
    if (!seen.insert(xs[i]).second) continue;
    x_feasible.push_back(xs[i]);
    f_feasible.push_back(fs[i]);
  }
  udp.counts(r);
  auto design = [&](const std::vector<double>& x) {
    Nsga2Design d;
    d.actuators = udp.decode(x);
    auto parts = std::make_shared<DesignParts>(designParts(catalogue, d.actuators));
    d.evaluation = evaluateCandidate(problem, parts->emlaParts());
    d.parts = std::move(parts);
    d.objectives = objectiveValues(d.evaluation, o.objectives);
    return d;
  };
  std::vector<Nsga2Design> kept;
  std::vector<std::vector<double>> objectives;
  for (const std::size_t i : nonDominated(f_feasible)) {
    kept.push_back(design(x_feasible[i]));
    objectives.push_back(kept.back().objectives);
  }
  for (const std::size_t i : nonDominated(objectives)) r.front.push_back(std::move(kept[i]));
  std::stable_sort(r.front.begin(), r.front.end(), [](const Nsga2Design& a, const Nsga2Design& b) {
    return a.objectives < b.objectives;
  });
  std::size_t extra = kept.size();
  if (r.front.empty() && !xs.empty()) {  // the member of the least violation
    const auto least = std::min_element(
        fs.begin(), fs.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
    r.closest = design(xs[static_cast<std::size_t>(least - fs.begin())]);
    ++extra;
  }
  r.fitness_calls = pop.get_problem().get_fevals();
  r.evaluations = udp.evaluations() + extra;
  return r;
}

}  // namespace hdmm::selection
