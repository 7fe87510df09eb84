#include "hdmm/select/part_checks.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "hdmm/emla/stages.hpp"

namespace hdmm::selection {

namespace {

constexpr double kPartNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPartInfinity = std::numeric_limits<double>::infinity();
constexpr double kPartTwoPi = 2 * std::numbers::pi;

struct PartLimitText {
  const char *name, *key, *unit;
};
constexpr PartLimitText kPartLimitText[] = {
    {"gearhead peak torque", "gearhead_peak_torque", "N_m"},
    {"gearhead rated torque", "gearhead_rated_torque", "N_m"},
    {"gearhead input speed", "gearhead_input_speed", "rad_s"},
    {"screw L10 life", "screw_l10_life", "h"},
    {"screw static load", "screw_static_load", "N"},
    {"screw buckling", "screw_buckling", "N"},
    {"screw critical speed", "screw_critical_speed", "rad_s"},
    {"screw nut speed", "screw_nut_speed", "rad_s"},
};

PartCheck judgedPart(PartLimit l, double required, double available, double required_t_s,
                     double first_failure_t_s) {
  PartCheck c;
  c.limit = l;
  c.required = required;
  c.available = available;
  c.required_t_s = required_t_s;
  c.first_failure_t_s = first_failure_t_s;
  study::judge(c);
  return c;
}

// max_k demand(k) against a constant bound, with its time and the first sample beyond; fed
// sample by sample, so that one pass over the duty serves several checks.
struct PeakOf {
  double available, peak = 0, first = kPartNaN;
  std::size_t k_peak = 0;
  void add(std::size_t k, double d, double dt) {
    if (d > peak) peak = d, k_peak = k;
    if (std::isnan(first) && study::beyondBound(d, available)) first = static_cast<double>(k) * dt;
  }
  PartCheck judged(PartLimit l, double dt) const {
    return judgedPart(l, peak, available, static_cast<double>(k_peak) * dt, first);
  }
};

// demand(k) against a bound that changes along the duty (the unsupported length): the sample
// of the highest demand / allowed binds; k_idle (the longest length) when nothing demands.
struct VaryingOf {
  double worst = -1, first = kPartNaN, required = 0, available = kPartInfinity;
  std::size_t k_bind = 0;
  bool any = false;
  // Fed the demand d at a sample whose bound is at_1m / l^2 (buckling, whirling): the ratio is
  // d l^2 / at_1m, no division per sample (inv_at_1m = 1 / at_1m); l <= 0 is unbounded.
  void addOverLengthSquared(std::size_t k, double d, double l, double at_1m, double inv_at_1m,
                            double dt) {
    if (!(d > 0)) return;
    const double l2 = l > 0 ? l * l : 0.0, ratio = d * l2 * inv_at_1m;
    if (!any || ratio > worst)
      worst = ratio, k_bind = k, required = d, available = l2 > 0 ? at_1m / l2 : kPartInfinity;
    any = true;
    if (std::isnan(first) && l2 > 0 && !(d * l2 <= at_1m * (1 + study::kBoundTolerance)))
      first = static_cast<double>(k) * dt;
  }
  // idle_available: the bound at k_idle, for a duty with no demand.
  PartCheck judged(PartLimit l, std::size_t n, double dt, std::size_t k_idle, double idle_available,
                   std::size_t& k_out) const {
    k_out = any ? k_bind : k_idle;
    const double avail = any ? available : n ? idle_available : kPartInfinity;
    return judgedPart(l, any ? required : 0.0, avail, static_cast<double>(k_out) * dt, first);
  }
};

// The speed-weighted cubic sums: sum |x|^3 w and sum w, w = |speed| dt; time weights (dt) when
// nothing turns.
struct CubicSums {
  double cubes = 0, weights = 0;
  bool time_weighted = false;
  void add(double x, double speed, double dt) {
    const double a = std::abs(x), w = std::abs(speed) * dt;
    cubes += a * a * a * w, weights += w;
  }
  double mean() const { return weights > 0 ? std::cbrt(cubes / weights) : 0.0; }
};

// When nothing turned (no weight), the time-weighted sums instead.
template <class X>
void timeWeightedIfStill(CubicSums& s, std::size_t n, double dt, X x) {
  if (s.weights > 0) return;
  s = CubicSums{0, 0, true};
  for (std::size_t k = 0; k < n; ++k) {
    const double a = std::abs(x(k));
    s.cubes += a * a * a * dt, s.weights += dt;
  }
}

// First time the running sum of |x|^3 w passes budget (NaN if it never does).
template <class X, class Speed>
double budgetUsedUp_s(std::size_t n, double dt, const CubicSums& s, X x, Speed speed,
                      double budget) {
  double used = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = std::abs(x(k));
    used += a * a * a * (s.time_weighted ? dt : std::abs(speed(k)) * dt);
    if (used > budget) return static_cast<double>(k) * dt;
  }
  return kPartNaN;
}

template <class Torque, class Speed>
GearheadCheck gearheadChecks(const GearheadLimits& g, std::size_t n, double dt, Torque torque,
                             Speed speed) {
  GearheadCheck out;
  PeakOf peak_torque{g.peak_output_torque_N_m}, input_speed{g.max_input_speed_rad_s};
  CubicSums sums;
  for (std::size_t k = 0; k < n; ++k) {  // one pass for the three
    const double t = torque(k), w = speed(k);
    peak_torque.add(k, std::abs(t), dt);
    sums.add(t, w, dt);
    input_speed.add(k, std::abs(g.ratio * w), dt);
  }
  timeWeightedIfStill(sums, n, dt, torque);
  out.checks[0] = peak_torque.judged(PartLimit::GearheadPeakTorque, dt);
  const double mean = sums.mean(), rated = g.rated_output_torque_N_m;
  const double budget = rated * rated * rated * sums.weights;
  const double first = study::beyondBound(mean, rated)
                           ? budgetUsedUp_s(n, dt, sums, torque, speed, budget)
                           : kPartNaN;
  const double cycle_end = n ? static_cast<double>(n - 1) * dt : 0.0;
  out.checks[1] = judgedPart(PartLimit::GearheadRatedTorque, mean, rated, cycle_end, first);
  out.checks[2] = input_speed.judged(PartLimit::GearheadInputSpeed, dt);
  out.peak_torque_N_m = out.checks[0].required;
  out.cubic_mean_torque_N_m = mean;
  out.peak_input_speed_rad_s = out.checks[2].required;
  return out;
}

emla::TransmissionFactors screwFactors(const ScrewLimits& s) {
  return emla::TransmissionFactors(kPartTwoPi / s.lead_m, s.efficiency_forward,
                                   s.efficiency_backward);
}

// The drivetrain's rule (emla/stages.hxx): forward when F v > 0, back-driven when F v < 0,
// holding (v = 0) at the back-driving factor without self-locking's sign.
double shaftTorque(const emla::TransmissionFactors& t, double force_N, double speed_m_s) {
  const double p = force_N * speed_m_s;
  return force_N * (p > 0 ? t.forward : p < 0 ? t.back : t.held);
}

std::size_t dutySamples(const ScrewDuty& d) {
  assert(d.speed_m_s.size() == d.force_N.size() && d.stroke_m.size() == d.force_N.size());
  return std::min({d.force_N.size(), d.speed_m_s.size(), d.stroke_m.size()});
}

template <std::size_t N>
const PartCheck& checkOf(const std::array<PartCheck, N>& checks, PartLimit l) {
  for (const PartCheck& c : checks)
    if (c.limit == l) return c;
  assert(false && "a limit of the other part");
  return checks.front();
}

}  // namespace

