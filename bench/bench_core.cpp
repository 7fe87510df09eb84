// Core per-step costs on the reference machine: RNEA with actuator bodies and projection (in
// double, and in dual numbers as the payload study runs it), the TCP Jacobian with its
// derivative, one CLIK step, the whole per-step pipeline, and one whole CLIK trajectory
// (8 pi s at 1 kHz).
#include <benchmark/benchmark.h>

#include <random>

#include "hdmm/dynamics/rnea.hpp"
#include "hdmm/io/machine_config.hpp"
#include "hdmm/io/trajectory_config.hpp"
#include "hdmm/kinematics/forward_kinematics.hpp"
#include "hdmm/kinematics/inverse_differential_kinematics.hpp"
#include "hdmm/kinematics/jacobian.hpp"

namespace {

const std::string kConfig = std::string(HDMM_CONFIG_DIR) + "/xs031.yaml";

struct Fixture {
  hdmm::io::YamlReader root = hdmm::io::YamlReader::fromFile(kConfig);
  hdmm::Model model = hdmm::io::loadMachine(root.child("machine"));
  std::unique_ptr<hdmm::Trajectory> trajectory = hdmm::io::loadTrajectory(root.child("trajectory"));
  hdmm::IkOptions options = hdmm::io::loadIkOptions(root, model);
  hdmm::IkResult motion = hdmm::solveInverseKinematics(model, *trajectory, options);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_RneaWithActuatorBodies(benchmark::State& state) {
  const Fixture& f = fixture();
  hdmm::Data<double> data(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    const hdmm::IkSample& s = f.motion.samples[k++ % f.motion.samples.size()];
    hdmm::rnea(f.model, data, s.q_m, s.qd_m_s, s.qdd_m_s2, 200.0);
    benchmark::DoNotOptimize(data.actuator_force);
  }
}
BENCHMARK(BM_RneaWithActuatorBodies);

void BM_TcpJacobianAndDerivative(benchmark::State& state) {
  const Fixture& f = fixture();
  hdmm::Data<double> data(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    const hdmm::IkSample& s = f.motion.samples[k++ % f.motion.samples.size()];
    hdmm::forwardKinematics(f.model, data, s.q_m, s.qd_m_s);
    hdmm::tcpJacobian(f.model, data, s.qd_m_s);
    benchmark::DoNotOptimize(data.Jdot);
  }
}
BENCHMARK(BM_TcpJacobianAndDerivative);

// As study::affineLoads: strokes cast to Dual (no derivative), payload seeded d/dm = 1.
void rneaDual(const Fixture& f, hdmm::Data<hdmm::Dual>& data, const hdmm::IkSample& s) {
  using hdmm::Dual;
  const Dual unit_payload(0.0, Eigen::Matrix<double, 1, 1>(1.0));
  hdmm::rnea<Dual>(f.model, data, s.q_m.cast<Dual>(), s.qd_m_s.cast<Dual>(),
                   s.qdd_m_s2.cast<Dual>(), unit_payload);
}

void BM_RneaDualWithActuatorBodies(benchmark::State& state) {
  const Fixture& f = fixture();
  hdmm::Data<hdmm::Dual> data(f.model);
  std::size_t k = 0;
  for (auto _ : state) {
    rneaDual(f, data, f.motion.samples[k++ % f.motion.samples.size()]);
    benchmark::DoNotOptimize(data.actuator_force);
  }
}
BENCHMARK(BM_RneaDualWithActuatorBodies);

void BM_ProjectToActuators(benchmark::State& state) {
  const Fixture& f = fixture();
  hdmm::Data<hdmm::Dual> data(f.model);
  rneaDual(f, data, f.motion.samples[0]);
  for (auto _ : state) {
    hdmm::projectToActuators(f.model, data);
    benchmark::DoNotOptimize(data.actuator_force);
  }
}
BENCHMARK(BM_ProjectToActuators);

// One CLIK sample (FK, J, Jdot, damped pseudoinverse, qdd, limit checks) and its RK4 advance
// (three more J, Jdot and qdd evaluations), as solveInverseKinematics runs them.
// The next sample, or the first again (untimed) at the end of the trajectory.
void advanceOrRestart(benchmark::State& state, hdmm::IkStepper& stepper) {
  if (stepper.index() == stepper.lastIndex()) {
    state.PauseTiming();
    stepper.start();
    state.ResumeTiming();
  } else {
    stepper.advance();
  }
}

void BM_ClikStep(benchmark::State& state) {
  const Fixture& f = fixture();
  hdmm::IkStepper stepper(f.model, *f.trajectory, f.options);
  hdmm::IkResult res;
  hdmm::IkSample s;
  if (!stepper.start()) state.SkipWithError("no initial pose");
  for (auto _ : state) {
    benchmark::DoNotOptimize(stepper.sample(s, res));
    advanceOrRestart(state, stepper);
  }
}
BENCHMARK(BM_ClikStep);

// The whole per-step pipeline: the CLIK sample and RK4 advance (with the TCP J and Jdot), the
// RNEA with actuator bodies in dual numbers (f0 and df/dm at once) and the projection to
// actuator forces. The RNEA takes the sample's loop closure from the stepper (the same q, qd)
// instead of closing the loops again.
void BM_PerStepPipeline(benchmark::State& state) {
  const Fixture& f = fixture();
  hdmm::IkStepper stepper(f.model, *f.trajectory, f.options);
  hdmm::Data<hdmm::Dual> dual(f.model);
  const hdmm::Dual unit_payload(0.0, Eigen::Matrix<double, 1, 1>(1.0));
  hdmm::IkResult res;
  hdmm::IkSample s;
  if (!stepper.start()) state.SkipWithError("no initial pose");
  for (auto _ : state) {
    benchmark::DoNotOptimize(stepper.sample(s, res));
    hdmm::rneaOnClosedLoops(f.model, dual, stepper.data(), s.qd_m_s, s.qdd_m_s2, unit_payload);
    benchmark::DoNotOptimize(dual.actuator_force);
    advanceOrRestart(state, stepper);
  }
}
BENCHMARK(BM_PerStepPipeline);

void BM_ClikWholeSpiral(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    hdmm::IkResult r = hdmm::solveInverseKinematics(f.model, *f.trajectory, f.options);
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(f.motion.samples.size()));
}
BENCHMARK(BM_ClikWholeSpiral)->Unit(benchmark::kMillisecond);

}  // namespace
