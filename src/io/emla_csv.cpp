#include "hdmm/io/emla_csv.hpp"

#include <array>
#include <cstdio>

#include "hdmm/io/csv_number.hpp"

namespace hdmm::io {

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
  out << "t_s,force_N,speed_m_s,load_power_W,nut_speed_m_s,motor_speed_rad_s,motor_torque_N_m,"
         "i_d_A,i_q_A,v_d_V,v_q_V,current_A,voltage_V,line_voltage_rms_V,line_current_rms_A,"
         "power_factor,terminal_power_W,dc_power_W,battery_power_W,brake_power_W,"
         "screw_loss_W,gearbox_loss_W,planetary_loss_W,motor_friction_loss_W,iron_loss_W,"
         "copper_loss_W,inverter_conduction_loss_W,inverter_switching_loss_W,kinetic_rate_W,"
         "magnetic_rate_W,elastic_rate_W,field_weakening,envelope\n";
  const auto num = [&](double v) { out << ',' << csvNumber(v); };
  for (std::size_t k = 0; k < series.size(); ++k) {
    const emla::EmlaSample<double>& s = series[k];
    std::array<char, 32> time{};
    std::snprintf(time.data(), time.size(), "%.6f", t[k]);
    out << time.data();
    for (double v : {force[k],
                     speed[k],
                     s.load_power_W,
                     s.nut_speed_m_s,
                     s.motor_speed_rad_s,
                     s.motor_torque_N_m,
                     s.i_d_A,
                     s.i_q_A,
                     s.v_d_V,
                     s.v_q_V,
                     s.current_A,
                     s.voltage_V,
                     s.line_voltage_rms_V,
                     s.line_current_rms_A,
                     s.power_factor,
                     s.terminal_power_W,
                     s.dc_power_W,
                     s.battery_power_W,
                     s.brake_power_W,
                     s.screw_loss_W,
                     s.gearbox_loss_W,
                     s.planetary_loss_W,
                     s.motor_friction_loss_W,
                     s.iron_loss_W,
                     s.copper_loss_W,
                     s.inverter_conduction_loss_W,
                     s.inverter_switching_loss_W,
                     s.kinetic_rate_W,
                     s.magnetic_rate_W,
                     s.elastic_rate_W})
      num(v);
    out << ',' << (s.regime == emla::CurrentRegime::FieldWeakening ? 1 : 0) << ','
        << envelopeReasons(s.flags) << '\n';
  }
}

}  // namespace hdmm::io