const char* partLimitName(PartLimit l) { return kPartLimitText[static_cast<int>(l)].name; }
const char* partLimitKey(PartLimit l) { return kPartLimitText[static_cast<int>(l)].key; }
const char* partLimitUnit(PartLimit l) { return kPartLimitText[static_cast<int>(l)].unit; }

const char* endFixityName(EndFixity f) {
  switch (f) {
    case EndFixity::FixedFree:
      return "fixed-free";
    case EndFixity::PinnedPinned:
      return "pinned-pinned";
    case EndFixity::FixedPinned:
      return "fixed-pinned";
    case EndFixity::FixedFixed:
      return "fixed-fixed";
  }
  return "";
}

double eulerLengthFactor(EndFixity f) {
  switch (f) {
    case EndFixity::FixedFree:
      return 2.0;
    case EndFixity::PinnedPinned:
      return 1.0;
    case EndFixity::FixedPinned:
      return 1.0 / std::numbers::sqrt2;
    case EndFixity::FixedFixed:
      return 0.5;
  }
  return kPartNaN;
}

double whirlingEigenvalue(EndFixity f) {
  switch (f) {
    case EndFixity::FixedFree:
      return 1.8751040687119612;
    case EndFixity::PinnedPinned:
      return std::numbers::pi;
    case EndFixity::FixedPinned:
      return 3.9266023120479188;
    case EndFixity::FixedFixed:
      return 4.7300407448627040;
  }
  return kPartNaN;
}

