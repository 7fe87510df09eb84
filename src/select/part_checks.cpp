#include "hdmm/select/part_checks.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "hdmm/emla/stages.hpp"
#include "hdmm/scalar/lane_reductions.hpp"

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

// The duty's series are streamed kLanes samples per step (scalar/lane_reductions.hpp): every
// check below is one pass over the blocks, with the same per-sample arithmetic and the same
// first samples as a scalar loop; only the sums are added in another order (to rounding).
template <class F>
void forEachBlock(std::size_t n, F f) {
  for (std::size_t k0 = 0; k0 < n; k0 += kLanes) f(k0, LaneBlock(k0, n));
}

// max_k demand(k) against a constant bound, with its time and the first sample beyond.
struct PeakOf {
  explicit PeakOf(double bound) : available(bound) {}
  double available;
  LanePeak lanes;
  void add(const Lanes& d, const LaneBlock& b) {
    lanes.add(d, b, available, study::kBoundTolerance);
  }
  PartCheck judged(PartLimit l, double dt) const {
    std::size_t k = 0;
    const double peak = lanes.value(k);
    const std::int64_t first = lanes.firstBeyond();
    return judgedPart(l, peak, available, static_cast<double>(k) * dt,
                      first == kNoSample ? kPartNaN : static_cast<double>(first) * dt);
  }
};

// demand(k) against a bound at_1m / l(k)^2 that changes along the duty (the unsupported length
// l: buckling, whirling), compared as d l^2 against at_1m, no division per sample. The sample
// of the highest d l^2 / at_1m binds (its first); a sample with l <= 0 is unbounded.
struct VaryingOf {
  explicit VaryingOf(double bound_at_1m) : at_1m(bound_at_1m), inv_at_1m(1 / bound_at_1m) {}
  double at_1m, inv_at_1m;
  Lanes worst = -1.0;
  LaneInts at = 0, first = kNoSample;
  void add(const Lanes& d, const Lanes& l, const LaneBlock& b) {
    const LaneMask demand = b.valid && d > 0.0;
    const Lanes l2 = select(l > 0.0, l * l, Lanes(0.0)), dl2 = d * l2;
    const LaneMask higher = demand && dl2 * inv_at_1m > worst;
    worst = select(higher, dl2 * inv_at_1m, worst);
    at = select(higher, b.k, at);
    const LaneMask beyond =
        demand && l2 > 0.0 && !(dl2 <= Lanes(at_1m * (1 + study::kBoundTolerance)));
    first = min(first, select(beyond, b.k, LaneInts(kNoSample)));
  }
  // demand(k) and l(k) at one sample; k_idle (the longest length) binds when nothing demands.
  template <class Demand, class Length>
  PartCheck judged(PartLimit l, std::size_t n, double dt, std::size_t k_idle, Demand demand,
                   Length length, std::size_t& k_out) const {
    double ratio = 0;
    largestLane(worst, at, ratio, k_out);
    const bool any = ratio >= 0;
    if (!any) k_out = k_idle;
    const double len = n ? length(k_out) : 0.0, l2 = len > 0 ? len * len : 0.0;
    const double avail = !n ? kPartInfinity : l2 > 0 ? at_1m / l2 : kPartInfinity;
    const std::int64_t f = minOf(first);
    return judgedPart(l, any ? demand(k_out) : 0.0, avail, static_cast<double>(k_out) * dt,
                      f == kNoSample ? kPartNaN : static_cast<double>(f) * dt);
  }
};

// The speed-weighted cubic sums: sum |x|^3 w and sum w, w = |speed| dt; time weights (dt) when
// nothing turns.
struct CubicSums {
  double cubes = 0, weights = 0;
  bool time_weighted = false;
  double mean() const { return weights > 0 ? std::cbrt(cubes / weights) : 0.0; }
};
struct CubicLanes {
  Lanes cubes = 0.0, weights = 0.0;
  void add(const Lanes& x, const Lanes& w_dt, const LaneBlock& b) {
    const Lanes a = abs(x);
    cubes += select(b.valid, a * a * a * w_dt, Lanes(0.0));
    weights += select(b.valid, w_dt, Lanes(0.0));
  }
  CubicSums sums() const { return {sumOf(cubes), sumOf(weights), false}; }
};

// When nothing turned (no weight), the time-weighted sums instead. x: a block at k0.
template <class X>
void timeWeightedIfStill(CubicSums& s, std::size_t n, double dt, X x) {
  if (s.weights > 0) return;
  CubicLanes t;
  forEachBlock(n, [&](std::size_t k0, const LaneBlock& b) { t.add(x(k0), Lanes(dt), b); });
  s = t.sums();
  s.time_weighted = true;
}

// First time the running sum of |x|^3 w passes budget (NaN if it never does): block sums, and
// sample by sample in the block where it passes.
template <class X, class Speed>
double budgetUsedUp_s(std::size_t n, double dt, const CubicSums& s, X x, Speed speed,
                      double budget) {
  double used = 0;
  for (std::size_t k0 = 0; k0 < n; k0 += kLanes) {
    const LaneBlock b(k0, n);
    const Lanes a = abs(x(k0)), w = s.time_weighted ? Lanes(dt) : abs(speed(k0)) * dt;
    const Lanes c = select(b.valid, a * a * a * w, Lanes(0.0));
    const double block = sumOf(c);
    if (!(used + block > budget)) {
      used += block;
      continue;
    }
    for (int l = 0; l < kLanes; ++l) {
      used += c[l];
      if (used > budget) return static_cast<double>(k0 + static_cast<std::size_t>(l)) * dt;
    }
  }
  return kPartNaN;
}

