#include "sim/actuators/actuators.h"

#include <gtest/gtest.h>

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

TEST(Actuators, ShorterSheetPullsTheBoomIn) {
  const BoatModel& m = eboat();
  BoatState s;
  s.sheet_limit_rad = deg2rad(30.0);
  s.boom_rad = deg2rad(30.0);
  s.boom_rate_radps = 0.2;
  Actuation a;
  a.sheet_rad = 0.0;
  apply_actuators(m, a, 0.01, s);
  EXPECT_LT(s.boom_rad, deg2rad(30.0));
  EXPECT_LE(s.boom_rate_radps, 0.0);
}

}  // namespace
}  // namespace brisa
