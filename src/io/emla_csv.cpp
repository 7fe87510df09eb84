#include "hdmm/io/emla_csv.hpp"

#include <array>
#include <cstdio>

#include "hdmm/io/csv_number.hpp"

namespace hdmm::io {

const std::array<EmlaSampleColumn, 28> kEmlaSampleColumns{{
    {"load_power_W", &emla::EmlaSample<double>::load_power_W},
    {"nut_speed_m_s", &emla::EmlaSample<double>::nut_speed_m_s},
    {"motor_speed_rad_s", &emla::EmlaSample<double>::motor_speed_rad_s},
    {"motor_torque_N_m", &emla::EmlaSample<double>::motor_torque_N_m},
    {"i_d_A", &emla::EmlaSample<double>::i_d_A},
    {"i_q_A", &emla::EmlaSample<double>::i_q_A},
    {"v_d_V", &emla::EmlaSample<double>::v_d_V},
    {"v_q_V", &emla::EmlaSample<double>::v_q_V},
    {"current_A", &emla::EmlaSample<double>::current_A},
    {"voltage_V", &emla::EmlaSample<double>::voltage_V},
    {"line_voltage_rms_V", &emla::EmlaSample<double>::line_voltage_rms_V},
    {"line_current_rms_A", &emla::EmlaSample<double>::line_current_rms_A},
    {"power_factor", &emla::EmlaSample<double>::power_factor},
    {"terminal_power_W", &emla::EmlaSample<double>::terminal_power_W},
    {"dc_power_W", &emla::EmlaSample<double>::dc_power_W},
    {"battery_power_W", &emla::EmlaSample<double>::battery_power_W},
    {"brake_power_W", &emla::EmlaSample<double>::brake_power_W},
    {"screw_loss_W", &emla::EmlaSample<double>::screw_loss_W},
    {"gearbox_loss_W", &emla::EmlaSample<double>::gearbox_loss_W},
    {"planetary_loss_W", &emla::EmlaSample<double>::planetary_loss_W},
    {"motor_friction_loss_W", &emla::EmlaSample<double>::motor_friction_loss_W},
    {"iron_loss_W", &emla::EmlaSample<double>::iron_loss_W},
    {"copper_loss_W", &emla::EmlaSample<double>::copper_loss_W},
    {"inverter_conduction_loss_W", &emla::EmlaSample<double>::inverter_conduction_loss_W},
    {"inverter_switching_loss_W", &emla::EmlaSample<double>::inverter_switching_loss_W},
    {"kinetic_rate_W", &emla::EmlaSample<double>::kinetic_rate_W},
    {"magnetic_rate_W", &emla::EmlaSample<double>::magnetic_rate_W},
    {"elastic_rate_W", &emla::EmlaSample<double>::elastic_rate_W},
}};

std::string envelopeReasons(unsigned flags) {
  std::string out;
  const std::array<std::pair<unsigned, const char*>, 5> names{{
      {emla::kCurrentLimit, "current_limit"},
      {emla::kVoltageLimit, "voltage_limit"},
      {emla::kSpeedLimit, "speed_limit"},
      {emla::kOutsideContinuous, "outside_continuous"},
      {emla::kSelfLocking, "self_locking"},
  }};
  for (const auto& [bit, name] : names) {
    if (!(flags & bit)) continue;
    if (!out.empty()) out += '|';
    out += name;
  }
  return out;
}

void writeEmlaCsv(std::ostream& out, const std::vector<double>& t, const std::vector<double>& force,
                  const std::vector<double>& speed,
                  const std::vector<emla::EmlaSample<double>>& series) {
  out << "t_s,force_N,speed_m_s";
  for (const EmlaSampleColumn& c : kEmlaSampleColumns) out << ',' << c.name;
  out << ",field_weakening,envelope\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const emla::EmlaSample<double>& s = series[k];
    std::array<char, 32> time{};
    std::snprintf(time.data(), time.size(), "%.6f", t[k]);
    out << time.data() << ',' << csvNumber(force[k]) << ',' << csvNumber(speed[k]);
    for (const EmlaSampleColumn& c : kEmlaSampleColumns) out << ',' << csvNumber(s.*c.field);
    out << ',' << (s.regime == emla::CurrentRegime::FieldWeakening ? 1 : 0) << ','
        << envelopeReasons(s.flags) << '\n';
  }
}

}  // namespace hdmm::io