const PartCheck& bindingCheck(std::span<const PartCheck> checks) {
  assert(!checks.empty());
  const PartCheck* binding = &checks.front();
  double highest = -1;
  for (const PartCheck& c : checks) {
    const double u = std::isfinite(c.utilisation_percent) ? c.utilisation_percent : kPartInfinity;
    if (u > highest) highest = u, binding = &c;
  }
  return *binding;
}

const PartCheck& GearheadCheck::check(PartLimit l) const { return checkOf(checks, l); }
const PartCheck& ScrewCheck::check(PartLimit l) const { return checkOf(checks, l); }

bool GearheadCheck::pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const PartCheck& c) { return c.pass; });
}
bool ScrewCheck::pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const PartCheck& c) { return c.pass; });
}

double screwShaftSpeed_rad_s(const ScrewLimits& s, double v) { return kPartTwoPi * v / s.lead_m; }

double screwShaftTorque_N_m(const ScrewLimits& s, double force_N, double v) {
  return shaftTorque(screwFactors(s), force_N, v);
}

double eulerBucklingLoad_N(const ScrewLimits& s, const ScrewMounting& m, double length_m) {
  if (!(length_m > 0)) return kPartInfinity;
  const double d = s.root_diameter_m, I = std::numbers::pi * d * d * d * d / 64;
  const double kl = eulerLengthFactor(m.buckling_fixity) * length_m;
  return std::numbers::pi * std::numbers::pi * m.youngs_modulus_Pa * I / (kl * kl);
}

double criticalSpeed_rad_s(const ScrewLimits& s, const ScrewMounting& m, double length_m) {
  if (!(length_m > 0)) return kPartInfinity;
  const double d = s.root_diameter_m, pi = std::numbers::pi;
  const double I = pi * d * d * d * d / 64, A = pi * d * d / 4;
  const double lambda = whirlingEigenvalue(m.whirling_support);
  return lambda * lambda / (length_m * length_m) *
         std::sqrt(m.youngs_modulus_Pa * I / (m.density_kg_m3 * A));
}

double nominalLife_revolutions(double c, double f_m) {
  if (!(f_m > 0)) return kPartInfinity;
  const double r = c / f_m;
  return r * r * r * 1e6;
}

GearheadCheck checkGearhead(const GearheadLimits& g, const GearheadDuty& d) {
  assert(d.output_torque_N_m.size() == d.output_speed_rad_s.size());
  const std::size_t n = std::min(d.output_torque_N_m.size(), d.output_speed_rad_s.size());
  return gearheadChecks(
      g, n, d.dt_s, [&](std::size_t k) { return d.output_torque_N_m[k]; },
      [&](std::size_t k) { return d.output_speed_rad_s[k]; });
}

GearheadCheck checkGearhead(const GearheadLimits& g, const ScrewLimits& s, const ScrewDuty& d) {
  const emla::TransmissionFactors t = screwFactors(s);
  const double alpha = kPartTwoPi / s.lead_m;
  return gearheadChecks(
      g, dutySamples(d), d.dt_s,
      [&](std::size_t k) { return shaftTorque(t, d.force_N[k], d.speed_m_s[k]); },
      [&](std::size_t k) { return alpha * d.speed_m_s[k]; });
}

