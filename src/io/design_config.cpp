#include "hdmm/io/design_config.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace hdmm::io {
namespace {

YAML::Node inertial(const SpatialInertia<double>& body, const YAML::Node& kept) {
  YAML::Node n = kept;  // keeps frame_offset_m of a rod
  const Eigen::Vector3d c = body.com();
  const Eigen::Matrix3d cx = skew<double>(c);
  const Eigen::Matrix3d I_C = body.I_O + body.mass * cx * cx;  // the inverse of I_O = I_C - m cx cx
  n["mass_kg"] = body.mass;
  YAML::Node com;
  for (int i = 0; i < 3; ++i) com.push_back(c[i]);
  com.SetStyle(YAML::EmitterStyle::Flow);
  n["com_m"] = com;
  YAML::Node I;
  I["xx"] = I_C(0, 0);
  I["yy"] = I_C(1, 1);
  I["zz"] = I_C(2, 2);
  I["xy"] = I_C(0, 1);
  I["xz"] = I_C(0, 2);
  I["yz"] = I_C(1, 2);
  I.SetStyle(YAML::EmitterStyle::Flow);
  n["inertia_kg_m2"] = I;
  return n;
}

YAML::Node flow() {
  YAML::Node n(YAML::NodeType::Map);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node gear(const emla::GearParams& g) {
  YAML::Node n = flow();
  n["ratio"] = g.ratio;
  n["efficiency_forward"] = g.efficiency_forward;
  n["efficiency_backward"] = g.efficiency_backward;
  n["inertia_kg_m2"] = g.inertia_kg_m2;
  n["viscous_N_m_s_rad"] = g.viscous_N_m_s_rad;
  n["stiffness_N_m_rad"] = g.stiffness_N_m_rad;
  return n;
}

YAML::Node emlaNode(const emla::EmlaParams& p) {
  YAML::Node n;
  YAML::Node m = flow();
  m["pole_pairs"] = p.motor.pole_pairs;
  m["stator_resistance_ohm"] = p.motor.stator_resistance_ohm;
  m["d_inductance_H"] = p.motor.d_inductance_H;
  m["q_inductance_H"] = p.motor.q_inductance_H;
  m["pm_flux_linkage_Wb"] = p.motor.pm_flux_linkage_Wb;
  m["rotor_inertia_kg_m2"] = p.motor.rotor_inertia_kg_m2;
  m["viscous_friction_N_m_s_rad"] = p.motor.viscous_friction_N_m_s_rad;
  m["rated_current_A"] = p.motor.rated_current_A;
  m["peak_current_A"] = p.motor.peak_current_A;
  m["max_speed_rad_s"] = p.motor.max_speed_rad_s;
  YAML::Node fe = flow();
  fe["hysteresis_W_s_rad"] = p.motor.hysteresis_W_s_rad;
  fe["eddy_W_s2_rad2"] = p.motor.eddy_W_s2_rad2;
  m["iron_loss"] = fe;
  n["motor"] = m;
  YAML::Node inv = flow();
  inv["switching_frequency_Hz"] = p.inverter.switching_frequency_Hz;
  inv["on_state_voltage_V"] = p.inverter.on_state_voltage_V;
  inv["on_state_resistance_ohm"] = p.inverter.on_state_resistance_ohm;
  inv["switching_energy_J"] = p.inverter.switching_energy_J;
  inv["reference_voltage_V"] = p.inverter.reference_voltage_V;
  inv["reference_current_A"] = p.inverter.reference_current_A;
  n["inverter"] = inv;
  n["planetary"] = gear(p.planetary);
  n["gearbox"] = gear(p.gearbox);
  YAML::Node s = flow();
  s["lead_m"] = p.screw.lead_m;
  s["efficiency_forward"] = p.screw.efficiency_forward;
  s["efficiency_backward"] = p.screw.efficiency_backward;
  s["inertia_kg_m2"] = p.screw.inertia_kg_m2;
  s["translating_mass_kg"] = p.screw.translating_mass_kg;
  s["viscous_N_s_m"] = p.screw.viscous_N_s_m;
  s["stiffness_N_m_rad"] = p.screw.stiffness_N_m_rad;
  s["axial_stiffness_N_m"] = p.screw.axial_stiffness_N_m;
  n["screw"] = s;
  return n;
}

}  // namespace

std::vector<DesignActuator> designActuators(const selection::SelectionProblem& P,
                                            const selection::CandidateEvaluation& c) {
  if (c.actuators.size() != P.slots.size())
    throw std::invalid_argument("designActuators: one evaluation per actuator expected");
  std::vector<DesignActuator> out;
  for (std::size_t i = 0; i < c.actuators.size(); ++i) {
    const selection::ActuatorEvaluation& a = c.actuators[i];
    const selection::ActuatorSlot& slot = P.slots[i];
    DesignActuator d{a.emla.name, a.linear, a.bodies.barrel, a.bodies.rod, {}, {}, a.emla};
    if (!a.linear) {
      const selection::DirectParts parts = selection::directParts(slot, a.bodies);
      const Joint& joint = P.model->joints[static_cast<std::size_t>(
          P.model->actuators[static_cast<std::size_t>(slot.actuator)].joint)];
      d.barrel = parts.host;
      d.rod = parts.moving;
      if (joint.parent > 0)
        d.host_body = P.model->body_names[static_cast<std::size_t>(joint.parent)];
      d.moving_body = joint.name;
    }
    out.push_back(std::move(d));
  }
  return out;
}

void writeDesignConfig(std::ostream& out, const std::string& source,
                       const std::vector<DesignActuator>& actuators, const std::string& header) {
  YAML::Node root = YAML::LoadFile(source);
  YAML::Node machine_actuators = root["machine"]["actuators"];
  YAML::Node emlas = root["emla"]["actuators"];
  // A direct actuator's parts: one more inertial of the body that carries each, in its frame.
  const auto addInertial = [&root](const std::string& body, const SpatialInertia<double>& part) {
    if (body.empty() || part.mass == 0) return;
    for (YAML::Node b : root["machine"]["bodies"])
      if (b["name"].as<std::string>() == body) {
        b["inertials"].push_back(inertial(part, YAML::Node(YAML::NodeType::Map)));
        return;
      }
    throw std::invalid_argument("writeDesignConfig: no body '" + body + "'");
  };
  for (const DesignActuator& d : actuators) {
    emlas[d.name] = emlaNode(d.emla);
    if (!d.linear) {
      addInertial(d.host_body, d.barrel);
      addInertial(d.moving_body, d.rod);
      continue;
    }
    bool found = false;
    for (YAML::Node a : machine_actuators)
      if (a["name"].as<std::string>() == d.name) {
        a["barrel"] = inertial(d.barrel, a["barrel"]);
        a["rod"] = inertial(d.rod, a["rod"]);
        found = true;
      }
    if (!found) throw std::invalid_argument("writeDesignConfig: no actuator '" + d.name + "'");
  }
  if (YAML::Node t = root["trajectory"]; t["file"]) {
    std::filesystem::path p(t["file"].as<std::string>());
    if (p.is_relative())
      t["file"] = std::filesystem::absolute(std::filesystem::path(source).parent_path() / p)
                      .lexically_normal()
                      .string();
  }
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << root;
  if (!e.good()) throw std::runtime_error("writeDesignConfig: " + e.GetLastError());
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << '\n';
  out << e.c_str() << '\n';
}

}  // namespace hdmm::io
