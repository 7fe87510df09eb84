#include "hdmm/io/emla_run.hpp"

#include "hdmm/dynamics/actuator_loads.hpp"
#include "hdmm/study/actuator_duty.hpp"

namespace hdmm::io {

EmlaRun runEmla(const StudyInputs& in, const IkResult& motion, double payload_kg,
                bool regeneration_to_battery) {
  EmlaRun run;
  run.payload_kg = payload_kg;
  const auto forces = actuatorLoads(in.model, motion, payload_kg);
  emla::EvaluationOptions options;
  options.regeneration_to_battery = regeneration_to_battery;
  run.series = study::evaluateActuators(in.model, in.emlas, motion, forces, options);
  const std::size_t samples = motion.samples.size();
  run.t_s.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) run.t_s[k] = motion.samples[k].t_s;
  const auto actuators = static_cast<std::size_t>(in.model.nq());
  run.force_N.assign(actuators, std::vector<double>(samples));
  run.speed_m_s.assign(actuators, std::vector<double>(samples));
  for (std::size_t a = 0; a < actuators; ++a)
    for (std::size_t k = 0; k < samples; ++k) {
      run.force_N[a][k] = forces[k][static_cast<int>(a)];
      run.speed_m_s[a][k] = motion.samples[k].qd_m_s[static_cast<int>(a)];
    }
  return run;
}

}  // namespace hdmm::io
