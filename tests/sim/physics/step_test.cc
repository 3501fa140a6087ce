#include "sim/physics/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/units.h"
#include "sim/bench_condition.h"
#include "sim/physics/hull.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;
using testing::wind_world;

TEST(Step, NonFiniteStateIsFlaggedNotCrashed) {
  Simulator sim(eboat(), World{});
  BoatState s = initial_state(eboat(), {}, 0);
  s.nu[0] = std::numeric_limits<double>::quiet_NaN();
  sim.reset(s);
  sim.step({});
  EXPECT_TRUE(sim.state().diverged);
  const double t = sim.state().time_s;
  sim.step({});  // a diverged state no longer advances
  EXPECT_EQ(sim.state().time_s, t);
}

TEST(Step, ANonFiniteRudderOrSheetInTheStateIsFlagged) {
  for (int which = 0; which < 2; ++which) {
    Simulator sim(eboat(), World{});
    BoatState s = initial_state(eboat(), {}, 0);
    (which == 0 ? s.rudder_rad : s.sheet_limit_rad) = std::numeric_limits<double>::quiet_NaN();
    sim.reset(s);
    sim.step({});
    EXPECT_TRUE(sim.state().diverged) << which;
  }
}

TEST(Step, ANaNCommandKeepsTheSheetStop) {
  // the boom pressed on the sheet by a beam wind; a NaN sheet command must not
  // lift the stop (the limit would become NaN and every comparison false)
  Simulator sim(eboat(), wind_world(12.0, 270.0));
  sim.reset(initial_state(eboat(), {}, 1));
  Actuation a;
  a.sheet_rad = deg2rad(30.0);
  for (int i = 0; i < 1000; ++i) sim.step(a);
  a.sheet_rad = std::numeric_limits<double>::quiet_NaN();
  a.rudder_rad = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 200; ++i) sim.step(a);
  const BoatState& s = sim.state();
  EXPECT_FALSE(s.diverged);
  EXPECT_EQ(s.sheet_limit_rad, deg2rad(30.0));
  EXPECT_EQ(s.rudder_rad, 0.0);
  EXPECT_LE(std::abs(s.boom_rad), deg2rad(30.0) + 1e-12);
}

TEST(Step, AStepThatBlowsUpIsFlaggedAndTheLastFiniteStateKept) {
  // dt = 5 s is far beyond RK4's stability for the 0.7 s heave period
  Simulator sim(eboat(), World{}, 5.0);
  BoatState s = initial_state(eboat(), {}, 0);
  s.eta[2] -= 0.2;
  sim.reset(s);
  for (int i = 0; i < 20 && !sim.state().diverged; ++i) sim.step({});
  EXPECT_TRUE(sim.state().diverged);
  EXPECT_TRUE(state_ok(sim.state()));  // restored, finite and in bounds
}

TEST(Step, OutOfBoundsInputIsFlagged) {
  Simulator sim(eboat(), World{});
  BoatState s = initial_state(eboat(), {}, 0);
  s.nu[5] = 1e6;  // absurd yaw rate
  sim.reset(s);
  sim.step({});
  EXPECT_TRUE(sim.state().diverged);
}

TEST(Step, SameInputsGiveSameBits) {
  auto final_state = [] {
    Simulator sim(eboat(), wind_world(12.0, 70.0));
    sim.reset(initial_state(eboat(), {}, 5));
    Actuation a;
    a.sheet_rad = deg2rad(40.0);
    for (int i = 0; i < 2000; ++i) {
      a.rudder_rad = 0.2 * std::sin(0.01 * i);
      sim.step(a);
    }
    return sim.state();
  };
  const BoatState a = final_state(), b = final_state();
  EXPECT_EQ(std::memcmp(a.eta.data(), b.eta.data(), sizeof(double) * 6), 0);
  EXPECT_EQ(std::memcmp(a.nu.data(), b.nu.data(), sizeof(double) * 6), 0);
}

// In waves the Simulator carries the strips' surface solution from step to
// step (SurfaceTrack, docs/waves.md Eq. 12b): the trajectory equals that of
// steps solving the surface from scratch to the inversion's tolerance, one
// Newton pass per step; reset() starts cold, so a reset run repeats a fresh one.
TEST(Step, TrackedSurfaceGivesTheColdStartTrajectoryAndResetRestartsIt) {
  const BenchCondition c = make_bench_condition(eboat(), 8, 0);
  Simulator sim = bench_simulator(eboat(), c);
  BoatState cold = c.state;
  StepData d;
  int passes = 0;
  for (int i = 0; i < 3000; ++i) {
    sim.step(c.command);
    step(eboat(), c.world, c.command, c.dt_s, cold, d);  // no track: cold every step
  }
  const BoatState& warm = sim.state();
  const double position_diff = (warm.eta - cold.eta).head<3>().cwiseAbs().maxCoeff();
  const double angle_diff = (warm.eta - cold.eta).tail<3>().cwiseAbs().maxCoeff();
  std::printf("after 30 s in waves: tracked vs cold-start position %.2e m, angles %.2e rad\n", position_diff,
              angle_diff);
  EXPECT_LT(position_diff, 5e-5);  // 60 m sailed
  EXPECT_LT(angle_diff, 1e-6);
  EXPECT_GT(position_diff + angle_diff, 0.0);  // the two solvers do differ (at the tolerance)

  SurfaceTrack track;
  BoatState s = sim.state();
  for (int i = 0; i < 10; ++i) {
    step(eboat(), c.world, c.command, c.dt_s, s, d, &track);
    if (i >= 3) passes += track.passes;
  }
  EXPECT_EQ(passes, 7);  // one block of four strips, one pass per step once warm

  Simulator again = bench_simulator(eboat(), c);
  for (int i = 0; i < 100; ++i) again.step(c.command);
  again.reset(c.state);
  Simulator fresh = bench_simulator(eboat(), c);
  for (int i = 0; i < 100; ++i) {
    again.step(c.command);
    fresh.step(c.command);
  }
  EXPECT_EQ(std::memcmp(again.state().eta.data(), fresh.state().eta.data(), sizeof(double) * 6), 0);
}

TEST(Step, BoomStaysWithinTheSheetLimit) {
  Simulator sim(eboat(), wind_world(12.0, 90.0));
  sim.reset(initial_state(eboat(), {}, 0));
  Actuation a;
  a.sheet_rad = deg2rad(30.0);
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    sim.step(a);
    worst = std::max(worst, std::abs(sim.state().boom_rad) - sim.state().sheet_limit_rad);
  }
  EXPECT_LE(worst, 1e-12);
  // beam wind from starboard blows the boom out to port, against the sheet
  EXPECT_NEAR(sim.state().boom_rad, -deg2rad(30.0), 1e-9);
}

TEST(Step, FreeRigidBodyConservesKineticEnergy) {
  // no water, no air, no gravity: (M_RB + M_A) nu_dot = -C nu conserves 0.5 nu' M nu
  const BoatModel m = testing::free_body();
  const Mat6 mm = m.m_rb + m.m_a;
  BoatState s = initial_state(m, {}, 0);
  s.eta[2] = -10.0;
  s.nu << 1.0, 0.3, -0.2, 0.4, -0.3, 0.6;
  const double e0 = 0.5 * s.nu.dot(mm * s.nu);
  StepData d;
  for (int i = 0; i < 1000; ++i) step(m, World{}, {}, 0.01, s, d);
  EXPECT_NEAR(0.5 * s.nu.dot(mm * s.nu), e0, 1e-6 * e0);
}

}  // namespace
}  // namespace brisa
