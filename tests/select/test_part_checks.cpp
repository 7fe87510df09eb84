// select/part_checks against the standard formulas worked by hand in each test, with the
// numbers written out: the beam eigenvalues against their characteristic equations, Euler's
// buckling load and the whirling speed of a 32 mm screw for every end condition (and against
// THK's rounded coefficients), the cubic-mean load, the L10 life in hours and the gearhead's
// torques on a four-step duty, and the scalings L10 ~ (C/F)^3 and w_cr ~ 1/L^2. Closed forms
// agree to 1e-12 relative; limits pass when met exactly and fail 1e-8 beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "hdmm/select/part_checks.hpp"

namespace hdmm::selection {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRel = 1e-12;
constexpr EndFixity kFixities[] = {EndFixity::FixedFree, EndFixity::PinnedPinned,
                                   EndFixity::FixedPinned, EndFixity::FixedFixed};

void expectRelative(double actual, double expected, double rel = kRel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

// A 32 x 10 ball screw class: root diameter 27.5 mm, lead 10 mm.
ScrewLimits screw32() {
  ScrewLimits s;
  s.nominal_diameter_m = 0.032;
  s.root_diameter_m = 0.0275;
  s.lead_m = 0.010;
  s.dynamic_load_rating_N = 85000;
  s.static_load_rating_N = 150000;
  s.max_speed_rad_s = 300;
  s.efficiency_forward = 0.9;
  s.efficiency_backward = 0.8;
  return s;
}

// I = pi d^4 / 64 for d = 27.5 mm.
constexpr double kI_m4 = 2.807376589429209e-08;

// Four steps sampled at dt = 0.1 s (50 samples, cycle 5 s):
//   step  samples  F (N)    v (m/s)  stroke (m)     quadrant
//   1     0-9      +20000   +0.05    0.30 -> 0.35   pushing out: motoring
//   2     10-29    +10000   -0.10    0.35 -> 0.15   lowered under a push: back-driven
//   3     30-39    -30000   +0.02    0.15 -> 0.17   pulled out: back-driven
//   4     40-49    +25000    0       0.17           holding
struct FourSteps {
  std::vector<double> force, speed, stroke;
  double dt = 0.1;
  ScrewDuty duty() const { return {force, speed, stroke, dt, 0.0}; }
};

FourSteps fourSteps(double force_scale = 1) {
  struct Step {
    int samples;
    double force, speed, stroke0;
  };
  const Step steps[] = {{10, 20000, 0.05, 0.30},
                        {20, 10000, -0.10, 0.35},
                        {10, -30000, 0.02, 0.15},
                        {10, 25000, 0, 0.17}};
  FourSteps d;
  for (const Step& s : steps)
    for (int j = 0; j < s.samples; ++j) {
      d.force.push_back(force_scale * s.force);
      d.speed.push_back(s.speed);
      d.stroke.push_back(s.stroke0 + s.speed * j * d.dt);
    }
  return d;
}

TEST(PartChecks, WhirlingEigenvaluesSolveTheBeamEquations) {
  const auto lambda = [](EndFixity f) { return whirlingEigenvalue(f); };
  const double l_ff = lambda(EndFixity::FixedFree), l_fp = lambda(EndFixity::FixedPinned);
  const double l_fx = lambda(EndFixity::FixedFixed);
  EXPECT_NEAR(std::cos(l_ff) * std::cosh(l_ff) + 1, 0, 1e-14 * std::cosh(l_ff));
  EXPECT_NEAR(std::tan(l_fp) - std::tanh(l_fp), 0, 1e-14);
  EXPECT_NEAR(std::cos(l_fx) * std::cosh(l_fx) - 1, 0, 1e-14 * std::cosh(l_fx));
  EXPECT_DOUBLE_EQ(lambda(EndFixity::PinnedPinned), kPi);
  // The first root of each (not a higher mode): the brackets of the first sign change.
  EXPECT_GT(l_ff, kPi / 2);
  EXPECT_LT(l_ff, kPi);
  EXPECT_GT(l_fp, kPi);
  EXPECT_LT(l_fp, 1.5 * kPi);
  EXPECT_GT(l_fx, 1.5 * kPi);
  EXPECT_LT(l_fx, 2 * kPi);
  // THK's lambda_1 = 1.875, 3.142, 3.927, 4.73, within half a unit of their last digit.
  EXPECT_NEAR(l_ff, 1.875, 5e-4);
  EXPECT_NEAR(lambda(EndFixity::PinnedPinned), 3.142, 5e-4);
  EXPECT_NEAR(l_fp, 3.927, 5e-4);
  EXPECT_NEAR(l_fx, 4.73, 5e-3);
}

TEST(PartChecks, EulerLengthFactorsAreTheMakersMountingFactors) {
  // 1 / K^2 = THK's eta_1: 0.25, 1, 2, 4.
  const double eta1[] = {0.25, 1, 2, 4};
  for (int i = 0; i < 4; ++i) {
    const double k = eulerLengthFactor(kFixities[i]);
    EXPECT_NEAR(1 / (k * k), eta1[i], 1e-15) << endFixityName(kFixities[i]);
  }
}

TEST(PartChecks, BucklingLoadOf32mmScrewForEachFixityByHand) {
  const ScrewLimits s = screw32();
  ScrewMounting m;  // E = 210 GPa
  const double L = 1.2;
  // I = pi 0.0275^4 / 64 = 2.80738e-8 m^4; F_cr = pi^2 E I / (K L)^2.
  expectRelative(kPi * std::pow(0.0275, 4) / 64, kI_m4);
  const double K[] = {2.0, 1.0, 1 / std::sqrt(2.0), 0.5};
  const double written_N[] = {10101.76, 40407.06, 80814.11, 161628.23};
  for (int i = 0; i < 4; ++i) {
    m.buckling_fixity = kFixities[i];
    const double f = eulerBucklingLoad_N(s, m, L);
    expectRelative(f, kPi * kPi * 210e9 * kI_m4 / ((K[i] * L) * (K[i] * L)));
    EXPECT_NEAR(f, written_N[i], 0.005) << endFixityName(kFixities[i]);
  }
  // 1 / L^2: twice the length, a quarter of the load.
  m.buckling_fixity = EndFixity::FixedPinned;
  expectRelative(eulerBucklingLoad_N(s, m, 2 * L), eulerBucklingLoad_N(s, m, L) / 4);
}

TEST(PartChecks, CriticalSpeedOf32mmScrewForEachArrangementByHand) {
  const ScrewLimits s = screw32();
  ScrewMounting m;  // E = 210 GPa, rho = 7850 kg/m^3
  const double L = 1.2;
  // sqrt(E I / (rho A)) = (d/4) sqrt(E / rho) for a round section (I / A = d^2 / 16).
  const double beam = 0.0275 / 4 * std::sqrt(210e9 / 7850);
  const double lambda[] = {1.8751040687119612, kPi, 3.9266023120479188, 4.7300407448627040};
  const double written_rad_s[] = {86.823199, 243.716411, 380.731549, 552.477751};
  for (int i = 0; i < 4; ++i) {
    m.whirling_support = kFixities[i];
    const double w = criticalSpeed_rad_s(s, m, L);
    expectRelative(w, lambda[i] * lambda[i] / (L * L) * beam);
    EXPECT_NEAR(w, written_rad_s[i], 5e-7) << endFixityName(kFixities[i]);
  }
}

TEST(PartChecks, CriticalSpeedMatchesThkCoefficients) {
  // THK: N1 = lambda_2 d1 / lb^2 1e7 min^-1 (d1, lb in mm; E = 206 GPa, 7.85e-6 kg/mm^3, the
  // 0.8 included), lambda_2 = 3.4, 9.7, 15.1, 21.9: ours within half a unit of its last digit.
  const ScrewLimits s = screw32();
  ScrewMounting m;
  m.youngs_modulus_Pa = 206e9;
  const double L = 1.2, lambda2[] = {3.4, 9.7, 15.1, 21.9};
  for (int i = 0; i < 4; ++i) {
    m.whirling_support = kFixities[i];
    const double rpm = 0.8 * criticalSpeed_rad_s(s, m, L) * 60 / (2 * kPi);
    EXPECT_NEAR(rpm / (27.5 / (1200.0 * 1200.0) * 1e7), lambda2[i], 0.05)
        << endFixityName(kFixities[i]);
  }
}

TEST(PartChecks, CriticalSpeedScalesAsInverseSquareOfLength) {
  const ScrewLimits s = screw32();
  ScrewMounting m;
  for (const EndFixity f : kFixities) {
    m.whirling_support = f;
    expectRelative(criticalSpeed_rad_s(s, m, 0.7), 4 * criticalSpeed_rad_s(s, m, 1.4));
    expectRelative(criticalSpeed_rad_s(s, m, 0.7), 9 * criticalSpeed_rad_s(s, m, 2.1));
  }
}

TEST(PartChecks, ScrewTorqueInEachQuadrantByHand) {
  ScrewLimits s = screw32();
  const double k = 0.01 / (2 * kPi);                                         // lead / (2 pi)
  expectRelative(screwShaftTorque_N_m(s, 20000, 0.05), 20000 * k / 0.9);     // motoring
  expectRelative(screwShaftTorque_N_m(s, -20000, -0.05), -20000 * k / 0.9);  // motoring
  expectRelative(screwShaftTorque_N_m(s, 10000, -0.1), 10000 * k * 0.8);     // back-driven
  expectRelative(screwShaftTorque_N_m(s, 25000, 0), 25000 * k * 0.8);        // holding
  expectRelative(screwShaftSpeed_rad_s(s, 0.1), 2 * kPi * 0.1 / 0.01);
  s.efficiency_backward = -0.2;  // self-locking: holds by itself, and must be driven back
  EXPECT_EQ(screwShaftTorque_N_m(s, 25000, 0), 0.0);
  expectRelative(screwShaftTorque_N_m(s, 10000, -0.1), -0.2 * 10000 * k);
}

TEST(PartChecks, ScrewLifeOfFourStepDutyByHand) {
  const FourSteps d = fourSteps();
  const ScrewCheck c = checkScrew(screw32(), ScrewMounting{}, d.duty(), 5000);
  // The screw turns at w = 2 pi v / lead, so the lead cancels in F_m:
  //   sum |F|^3 |v| t = 20000^3 0.05 1 + 10000^3 0.1 2 + 30000^3 0.02 1 + 0 = 1.14e12
  //   sum |v| t = 0.05 + 0.2 + 0.02 = 0.27 m, i.e. 27 revolutions of the 10 mm lead
  const double f_m = std::cbrt(1.14e12 / 0.27);
  expectRelative(c.cubic_mean_load_N, f_m);
  EXPECT_NEAR(f_m, 16162.69, 0.005);
  expectRelative(c.revolutions_per_cycle, 27);
  expectRelative(c.cycle_time_s, 5);
  // L10 = (85000 / F_m)^3 1e6 rev; hours: L10 / 27 rev per cycle x 5 s per cycle / 3600.
  const double l10 = std::pow(85000 / f_m, 3) * 1e6;
  expectRelative(c.life_revolutions, l10);
  expectRelative(c.life_h, l10 / 27 * 5 / 3600);
  EXPECT_NEAR(c.life_h, 7482.030, 5e-4);
  const PartCheck& life = c.check(PartLimit::ScrewLife);
  EXPECT_EQ(life.limit, PartLimit::ScrewLife);
  EXPECT_TRUE(life.pass);
  EXPECT_EQ(life.required, 5000);
  expectRelative(life.available, c.life_h);
  expectRelative(life.utilisation_percent, 100 * 5000 / c.life_h);
  EXPECT_TRUE(std::isnan(life.first_failure_t_s));
  // A cycle with pauses: the same revolutions over 10 s, twice the hours.
  ScrewDuty paused = d.duty();
  paused.cycle_time_s = 10;
  expectRelative(checkScrew(screw32(), ScrewMounting{}, paused, 5000).life_h, 2 * c.life_h);
}

TEST(PartChecks, LifeScalesAsCubeOfLoad) {
  const FourSteps d1 = fourSteps(1), d2 = fourSteps(2);
  const ScrewCheck c1 = checkScrew(screw32(), ScrewMounting{}, d1.duty(), 5000);
  const ScrewCheck c2 = checkScrew(screw32(), ScrewMounting{}, d2.duty(), 5000);
  expectRelative(c2.cubic_mean_load_N, 2 * c1.cubic_mean_load_N);
  expectRelative(c2.revolutions_per_cycle, c1.revolutions_per_cycle);
  expectRelative(c2.life_h, c1.life_h / 8);
  ScrewLimits twice = screw32();
  twice.dynamic_load_rating_N *= 2;
  expectRelative(checkScrew(twice, ScrewMounting{}, d2.duty(), 5000).life_h, c1.life_h);
}

TEST(PartChecks, LifePassesAtItsLimitAndFailsBeyondWhenItsBudgetIsUsedUp) {
  const FourSteps d = fourSteps();
  const double life_h = checkScrew(screw32(), ScrewMounting{}, d.duty(), 0).life_h;
  const ScrewCheck at = checkScrew(screw32(), ScrewMounting{}, d.duty(), life_h);
  EXPECT_TRUE(at.check(PartLimit::ScrewLife).pass);
  EXPECT_NEAR(at.check(PartLimit::ScrewLife).utilisation_percent, 100, 1e-10);
  EXPECT_FALSE(checkScrew(screw32(), ScrewMounting{}, d.duty(), life_h * (1 + 1e-8))
                   .check(PartLimit::ScrewLife)
                   .pass);
  // Requiring 1.2 times the life allows 1/1.2 of the cycle's damage sum |F|^3 |v| dt
  // (1.14e12): 0.95e12. Steps 1 and 2 use 0.4e12 + 0.2e12; step 3 adds 0.054e12 a sample,
  // so its 7th sample (k = 36) passes 0.95e12 (0.978e12; 0.924e12 after the 6th).
  const PartCheck fail =
      checkScrew(screw32(), ScrewMounting{}, d.duty(), 1.2 * life_h).check(PartLimit::ScrewLife);
  EXPECT_FALSE(fail.pass);
  expectRelative(fail.utilisation_percent, 120);
  EXPECT_DOUBLE_EQ(fail.first_failure_t_s, 36 * 0.1);
}

TEST(PartChecks, StaticLoadPassesAtC0aOverS0AndFailsBeyond) {
  const FourSteps d = fourSteps();
  ScrewLimits s = screw32();
  s.static_load_rating_N = 2 * 30000;  // s0 = 2 (default) times max |F| = 30 kN (k = 30)
  const PartCheck at =
      checkScrew(s, ScrewMounting{}, d.duty(), 0).check(PartLimit::ScrewStaticLoad);
  EXPECT_TRUE(at.pass);
  EXPECT_EQ(at.required, 30000);
  EXPECT_EQ(at.available, 30000);
  EXPECT_EQ(at.utilisation_percent, 100);
  EXPECT_DOUBLE_EQ(at.required_t_s, 30 * 0.1);
  s.static_load_rating_N *= 1 - 1e-8;
  const PartCheck beyond =
      checkScrew(s, ScrewMounting{}, d.duty(), 0).check(PartLimit::ScrewStaticLoad);
  EXPECT_FALSE(beyond.pass);
  EXPECT_DOUBLE_EQ(beyond.first_failure_t_s, 30 * 0.1);
}

ScrewMounting actuatorMounting() {
  ScrewMounting m;
  m.unsupported_length_at_zero_stroke_m = 0.5;  // L = 0.5 m + stroke
  m.buckling_fixity = EndFixity::FixedPinned;
  m.whirling_support = EndFixity::FixedFree;
  return m;
}

TEST(PartChecks, BucklingBindsWhereForceTimesLengthSquaredIsLargest) {
  const FourSteps d = fourSteps();
  ScrewMounting m = actuatorMounting();
  // Allowed 0.5 pi^2 E I / (L / sqrt 2)^2 = pi^2 E I / L^2 (fixed-pinned, fraction 0.5); the
  // utilisation goes as F L^2 over the pushing samples: step 1's last (k = 9, stroke 0.345,
  // L = 0.845): 20000 0.845^2 = 14280; step 2's first (L = 0.85): 10000 0.85^2 = 7225; the
  // largest force, 25 kN held at L = 0.67: 25000 0.67^2 = 11222. Step 1's last binds.
  const ScrewCheck c = checkScrew(screw32(), m, d.duty(), 0);
  const PartCheck& b = c.check(PartLimit::ScrewBuckling);
  const double allowed = kPi * kPi * 210e9 * kI_m4 / (0.845 * 0.845);
  EXPECT_TRUE(b.pass);
  EXPECT_EQ(b.required, 20000);
  expectRelative(b.available, allowed);
  EXPECT_NEAR(b.available, 81490.37, 0.005);
  EXPECT_DOUBLE_EQ(b.required_t_s, 9 * 0.1);
  expectRelative(c.buckling_length_m, 0.845);
  // Pulling compresses instead: only step 3 (30 kN), binding at its last sample (L = 0.668).
  m.pull_compresses = true;
  const ScrewCheck pulled = checkScrew(screw32(), m, d.duty(), 0);
  EXPECT_EQ(pulled.check(PartLimit::ScrewBuckling).required, 30000);
  EXPECT_DOUBLE_EQ(pulled.check(PartLimit::ScrewBuckling).required_t_s, 39 * 0.1);
  expectRelative(pulled.buckling_length_m, 0.668);
  // At the limit, and 1e-8 beyond, where only the binding sample fails.
  m.pull_compresses = false;
  m.buckling_fraction = 0.5 * 20000 / allowed;
  EXPECT_TRUE(checkScrew(screw32(), m, d.duty(), 0).check(PartLimit::ScrewBuckling).pass);
  m.buckling_fraction *= 1 - 1e-8;
  const PartCheck beyond = checkScrew(screw32(), m, d.duty(), 0).check(PartLimit::ScrewBuckling);
  EXPECT_FALSE(beyond.pass);
  EXPECT_DOUBLE_EQ(beyond.first_failure_t_s, 9 * 0.1);
}

TEST(PartChecks, CriticalSpeedAndNutSpeedOnTheDutyByHand) {
  const FourSteps d = fourSteps();
  const ScrewMounting m = actuatorMounting();
  // w = 2 pi |v| / lead: 10 pi, 20 pi, 4 pi, 0 rad/s; utilisation as w L^2: step 2's first
  // sample (k = 10, L = 0.85) 20 pi 0.7225 = 45.4 beats step 1's last (10 pi 0.714 = 22.4).
  const ScrewCheck c = checkScrew(screw32(), m, d.duty(), 0);
  const PartCheck& w = c.check(PartLimit::ScrewCriticalSpeed);
  const double w_cr = 1.8751040687119612 * 1.8751040687119612 / (0.85 * 0.85) * 0.0275 / 4 *
                      std::sqrt(210e9 / 7850);
  expectRelative(w.required, 20 * kPi);
  expectRelative(w.available, 0.8 * w_cr);
  EXPECT_NEAR(w.available, 138.4364, 5e-5);
  EXPECT_DOUBLE_EQ(w.required_t_s, 10 * 0.1);
  expectRelative(c.whirling_length_m, 0.85);
  EXPECT_TRUE(w.pass);
  const PartCheck& nut = c.check(PartLimit::ScrewNutSpeed);
  expectRelative(nut.required, 20 * kPi);
  EXPECT_EQ(nut.available, 300);
  EXPECT_TRUE(nut.pass);
  // The binding limit of the screw is its highest utilisation: buckling 24.5 %, whirling
  // 45.4 %, nut 20.9 %, static 40 %, life 0.
  EXPECT_EQ(c.binding().limit, PartLimit::ScrewCriticalSpeed);
  EXPECT_TRUE(c.pass());
}

TEST(PartChecks, ScrewThatNeverTurnsHasUnboundedLife) {
  const std::vector<double> f = {10000, 20000}, v = {0, 0}, s = {0.1, 0.1};
  const ScrewCheck c = checkScrew(screw32(), ScrewMounting{}, {f, v, s, 1.0, 0.0}, 20000);
  EXPECT_EQ(c.revolutions_per_cycle, 0);
  EXPECT_EQ(c.life_h, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(c.check(PartLimit::ScrewLife).pass);
  EXPECT_EQ(c.check(PartLimit::ScrewLife).utilisation_percent, 0);
  // F_m by time weights: ((1e12 + 8e12) / 2)^(1/3).
  expectRelative(c.cubic_mean_load_N, std::cbrt(4.5e12));
}

GearheadLimits gearhead(double t2n, double t2b) {
  return {5, t2n, t2b, 400};  // ratio 5, n1Max 400 rad/s
}

TEST(PartChecks, GearheadOnTheFourStepDutyByHand) {
  const FourSteps d = fourSteps();
  const ScrewLimits s = screw32();
  // Output torque T = F lead / (2 pi eta_f) motoring, F lead eta_b / (2 pi) otherwise:
  const double k = 0.01 / (2 * kPi);
  const double t[] = {20000 * k / 0.9, 10000 * k * 0.8, 30000 * k * 0.8, 25000 * k * 0.8};
  const double w[] = {10 * kPi, 20 * kPi, 4 * kPi, 0};  // screw shaft, rad/s
  const double dur[] = {1, 2, 1, 1};
  EXPECT_NEAR(t[2], 38.1972, 5e-5);  // the peak, step 3 (k = 30)
  double cubes = 0, weights = 0;
  for (int i = 0; i < 4; ++i) cubes += t[i] * t[i] * t[i] * w[i] * dur[i], weights += w[i] * dur[i];
  const double mean = std::cbrt(cubes / weights);
  EXPECT_NEAR(mean, 24.01498, 5e-6);

  // T2B 36 N m fails from k = 30; T2N 0.95 of the mean fails when step 3 passes the budget
  // 0.95^3 cubes: steps 1 and 2 use 59.154 % + 11.040 %, each sample of step 3 2.981 %, so its
  // 6th (k = 35) passes 85.74 % (88.07 %; 85.09 % after the 5th).
  const double step_share[] = {t[0] * t[0] * t[0] * w[0] * dur[0] / cubes,
                               t[1] * t[1] * t[1] * w[1] * dur[1] / cubes,
                               t[2] * t[2] * t[2] * w[2] * 0.1 / cubes};
  EXPECT_LT(step_share[0] + step_share[1] + 5 * step_share[2], 0.95 * 0.95 * 0.95);
  EXPECT_GT(step_share[0] + step_share[1] + 6 * step_share[2], 0.95 * 0.95 * 0.95);
  const GearheadCheck c = checkGearhead(gearhead(0.95 * mean, 36), s, d.duty());
  const PartCheck& peak = c.check(PartLimit::GearheadPeakTorque);
  expectRelative(peak.required, t[2]);
  EXPECT_EQ(peak.available, 36);
  EXPECT_FALSE(peak.pass);
  EXPECT_DOUBLE_EQ(peak.required_t_s, 30 * 0.1);
  EXPECT_DOUBLE_EQ(peak.first_failure_t_s, 30 * 0.1);
  const PartCheck& rated = c.check(PartLimit::GearheadRatedTorque);
  expectRelative(rated.required, mean);
  expectRelative(c.cubic_mean_torque_N_m, mean);
  EXPECT_FALSE(rated.pass);
  expectRelative(rated.utilisation_percent, 100 / 0.95);
  EXPECT_DOUBLE_EQ(rated.first_failure_t_s, 35 * 0.1);
  const PartCheck& speed = c.check(PartLimit::GearheadInputSpeed);
  expectRelative(speed.required, 5 * 20 * kPi);  // 314.16 rad/s in step 2 (k = 10)
  EXPECT_DOUBLE_EQ(speed.required_t_s, 10 * 0.1);
  EXPECT_TRUE(speed.pass);
  EXPECT_FALSE(c.pass());
  EXPECT_EQ(c.binding().limit, PartLimit::GearheadPeakTorque);  // 106.1 % against 105.3 %
}

TEST(PartChecks, GearheadFromTorqueSeriesEqualsTheScrewRoute) {
  const FourSteps d = fourSteps();
  const ScrewLimits s = screw32();
  std::vector<double> torque, speed;
  for (std::size_t k = 0; k < d.force.size(); ++k) {
    torque.push_back(screwShaftTorque_N_m(s, d.force[k], d.speed[k]));
    speed.push_back(screwShaftSpeed_rad_s(s, d.speed[k]));
  }
  const GearheadLimits g = gearhead(25, 40);
  const GearheadCheck a = checkGearhead(g, s, d.duty());
  const GearheadCheck b = checkGearhead(g, {torque, speed, d.dt});
  for (std::size_t i = 0; i < a.checks.size(); ++i) {
    expectRelative(b.checks[i].required, a.checks[i].required);
    EXPECT_EQ(b.checks[i].pass, a.checks[i].pass);
    EXPECT_EQ(b.checks[i].required_t_s, a.checks[i].required_t_s);
  }
  // At the limit and 1e-8 beyond.
  EXPECT_TRUE(checkGearhead(gearhead(25, a.peak_torque_N_m), s, d.duty())
                  .check(PartLimit::GearheadPeakTorque)
                  .pass);
  EXPECT_FALSE(checkGearhead(gearhead(25, a.peak_torque_N_m * (1 - 1e-8)), s, d.duty())
                   .check(PartLimit::GearheadPeakTorque)
                   .pass);
}

TEST(PartChecks, GearheadThatNeverTurnsTakesTheTimeMean) {
  const std::vector<double> torque = {10, 20}, speed = {0, 0};
  const GearheadCheck c = checkGearhead(gearhead(16, 30), {torque, speed, 0.5});
  // ((10^3 + 20^3) / 2)^(1/3) = 4500^(1/3) = 16.5096 > 16: fails once the budget 16^3 x 1 s
  // is used up, at the second sample (1000 0.5 + 8000 0.5 = 4500 > 4096; 500 before).
  expectRelative(c.cubic_mean_torque_N_m, std::cbrt(4500.0));
  EXPECT_FALSE(c.check(PartLimit::GearheadRatedTorque).pass);
  EXPECT_EQ(c.check(PartLimit::GearheadRatedTorque).first_failure_t_s, 0.5);
}

TEST(PartChecks, NamesKeysAndUnits) {
  EXPECT_STREQ(partLimitName(PartLimit::ScrewLife), "screw L10 life");
  EXPECT_STREQ(partLimitKey(PartLimit::ScrewLife), "screw_l10_life");
  EXPECT_STREQ(partLimitUnit(PartLimit::ScrewLife), "h");
  EXPECT_STREQ(partLimitName(PartLimit::ScrewBuckling), "screw buckling");
  EXPECT_STREQ(partLimitName(PartLimit::ScrewCriticalSpeed), "screw critical speed");
  EXPECT_STREQ(partLimitName(PartLimit::GearheadPeakTorque), "gearhead peak torque");
  EXPECT_STREQ(partLimitName(PartLimit::GearheadRatedTorque), "gearhead rated torque");
  EXPECT_STREQ(partLimitName(PartLimit::GearheadInputSpeed), "gearhead input speed");
  EXPECT_STREQ(partLimitUnit(PartLimit::GearheadInputSpeed), "rad_s");
  EXPECT_STREQ(endFixityName(EndFixity::FixedPinned), "fixed-pinned");
}

// The checks stream the duty eight samples per step. A plain loop over the samples, written here
// from the formulas, must find the same values, binding samples and first failures on random
// duties of every length around the blocks' (1 to 17 samples, and 1,001), with capacities set
// so that every check fails part-way.
struct PlainPeak {
  double peak = 0;
  std::size_t at = 0;
  double first = std::numeric_limits<double>::quiet_NaN();
  void add(std::size_t k, double x, double bound, double dt) {
    if (x > peak) peak = x, at = k;
    if (std::isnan(first) && !(x <= bound * (1 + 1e-9))) first = static_cast<double>(k) * dt;
  }
};

// The same peak, at the same sample, and the same first failure (or none).
void expectSameAsPlain(const PartCheck& p, const PlainPeak& plain, double dt) {
  SCOPED_TRACE(partLimitName(p.limit));
  EXPECT_EQ(p.required, plain.peak);
  EXPECT_EQ(p.required_t_s, static_cast<double>(plain.at) * dt);
  if (std::isnan(plain.first))
    EXPECT_TRUE(std::isnan(p.first_failure_t_s));
  else
    EXPECT_EQ(p.first_failure_t_s, plain.first);
}

TEST(PartChecks, StreamedChecksEqualAPlainLoopOnRandomDutiesOfAnyLength) {
  std::uint64_t state = 12345;
  const auto uniform = [&state](double lo, double hi) {  // a 64-bit LCG: the same on any system
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  std::vector<std::size_t> lengths = {1001};
  for (std::size_t n = 1; n <= 17; ++n) lengths.push_back(n);
  for (const std::size_t n : lengths) {
    SCOPED_TRACE(n);
    std::vector<double> force(n), speed(n), stroke(n);
    for (std::size_t k = 0; k < n; ++k)
      force[k] = uniform(-40000, 40000), speed[k] = uniform(-0.2, 0.2), stroke[k] = uniform(0, 0.6);
    const double dt = 0.01;
    const ScrewDuty duty{force, speed, stroke, dt, 0.0};
    ScrewLimits s = screw32();
    s.static_load_rating_N = 2 * 30000;  // C0a / s0 = 30 kN: fails where |F| > 30 kN
    s.max_speed_rad_s = 80;              // 2 pi 0.2 / 0.01 = 126 rad/s at most
    ScrewMounting m = actuatorMounting();
    const double alpha = 2 * kPi / s.lead_m;
    const double buckling_1m = m.buckling_fraction * eulerBucklingLoad_N(s, m, 1.0);
    const double whirling_1m = m.critical_speed_fraction * criticalSpeed_rad_s(s, m, 1.0);
    // The plain loop.
    PlainPeak static_load, nut;
    double cubes = 0, weights = 0, worst_b = -1, worst_w = -1;
    std::size_t at_b = 0, at_w = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double f = force[k], w = std::abs(alpha * speed[k]),
                   l = m.unsupportedLength_m(stroke[k]);
      cubes += std::abs(f) * f * f * w * dt, weights += w * dt;
      static_load.add(k, std::abs(f), 30000, dt);
      nut.add(k, w, 80, dt);
      if (f > 0 && f * l * l / buckling_1m > worst_b) worst_b = f * l * l / buckling_1m, at_b = k;
      if (w > 0 && w * l * l / whirling_1m > worst_w) worst_w = w * l * l / whirling_1m, at_w = k;
    }
    const double f_m = std::cbrt(cubes / weights);
    const double life_h = std::pow(s.dynamic_load_rating_N / f_m, 3) * 1e6 / (weights / (2 * kPi)) *
                          (static_cast<double>(n) * dt) / 3600;
    // Ask for twice the life: it fails where the damage passes half the cycle's.
    const ScrewCheck c = checkScrew(s, m, duty, 2 * life_h);
    expectRelative(c.cubic_mean_load_N, f_m);
    expectRelative(c.life_h, life_h);
    double used = 0, life_first = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < n && std::isnan(life_first); ++k) {
      used += std::abs(force[k]) * force[k] * force[k] * std::abs(alpha * speed[k]) * dt;
      if (used > cubes / 2) life_first = static_cast<double>(k) * dt;
    }
    const PartCheck& life = c.check(PartLimit::ScrewLife);
    EXPECT_FALSE(life.pass);
    EXPECT_EQ(life.first_failure_t_s, life_first);
    expectSameAsPlain(c.check(PartLimit::ScrewStaticLoad), static_load, dt);
    expectSameAsPlain(c.check(PartLimit::ScrewNutSpeed), nut, dt);
    if (worst_b >= 0) {
      EXPECT_EQ(c.check(PartLimit::ScrewBuckling).required, force[at_b]);
      EXPECT_EQ(c.check(PartLimit::ScrewBuckling).required_t_s, static_cast<double>(at_b) * dt);
    }
    EXPECT_EQ(c.check(PartLimit::ScrewCriticalSpeed).required, std::abs(alpha * speed[at_w]));
    EXPECT_EQ(c.check(PartLimit::ScrewCriticalSpeed).required_t_s, static_cast<double>(at_w) * dt);

    // The gearhead on the same duty: its torque by the screw stage's rule, quadrant by quadrant.
    PlainPeak torque_peak, input;
    double t_cubes = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = screwShaftTorque_N_m(s, force[k], speed[k]), w = alpha * speed[k];
      torque_peak.add(k, std::abs(t), 400, dt);
      input.add(k, std::abs(10 * w), 900, dt);
      t_cubes += std::abs(t) * t * t * std::abs(w) * dt;
    }
    GearheadLimits g;
    g.ratio = 10, g.rated_output_torque_N_m = 100, g.peak_output_torque_N_m = 400;
    g.max_input_speed_rad_s = 900;
    const GearheadCheck gc = checkGearhead(g, s, duty);
    expectRelative(gc.cubic_mean_torque_N_m, std::cbrt(t_cubes / weights));
    expectSameAsPlain(gc.check(PartLimit::GearheadPeakTorque), torque_peak, dt);
    expectSameAsPlain(gc.check(PartLimit::GearheadInputSpeed), input, dt);
  }
}

}  // namespace
}  // namespace hdmm::selection
