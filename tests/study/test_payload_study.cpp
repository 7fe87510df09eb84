// The payload study on the reference duty: the affine fast path against direct RNEA, exact
// sensitivities against central differences, the force's affinity in the payload, the
// paper's unresolvable finite-difference step, and the regeneration policy.
#include <gtest/gtest.h>

#include "hdmm/dynamics/actuator_loads.hpp"
#include "hdmm/dynamics/rnea.hpp"
#include "hdmm/io/study_config.hpp"
#include "hdmm/study/payload_study.hpp"
#include "study/reference_study.hpp"

namespace hdmm::study {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

// f0 + m f1 equals the direct RNEA at the payload, to 1e-12 of the peak force.
TEST(PayloadStudy, AffineLoadsMatchDirectDynamics) {
  const double m = 137.0;
  const auto direct = actuatorLoads(ref().in.model, ref().motion, m);
  for (std::size_t a = 0; a < 3; ++a) {
    double peak = 0, worst = 0;
    for (std::size_t k = 0; k < direct.size(); ++k) {
      const double f = direct[k][static_cast<int>(a)];
      peak = std::max(peak, std::abs(f));
      worst = std::max(worst, std::abs(ref().loads.f0_N[a][k] + m * ref().loads.f1_N_kg[a][k] - f));
    }
    EXPECT_LT(worst, 1e-12 * peak) << "actuator " << a;
  }
}

// df/dm from dual-number RNEA does not depend on m (the force is affine in the payload), at
// every 50th sample, across the sweep 0..200 kg, to 1e-9 relative.
TEST(PayloadStudy, ForceSensitivityIsIndependentOfPayload) {
  const Model& model = ref().in.model;
  Data<Dual> data(model);
  for (std::size_t k = 0; k < ref().motion.samples.size(); k += 50) {
    const IkSample& s = ref().motion.samples[k];
    VectorA<double> first;
    for (double m : {0.0, 10.0, 70.0, 200.0}) {
      rnea<Dual>(model, data, s.q_m.cast<Dual>(), s.qd_m_s.cast<Dual>(), s.qdd_m_s2.cast<Dual>(),
                 Dual(m, Eigen::Matrix<double, 1, 1>(1.0)));
      VectorA<double> d(3);
      for (int a = 0; a < 3; ++a) d[a] = data.actuator_force[a].derivatives()[0];
      if (first.size() == 0) first = d;
      for (int a = 0; a < 3; ++a)
        ASSERT_NEAR(d[a], first[a], 1e-9 * std::max(1.0, std::abs(first[a]))) << "m " << m;
    }
  }
}

// Whether any sample changes power-flow direction, envelope flags, regime, or crosses the
// efficiency threshold between two runs: there the metrics are not differentiable in m.
bool sameBranches(const ActuatorRun<double>& a, const ActuatorRun<double>& b) {
  for (std::size_t k = 0; k < a.emla.size(); ++k)
    if (a.emla[k].flags != b.emla[k].flags || a.emla[k].regime != b.emla[k].regime ||
        (a.emla[k].load_power_W < 0) != (b.emla[k].load_power_W < 0) ||
        (a.emla[k].nut_speed_m_s * a.emla[k].motor_torque_N_m < 0) !=
            (b.emla[k].nut_speed_m_s * b.emla[k].motor_torque_N_m < 0) ||
        (a.emla[k].dc_power_W < 0) != (b.emla[k].dc_power_W < 0) ||
        a.metrics[k].efficiency_defined != b.metrics[k].efficiency_defined)
      return false;
  return true;
}

// Exact (dual) sensitivities of the summary metrics and time series against central
// differences with the automatic step, 1e-6 relative, wherever no sample switches branch
// inside the step. Relative to max(|d psi/dm|, 1e-4 |psi| per kg): below that scale (psi
// changes by less than 1 % over 100 kg) the central difference itself is rounding-limited.
TEST(PayloadStudy, ExactSensitivitiesMatchCentralDifferences) {
  int compared = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const emla::EmlaParams& p = ref().in.emlas[a];
    for (double m : {20.0, 100.0, 180.0}) {
      const double h = centralDifferenceStep_kg(m);
      const ActuatorRun<Dual> exact = runActuatorWithSensitivity(p, ref().loads, a, m);
      const ActuatorRun<double> up = runActuator<double>(p, ref().loads, a, m + h);
      const ActuatorRun<double> down = runActuator<double>(p, ref().loads, a, m - h);
      if (!sameBranches(up, down)) continue;
      const auto check = [&](const char* name, const Dual& e, double u, double d) {
        const double fd = (u - d) / (2 * h), ex = e.derivatives()[0];
        EXPECT_NEAR(ex, fd, 1e-6 * std::max(std::abs(fd), 1e-4 * std::abs(e.value())))
            << p.name << " m = " << m << " " << name;
        ++compared;
      };
      check("energy", exact.summary.energy_J, up.summary.energy_J, down.summary.energy_J);
      check("rms force", exact.summary.rms_force_N, up.summary.rms_force_N,
            down.summary.rms_force_N);
      check("mean efficiency", exact.summary.mean_efficiency_dc, up.summary.mean_efficiency_dc,
            down.summary.mean_efficiency_dc);
      if (up.summary.peak_force_sample == down.summary.peak_force_sample)
        check("peak force", exact.summary.peak_force_N, up.summary.peak_force_N,
              down.summary.peak_force_N);
      check("peak power", exact.summary.peak_power_W, up.summary.peak_power_W,
            down.summary.peak_power_W);
      // Time series: delivered power, force, battery power at every 100th sample.
      for (std::size_t k = 0; k < exact.metrics.size(); k += 100) {
        check("power", exact.metrics[k].power_W, up.metrics[k].power_W, down.metrics[k].power_W);
        check("battery power", exact.metrics[k].battery_power_W, up.metrics[k].battery_power_W,
              down.metrics[k].battery_power_W);
        check("energy", exact.metrics[k].energy_J, up.metrics[k].energy_J,
              down.metrics[k].energy_J);
        if (exact.metrics[k].efficiency_defined) {
          check("efficiency terminal", exact.metrics[k].efficiency_terminal,
                up.metrics[k].efficiency_terminal, down.metrics[k].efficiency_terminal);
          check("efficiency dc", exact.metrics[k].efficiency_dc, up.metrics[k].efficiency_dc,
                down.metrics[k].efficiency_dc);
        }
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

// The paper's step 2e-24 kg cannot be resolved at any payload above ~1e-8 kg: explained, not
// silently zero. At m = 0 the step is representable.
TEST(PayloadStudy, UnresolvableFiniteDifferenceStepIsExplained) {
  for (double m : {1e-7, 1.0, 100.0, 200.0}) {
    const std::string msg = finiteDifferenceStepProblem(m, 2e-24);
    EXPECT_NE(msg.find("not resolvable"), std::string::npos) << m;
    EXPECT_NE(msg.find("exact"), std::string::npos) << m;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  EXPECT_EQ(finiteDifferenceStepProblem(0.0, 2e-24), "");
  EXPECT_EQ(finiteDifferenceStepProblem(100.0, 0.01), "");
}

// With a brake resistor instead of regeneration the cycle energy grows by exactly the
// regenerated energy (trapezoidal integral of -min(P_dc, 0)), which is non-zero here.
TEST(PayloadStudy, RegenerationPolicyChangesTheEnergyByTheRegeneratedEnergy) {
  const emla::EmlaParams& p = ref().in.emlas[0];
  emla::EvaluationOptions no_regen;
  no_regen.regeneration_to_battery = false;
  const ActuatorRun<double> with = runActuator<double>(p, ref().loads, 0, 0.0);
  const ActuatorRun<double> without = runActuator<double>(p, ref().loads, 0, 0.0, no_regen);
  double regenerated = 0;
  const double dt = ref().loads.dt_s;
  for (std::size_t k = 0; k + 1 < with.emla.size(); ++k)
    regenerated +=
        0.5 * dt *
        (std::max(-with.emla[k].dc_power_W, 0.0) + std::max(-with.emla[k + 1].dc_power_W, 0.0));
  EXPECT_GT(regenerated, 100.0);  // J
  EXPECT_NEAR(without.summary.energy_J - with.summary.energy_J, regenerated, 1e-9 * regenerated);
}

}  // namespace
}  // namespace hdmm::study