// torque, speed: the output torque and speed, blocks at k0.
template <class Torque, class Speed>
GearheadCheck gearheadChecks(const GearheadLimits& g, std::size_t n, double dt, Torque torque,
                             Speed speed) {
  GearheadCheck out;
  PeakOf peak_torque(g.peak_output_torque_N_m), input_speed(g.max_input_speed_rad_s);
  CubicLanes lanes;
  forEachBlock(n, [&](std::size_t k0, const LaneBlock& b) {  // one pass for the three
    const Lanes t = torque(k0), w = speed(k0);
    peak_torque.add(abs(t), b);
    lanes.add(t, abs(w) * dt, b);
    input_speed.add(abs(g.ratio * w), b);
  });
  CubicSums sums = lanes.sums();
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
template <class S>
S shaftTorque(const emla::TransmissionFactors& t, const S& force_N, const S& speed_m_s) {
  const S p = force_N * speed_m_s;
  return force_N * select(p > S(0.0), S(t.forward), select(p < S(0.0), S(t.back), S(t.held)));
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
      g, n, d.dt_s, [&](std::size_t k0) { return lanesAt(d.output_torque_N_m, k0); },
      [&](std::size_t k0) { return lanesAt(d.output_speed_rad_s, k0); });
}

GearheadCheck checkGearhead(const GearheadLimits& g, const ScrewLimits& s, const ScrewDuty& d) {
  const emla::TransmissionFactors t = screwFactors(s);
  const double alpha = kPartTwoPi / s.lead_m;
  return gearheadChecks(
      g, dutySamples(d), d.dt_s,
      [&](std::size_t k0) {
        return shaftTorque(t, lanesAt(d.force_N, k0), lanesAt(d.speed_m_s, k0));
      },
      [&](std::size_t k0) { return alpha * lanesAt(d.speed_m_s, k0); });
}

ScrewCheck checkScrew(const ScrewLimits& s, const ScrewMounting& m, const ScrewDuty& d,
                      double required_life_h) {
  ScrewCheck out;
  const std::size_t n = dutySamples(d);
  const double dt = d.dt_s, alpha = kPartTwoPi / s.lead_m;
  const double cycle_end = n ? static_cast<double>(n - 1) * dt : 0.0;
  const double sign = m.pull_compresses ? -1.0 : 1.0;
  const auto force = [&](std::size_t k0) { return lanesAt(d.force_N, k0); };
  const auto shaft_speed = [&](std::size_t k0) { return abs(alpha * lanesAt(d.speed_m_s, k0)); };
  const auto length = [&](std::size_t k) { return m.unsupportedLength_m(d.stroke_m[k]); };
  const auto lengths = [&](std::size_t k0) {
    return Lanes(m.unsupported_length_at_zero_stroke_m) +
           m.unsupported_length_per_stroke * lanesAt(d.stroke_m, k0);
  };
  out.cycle_time_s = d.cycle_time_s > 0 ? d.cycle_time_s : static_cast<double>(n) * dt;

  // Both length bounds scale with 1 / L^2: their values at 1 m, once.
  const double buckling_1m = m.buckling_fraction * eulerBucklingLoad_N(s, m, 1.0);
  const double whirling_1m = m.critical_speed_fraction * criticalSpeed_rad_s(s, m, 1.0);
  CubicLanes lanes;
  PeakOf static_load(s.static_load_rating_N / m.static_safety_factor), nut(s.max_speed_rad_s);
  VaryingOf buckling(buckling_1m), whirling(whirling_1m);
  LanePeak longest;  // the sample of the longest length, its first
  // One pass for every check but the life's first time.
  forEachBlock(n, [&](std::size_t k0, const LaneBlock& b) {
    const Lanes f = force(k0), w = shaft_speed(k0), l = lengths(k0);
    lanes.add(f, w * dt, b);
    static_load.add(abs(f), b);
    nut.add(w, b);
    longest.add(l, b, kPartInfinity, 0);
    buckling.add(sign * f, l, b);
    whirling.add(w, l, b);
  });
  CubicSums sums = lanes.sums();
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
  // The longest length's first sample (from 0: a duty of lengths <= 0 keeps sample 0).
  std::size_t k_longest = 0;
  if (n) longest.value(k_longest);
  std::size_t k_buckling = 0, k_whirling = 0;
  out.checks[2] = buckling.judged(
      PartLimit::ScrewBuckling, n, dt, k_longest,
      [&](std::size_t k) { return sign * d.force_N[k]; }, length, k_buckling);
  out.checks[3] = whirling.judged(
      PartLimit::ScrewCriticalSpeed, n, dt, k_longest,
      [&](std::size_t k) { return std::abs(alpha * d.speed_m_s[k]); }, length, k_whirling);
  out.buckling_length_m = n ? length(k_buckling) : 0.0;
  out.whirling_length_m = n ? length(k_whirling) : 0.0;
  out.checks[4] = nut.judged(PartLimit::ScrewNutSpeed, dt);
  return out;
}

}  // namespace hdmm::selection
