// A selected design's runnable config: written, loaded back by io::loadStudy (the route of
// `hdmm run`), it must hold the design's EMLAs bit for bit and its bodies to rounding, and the
// direct route on it (full RNEA with the loaded model, EMLA chain on the stored series) must give
// the candidate's numbers to 1e-12.
#include <gtest/gtest.h>

#include <fstream>

#include "hdmm/io/catalogue_config.hpp"
#include "hdmm/io/design_config.hpp"
#include "hdmm/io/study_config.hpp"
#include "select/small_catalogue.hpp"
#include "study/reference_study.hpp"
#include "support/temp_dir.hpp"

namespace hdmm::selection {
namespace {

const test::ReferenceStudy& ref() { return test::referenceStudy(); }

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

void expectSameEmla(const emla::EmlaParams& a, const emla::EmlaParams& b) {
  const auto gear = [](const emla::GearParams& x, const emla::GearParams& y) {
    EXPECT_EQ(x.ratio, y.ratio);
    EXPECT_EQ(x.efficiency_forward, y.efficiency_forward);
    EXPECT_EQ(x.efficiency_backward, y.efficiency_backward);
    EXPECT_EQ(x.inertia_kg_m2, y.inertia_kg_m2);
    EXPECT_EQ(x.viscous_N_m_s_rad, y.viscous_N_m_s_rad);
    EXPECT_EQ(x.stiffness_N_m_rad, y.stiffness_N_m_rad);
  };
  EXPECT_EQ(a.motor.pole_pairs, b.motor.pole_pairs);
  EXPECT_EQ(a.motor.stator_resistance_ohm, b.motor.stator_resistance_ohm);
  EXPECT_EQ(a.motor.d_inductance_H, b.motor.d_inductance_H);
  EXPECT_EQ(a.motor.q_inductance_H, b.motor.q_inductance_H);
  EXPECT_EQ(a.motor.pm_flux_linkage_Wb, b.motor.pm_flux_linkage_Wb);
  EXPECT_EQ(a.motor.rotor_inertia_kg_m2, b.motor.rotor_inertia_kg_m2);
  EXPECT_EQ(a.motor.viscous_friction_N_m_s_rad, b.motor.viscous_friction_N_m_s_rad);
  EXPECT_EQ(a.motor.rated_current_A, b.motor.rated_current_A);
  EXPECT_EQ(a.motor.peak_current_A, b.motor.peak_current_A);
  EXPECT_EQ(a.motor.max_speed_rad_s, b.motor.max_speed_rad_s);
  EXPECT_EQ(a.motor.hysteresis_W_s_rad, b.motor.hysteresis_W_s_rad);
  EXPECT_EQ(a.motor.eddy_W_s2_rad2, b.motor.eddy_W_s2_rad2);
  EXPECT_EQ(a.inverter.switching_frequency_Hz, b.inverter.switching_frequency_Hz);
  EXPECT_EQ(a.inverter.on_state_voltage_V, b.inverter.on_state_voltage_V);
  EXPECT_EQ(a.inverter.on_state_resistance_ohm, b.inverter.on_state_resistance_ohm);
  EXPECT_EQ(a.inverter.switching_energy_J, b.inverter.switching_energy_J);
  EXPECT_EQ(a.inverter.reference_voltage_V, b.inverter.reference_voltage_V);
  EXPECT_EQ(a.inverter.reference_current_A, b.inverter.reference_current_A);
  gear(a.planetary, b.planetary);
  gear(a.gearbox, b.gearbox);
  EXPECT_EQ(a.screw.lead_m, b.screw.lead_m);
  EXPECT_EQ(a.screw.efficiency_forward, b.screw.efficiency_forward);
  EXPECT_EQ(a.screw.efficiency_backward, b.screw.efficiency_backward);
  EXPECT_EQ(a.screw.inertia_kg_m2, b.screw.inertia_kg_m2);
  EXPECT_EQ(a.screw.translating_mass_kg, b.screw.translating_mass_kg);
  EXPECT_EQ(a.screw.viscous_N_s_m, b.screw.viscous_N_s_m);
  EXPECT_EQ(a.screw.stiffness_N_m_rad, b.screw.stiffness_N_m_rad);
  EXPECT_EQ(a.screw.axial_stiffness_N_m, b.screw.axial_stiffness_N_m);
  EXPECT_EQ(a.dc_bus_voltage_V, b.dc_bus_voltage_V);
}

void expectSameBody(const SpatialInertia<double>& loaded, const SpatialInertia<double>& design) {
  EXPECT_EQ(loaded.mass, design.mass);
  // The config holds the COM and the inertia about it; I_O is rebuilt from them.
  EXPECT_LE((loaded.h - design.h).norm(), 1e-14 * design.h.norm());
  EXPECT_LE((loaded.I_O - design.I_O).norm(), 1e-14 * design.I_O.norm());
}

TEST(DesignConfig, LoadsBackAsTheDesignAndReproducesItsNumbers) {
  const Catalogue small = io::loadCatalogue(std::string(HDMM_TEST_DATA_DIR) + "/catalogue/small");
  const SelectionProblem problem =
      selectionProblem(ref().in.model, ref().motion, ref().in.emlas, 200.0, 5000.0);
  // Not the reference parts: the tilt's motor on the lift, a ball screw on the tilt.
  const CandidateEvaluation c =
      evaluateCandidate(problem, small, {{1, 0, 0}, {0, 0, 1}, {2, 1, 1}});
  test::TempDir dir;
  const std::string file = (dir.path() / "design.yaml").string();
  {
    std::ofstream out(file);
    io::writeDesignConfig(out, test::referenceConfigPath(), io::designActuators(problem, c),
                          "a test design\nsecond line");
  }
  const io::StudyInputs in = io::loadStudy(file, {.trajectory = true, .emla = true});
  ASSERT_EQ(in.emlas.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(c.actuators[i].emla.name);
    expectSameEmla(in.emlas[i], c.actuators[i].emla);
    const Actuator& act = in.model.actuators[i];
    if (act.kind != ActuatorKind::Linear) {
      // The telescope's parts added to the boom's and the extension's source inertia.
      const DirectParts d = directParts(problem.slots[i], c.actuators[i].bodies);
      const int boom = in.model.joints[act.joint].parent;
      expectSameBody(in.model.inertias[boom], ref().in.model.inertias[boom] + d.host);
      expectSameBody(in.model.inertias[act.joint], ref().in.model.inertias[act.joint] + d.moving);
      continue;
    }
    expectSameBody(in.model.inertias[act.barrel_joint], c.actuators[i].bodies.barrel);
    expectSameBody(in.model.inertias[act.rod_joint], c.actuators[i].bodies.rod);
  }
  const auto direct = study::runActuatorsDirect<double>(
      in.model, ref().motion, in.emlas, 200.0, problem.emla_options, problem.metric_options);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(c.actuators[i].emla.name);
    EXPECT_LT(relative(direct[i].summary.energy_J, c.actuators[i].summary.energy_J), 1e-12);
    EXPECT_LT(relative(direct[i].summary.rms_force_N, c.actuators[i].summary.rms_force_N), 1e-12);
    EXPECT_LT(relative(direct[i].summary.peak_force_N, c.actuators[i].summary.peak_force_N), 1e-12);
  }
}

}  // namespace
}  // namespace hdmm::selection
