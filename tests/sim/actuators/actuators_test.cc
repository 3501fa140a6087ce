#include "sim/actuators/actuators.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

TEST(Actuators, RudderSlewsAtPointFourRadPerSecondWithoutOvershoot) {
  const BoatModel& m = eboat();
  double r = 0.0;
  int steps = 0;
  while (r < deg2rad(60.0) && steps < 1000) {
    r = rudder_servo(m, r, deg2rad(90.0), 0.01);  // command beyond the limit is clipped
    ++steps;
  }
  EXPECT_DOUBLE_EQ(r, deg2rad(60.0));
  EXPECT_NEAR(steps * 0.01, deg2rad(60.0) / 0.4, 0.011);  // spec §6.2: ~2.6 s
  EXPECT_DOUBLE_EQ(rudder_servo(m, r, deg2rad(60.0), 0.01), r);
}

TEST(Actuators, ANonFiniteCommandHoldsThePosition) {
  const BoatModel& m = eboat();
  for (const double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    EXPECT_EQ(rudder_servo(m, 0.3, bad, 0.01), 0.3);
    EXPECT_EQ(sheet_winch(m, 0.4, bad, 0.01), 0.4);
    EXPECT_FALSE(rudder_motion(m, 0.3, bad).moving());
  }
}

TEST(Actuators, SheetMovesAtPaperAlgorithm1Rate) {
  const BoatModel& m = eboat();
  const double l = sheet_winch(m, 0.0, deg2rad(45.0), 0.01);
  EXPECT_NEAR(rad2deg(l), 0.2865, 1e-3);  // 0.5 rad/s x 0.01 s (paper: 0.29 deg per step)
  EXPECT_DOUBLE_EQ(sheet_winch(m, deg2rad(44.9), deg2rad(45.0), 0.01), deg2rad(45.0));
  EXPECT_DOUBLE_EQ(sheet_winch(m, 0.0, deg2rad(-10.0), 0.01), 0.0);
}

TEST(Actuators, PropellerLevelsAndThrustTable) {
  const BoatModel& m = eboat();
  EXPECT_EQ(propeller_level(m, 9), 5);
  EXPECT_EQ(propeller_level(m, -9), -5);
  EXPECT_NEAR(m.thrust(5), 120.10, 1e-9);   // spec §6.4
  EXPECT_NEAR(m.thrust(-5), -48.04, 1e-9);  // reverse x0.4
  EXPECT_EQ(m.thrust(0), 0.0);
}

TEST(Actuators, MotionIsLinearUntilItArrives) {
  const BoatModel& m = eboat();
  const ActuatorMotion r = rudder_motion(m, 0.0, deg2rad(90.0));  // clipped to 60 deg
  EXPECT_TRUE(r.moving());
  EXPECT_DOUBLE_EQ(r.target, m.rudder_max_rad);
  EXPECT_DOUBLE_EQ(r.at(0.5), 0.5 * m.rudder_rate_radps);
  EXPECT_DOUBLE_EQ(r.rate_at(0.5), m.rudder_rate_radps);
  EXPECT_DOUBLE_EQ(r.at(10.0), m.rudder_max_rad);  // arrived: still
  EXPECT_EQ(r.rate_at(10.0), 0.0);
  const ActuatorMotion s = sheet_motion(m, deg2rad(40.0), deg2rad(30.0));  // sheeting in
  EXPECT_DOUBLE_EQ(s.rate_at(0.01), -m.sheet_rate_radps);
  EXPECT_DOUBLE_EQ(s.at(0.01), sheet_winch(m, deg2rad(40.0), deg2rad(30.0), 0.01));
  EXPECT_FALSE(sheet_motion(m, 0.3, 0.3).moving());
}

TEST(Actuators, SheetStopHoldsTheBoomAndItsOutwardRate) {
  BoatState s;
  s.sheet_limit_rad = deg2rad(30.0);
  s.boom_rad = deg2rad(31.0);
  s.boom_rate_radps = 0.9;
  hold_boom_in_sheet(s, 0.5);  // easing at 0.5 rad/s: the boom may go out as fast as the limit
  EXPECT_EQ(s.boom_rad, deg2rad(30.0));
  EXPECT_EQ(s.boom_rate_radps, 0.5);
  s.boom_rad = -deg2rad(32.0);
  s.boom_rate_radps = -0.9;
  hold_boom_in_sheet(s);  // still limit
  EXPECT_EQ(s.boom_rad, -deg2rad(30.0));
  EXPECT_EQ(s.boom_rate_radps, 0.0);
}

TEST(Actuators, ShorterSheetPullsTheBoomIn) {
  const BoatModel& m = eboat();
  BoatState s = initial_state(m, {}, 0);
  s.sheet_limit_rad = deg2rad(30.0);
  s.boom_rad = deg2rad(30.0);
  s.boom_rate_radps = 0.2;
  Actuation a;
  a.sheet_rad = 0.0;
  StepData d;
  step(m, World{}, a, 0.01, s, d);
  EXPECT_DOUBLE_EQ(s.sheet_limit_rad, deg2rad(30.0) - 0.01 * m.sheet_rate_radps);
  EXPECT_LE(s.boom_rad, s.sheet_limit_rad);
  EXPECT_LE(s.boom_rate_radps, -m.sheet_rate_radps);  // pulled in at least as fast as the sheet
}

}  // namespace
}  // namespace brisa
