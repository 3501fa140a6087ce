// The physics step has no first-order error left where the actuators move,
// the sea moves the water or the weather moves the wind: the servo and the
// winch are taken at each RK4 stage's time, the boom moves with an easing
// sheet, the foils' orbital flow and the wind change over the step
// (docs/equations.md #22). Holding them at one value per step had made the
// error first order; the bounds below are far under those errors (quoted). Each case runs 10 s at dt and at 0.25 ms (reference)
// and compares the horizontal position. The wind of a moving weather is
// likewise expanded over the step (linear between the weather's ticks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "sim/bench_condition.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

struct Case {
  World world;
  BoatState start;
  Actuation command;
  Weather weather;  ///< inactive unless set
};

Vec2 position_after(const Case& r, double dt, double duration_s = 10.0) {
  Simulator sim(eboat(), r.world, dt);
  sim.reset(r.start);
  if (r.weather.active()) sim.set_weather(r.weather);
  const long n = std::lround(duration_s / dt);
  for (long i = 0; i < n; ++i) sim.step(r.command);
  EXPECT_FALSE(sim.state().diverged);
  return sim.position();
}

// |position at dt - position at 0.25 ms| [m] for dt = 0.01 and 0.02 s.
std::pair<double, double> errors(const char* name, const Case& r) {
  const Vec2 ref = position_after(r, 0.00025);
  const double e1 = (position_after(r, 0.01) - ref).norm();
  const double e2 = (position_after(r, 0.02) - ref).norm();
  std::printf("%s: position error after 10 s: %.2e m at dt 0.01 s, %.2e m at 0.02 s\n", name, e1, e2);
  return {e1, e2};
}

TEST(StepConvergence, RudderServoRampUnderPower) {
  Case r{World{}, initial_state(eboat(), {0.0, 0.0, 0.0, 1.0}, 1), {}, {}};
  r.command.rudder_rad = deg2rad(20.0);  // 0.87 s of servo travel at 0.4 rad/s
  r.command.propeller = 3;
  const auto [e1, e2] = errors("rudder ramp", r);
  // a servo held at its step-end angle over the step errs by 6.6 mm / 13 mm (first order)
  EXPECT_LT(e1, 1e-4);
  EXPECT_LT(e2, 1e-4);
}

TEST(StepConvergence, BoomPressedAgainstAnEasingSheet) {
  const BenchCondition c = make_bench_condition(eboat(), 0);  // beam reach, boom out on the 45 deg sheet
  Case r{c.world, c.state, c.command, {}};
  r.command.sheet_rad = deg2rad(80.0);  // 1.2 s of winch travel at 0.5 rad/s
  const auto [e1, e2] = errors("easing sheet", r);
  // a limit that jumps at step starts errs by 2.4 mm / 3.2 mm
  EXPECT_LT(e1, 2e-4);
  EXPECT_LT(e2, 5e-4);
}

TEST(StepConvergence, OrbitalFlowAtTheFoilsInWaves) {
  const BenchCondition c = make_bench_condition(eboat(), 8);  // JONSWAP H_s 0.3 m, T_p 3 s
  const Case r{c.world, c.state, c.command, {}};
  const auto [e1, e2] = errors("waves", r);
  // the orbital flow held over the step errs at first order: 9.4 mm / 18.7 mm
  EXPECT_LT(e1, 1e-3);
  EXPECT_GT(e2 / e1, 3.0);  // second order: 4 (first order: 2)
}

TEST(StepConvergence, GustyWind) {
  const BenchCondition c = make_bench_condition(eboat(), 0);
  WeatherSpec spec;  // gusts and shifts around the bench's 12 kn from 270
  spec.wind.model = WindModel::gusty;
  spec.wind.speed_mps = kn2mps(12.0);
  spec.wind.from_rad = deg2rad(270.0);
  const Case r{c.world, c.state, c.command, Weather(spec, 1, eboat().gravity)};
  const auto [e1, e2] = errors("gusty wind", r);
  // the wind held at its step-start value (before) errs at first order: 2.2 mm / 4.4 mm
  EXPECT_LT(e1, 5e-5);
  EXPECT_LT(e2, 5e-5);
}

}  // namespace
}  // namespace brisa
