// The EMLA chain on payload lanes (LaneDual: kLanes operating points and their derivatives at
// once, every branch a select) against the same chain on hdmm::Dual, point by point: every
// quantity, value and derivative, to 1e-12 relative, and the same regime and flags, over a grid
// that crosses every branch (four quadrants, holding, field weakening, the voltage, current and
// speed limits, self-locking, the brake resistor), on the surface-mounted and the salient motor.
#include <gtest/gtest.h>

#include <vector>

#include "emla/crane_emla.hpp"
#include "hdmm/emla/drivetrain.hpp"

namespace hdmm::emla {
namespace {

using test::craneEmla;
using test::motorPerLoad;

// Every quantity of a sample, in one list for both scalar types.
template <class S>
std::vector<S> quantities(const EmlaSample<S>& s) {
  return {s.load_power_W,
          s.nut_speed_m_s,
          s.motor_speed_rad_s,
          s.motor_accel_rad_s2,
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
          s.elastic_rate_W};
}

struct Point {
  LoadPoint<Dual> load;
  Dual did, diq;
};

Dual dual(double v, double d) { return Dual(v, Eigen::Matrix<double, 1, 1>(d)); }

// Forces from -150 to +100 A-equivalent and speeds from -1.1 to +1.1 times the maximum, with
// zeros (holding, standstill) and non-zero rates; the derivative seeds differ from point to point.
std::vector<Point> grid(const EmlaParams& p) {
  const double kt = 1.5 * p.motor.pole_pairs * p.motor.pm_flux_linkage_Wb;
  const double per_amp = kt * motorPerLoad(p), vmax = p.motor.max_speed_rad_s / motorPerLoad(p);
  std::vector<Point> out;
  int i = 0;
  for (double amps : {-150.0, -60.0, -10.0, 0.0, 5.0, 30.0, 70.0, 100.0})
    for (double speed : {-1.1, -0.6, -0.05, 0.0, 0.02, 0.3, 0.8, 1.1}) {
      const double f = amps * per_amp, seed = 1.0 + 0.1 * (i++ % 7);
      Point pt;
      pt.load = {dual(f, 9.81 * seed), dual(speed * vmax, 0.0), dual(0.2 * speed, 0.0),
                 dual(0.5 * f, 3.0 * seed), dual(-2.0 * f, -seed)};
      pt.did = dual(40.0 * speed, 0.5 * seed);
      pt.diq = dual(-25.0 * amps / 100.0, -0.25 * seed);
      out.push_back(pt);
    }
  return out;
}

// The quantity of(point) of points first .. first + kLanes - 1, one per lane.
template <class Of>
LaneDual lanes(const std::vector<Point>& pts, std::size_t first, Of of) {
  LaneDual r;
  for (int l = 0; l < kLanes; ++l) {
    const Dual& d = of(pts[first + static_cast<std::size_t>(l)]);
    r.value().set(l, d.value());
    r.derivatives()(0).set(l, d.derivatives()(0));
  }
  return r;
}

void near(double a, double b, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 1e-12 * std::max({std::abs(a), std::abs(b), 1.0})) << what;
}

TEST(EmlaLanes, EveryQuantityMatchesTheDualChainPointByPoint) {
  struct Coverage {
    int weakening = 0, voltage_limited = 0, self_locking = 0, braking = 0, holding = 0;
  } seen;
  for (const bool salient : {false, true})
    for (const bool self_locking : {false, true})
      for (const bool regen : {true, false}) {
        EmlaParams p = craneEmla(salient);
        if (self_locking) p.screw.efficiency_backward = -0.25;
        EvaluationOptions o;
        o.regeneration_to_battery = regen;
        const DrivetrainConstants k(p);
        const std::vector<Point> pts = grid(p);
        ASSERT_EQ(pts.size() % kLanes, 0u);
        for (std::size_t first = 0; first < pts.size(); first += kLanes) {
          const auto packed = [&](Dual LoadPoint<Dual>::*x) {
            return lanes(pts, first, [x](const Point& pt) -> const Dual& { return pt.load.*x; });
          };
          using L = LoadPoint<Dual>;
          const LoadPoint<LaneDual> load{packed(&L::force_N), packed(&L::speed_m_s),
                                         packed(&L::accel_m_s2), packed(&L::force_rate_N_s),
                                         packed(&L::force_accel_N_s2)};
          EmlaSample<LaneDual> s;
          mechanicalSide(p, k, load, s);
          electricalSide(
              p, o, lanes(pts, first, [](const Point& pt) -> const Dual& { return pt.did; }),
              lanes(pts, first, [](const Point& pt) -> const Dual& { return pt.diq; }), s);
          const std::vector<LaneDual> got = quantities(s);
          for (int l = 0; l < kLanes; ++l) {
            const Point& pt = pts[first + static_cast<std::size_t>(l)];
            EmlaSample<Dual> d;
            mechanicalSide(p, k, pt.load, d);
            electricalSide(p, o, pt.did, pt.diq, d);
            const std::vector<Dual> want = quantities(d);
            const std::string at = p.name + (self_locking ? " self-locking" : "") +
                                   (regen ? "" : " brake") + " point " +
                                   std::to_string(first + static_cast<std::size_t>(l));
            ASSERT_EQ(static_cast<int>(lane(s.regime, l)), static_cast<int>(d.regime)) << at;
            ASSERT_EQ(static_cast<unsigned>(lane(s.flags, l)), d.flags) << at;
            for (std::size_t q = 0; q < want.size(); ++q) {
              const Dual g = lane(got[q], l);
              near(g.value(), want[q].value(), at + " quantity " + std::to_string(q));
              near(g.derivatives()(0), want[q].derivatives()(0),
                   at + " d quantity " + std::to_string(q));
            }
            seen.weakening += d.regime == CurrentRegime::FieldWeakening;
            seen.voltage_limited += (d.flags & kVoltageLimit) != 0;
            seen.self_locking += (d.flags & kSelfLocking) != 0;
            seen.braking += d.brake_power_W.value() > 0;
            seen.holding += pt.load.speed_m_s.value() == 0 && pt.load.force_N.value() != 0;
          }
        }
      }
  // The grid crosses every branch, so the comparison above covers them.
  EXPECT_GT(seen.weakening, 0);
  EXPECT_GT(seen.voltage_limited, 0);
  EXPECT_GT(seen.self_locking, 0);
  EXPECT_GT(seen.braking, 0);
  EXPECT_GT(seen.holding, 0);
  std::printf(
      "branches covered: %d field weakening, %d voltage-limited, %d self-locking, "
      "%d braking, %d holding\n",
      seen.weakening, seen.voltage_limited, seen.self_locking, seen.braking, seen.holding);
}

// The lane primitives against the scalar operations they replace, lane by lane and bit for bit.
TEST(EmlaLanes, PrimitivesMatchTheScalarOperations) {
  Lanes a, b;
  const double xs[kLanes] = {-3.5, -0.0, 0.0, 1e-300, 2.0, 7.25, -1e6, 42.0};
  const double ys[kLanes] = {2.0, 1.0, -1.0, 3.0, 2.0, -7.25, 5.0, 0.5};
  for (int l = 0; l < kLanes; ++l) a.set(l, xs[l]), b.set(l, ys[l]);
  const Lanes sum = a + b, prod = a * b, quot = a / b, root = sqrt(abs(a)), big = max(a, b);
  const Lanes chosen = select(a < b, a, b);
  LaneInts flags, count;
  setFlag(flags, a > 0.0, 4u);
  countIf(count, a >= b);
  for (int l = 0; l < kLanes; ++l) {
    const double x = xs[l], y = ys[l];
    EXPECT_EQ(sum[l], x + y);
    EXPECT_EQ(prod[l], x * y);
    EXPECT_EQ(quot[l], x / y);
    EXPECT_EQ(root[l], std::sqrt(std::abs(x)));
    EXPECT_EQ(big[l], std::max(x, y));
    EXPECT_EQ(chosen[l], x < y ? x : y);
    EXPECT_EQ(flags[l], x > 0 ? 4 : 0);
    EXPECT_EQ(count[l], x >= y ? 1 : 0);
  }
  EXPECT_TRUE(anyOf(a > 41.0));
  EXPECT_FALSE(anyOf(a > 42.0));
}

}  // namespace
}  // namespace hdmm::emla