ScrewCheck checkScrew(const ScrewLimits& s, const ScrewMounting& m, const ScrewDuty& d,
                      double required_life_h) {
  ScrewCheck out;
  const std::size_t n = dutySamples(d);
  const double dt = d.dt_s, alpha = kPartTwoPi / s.lead_m;
  const double cycle_end = n ? static_cast<double>(n - 1) * dt : 0.0;
  const auto force = [&](std::size_t k) { return d.force_N[k]; };
  const auto shaft_speed = [&](std::size_t k) { return std::abs(alpha * d.speed_m_s[k]); };
  const auto length = [&](std::size_t k) { return m.unsupportedLength_m(d.stroke_m[k]); };
  out.cycle_time_s = d.cycle_time_s > 0 ? d.cycle_time_s : static_cast<double>(n) * dt;

  // Both length bounds scale with 1 / L^2: their values at 1 m, once; per sample d L^2 against
  // them.
  const double buckling_1m = m.buckling_fraction * eulerBucklingLoad_N(s, m, 1.0);
  const double whirling_1m = m.critical_speed_fraction * criticalSpeed_rad_s(s, m, 1.0);
  const auto per_length_squared = [](double at_1m, double l) {
    return l > 0 ? at_1m / (l * l) : kPartInfinity;
  };
  const double inv_buckling_1m = 1 / buckling_1m, inv_whirling_1m = 1 / whirling_1m;
  const double sign = m.pull_compresses ? -1.0 : 1.0;
  CubicSums sums;
  PeakOf static_load{s.static_load_rating_N / m.static_safety_factor}, nut{s.max_speed_rad_s};
  VaryingOf buckling, whirling;
  std::size_t k_longest = 0;
  double longest = n ? length(0) : 0.0;
  for (std::size_t k = 0; k < n; ++k) {  // one pass for every check but the life's first time
    const double f = force(k), w = shaft_speed(k), l = length(k);
    sums.add(f, w, dt);
    static_load.add(k, std::abs(f), dt);
    nut.add(k, w, dt);
    if (l > longest) longest = l, k_longest = k;
    buckling.addOverLengthSquared(k, sign * f, l, buckling_1m, inv_buckling_1m, dt);
    whirling.addOverLengthSquared(k, w, l, whirling_1m, inv_whirling_1m, dt);
  }
  timeWeightedIfStill(sums, n, dt, force);

  // L10 life: F_m, the revolutions per cycle and the life in hours.
  const double c_a = s.dynamic_load_rating_N;
  out.cubic_mean_load_N = sums.mean();
  out.revolutions_per_cycle = sums.time_weighted ? 0.0 : sums.weights / kPartTwoPi;
  out.life_revolutions = nominalLife_revolutions(c_a, out.cubic_mean_load_N);
  out.life_h = out.revolutions_per_cycle > 0
                   ? out.life_revolutions / out.revolutions_per_cycle * out.cycle_time_s / 3600
                   : kPartInfinity;
  double life_first = kPartNaN;
  if (study::beyondBound(required_life_h, out.life_h)) {
    // sum |F|^3 |w| dt within 2 pi 1e6 C_a^3 T_cycle / (3600 L_req), the cycle's share.
    const double budget =
        kPartTwoPi * 1e6 * c_a * c_a * c_a * out.cycle_time_s / (3600 * required_life_h);
    life_first = budgetUsedUp_s(n, dt, sums, force, shaft_speed, budget);
  }
  out.checks[0] =
      judgedPart(PartLimit::ScrewLife, required_life_h, out.life_h, cycle_end, life_first);
  out.checks[1] = static_load.judged(PartLimit::ScrewStaticLoad, dt);
  std::size_t k_buckling = 0, k_whirling = 0;
  out.checks[2] = buckling.judged(PartLimit::ScrewBuckling, n, dt, k_longest,
                                  per_length_squared(buckling_1m, longest), k_buckling);
  out.checks[3] = whirling.judged(PartLimit::ScrewCriticalSpeed, n, dt, k_longest,
                                  per_length_squared(whirling_1m, longest), k_whirling);
  out.buckling_length_m = n ? length(k_buckling) : 0.0;
  out.whirling_length_m = n ? length(k_whirling) : 0.0;
  out.checks[4] = nut.judged(PartLimit::ScrewNutSpeed, dt);
  return out;
}

}  // namespace hdmm::selection
