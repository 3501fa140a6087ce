#include "rl/observation.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "support/eboat.h"

namespace brisa::rl {
namespace {

TEST(Observation, ScalingMapsTheRangeOntoMinusOneOneAndClips) {
  EXPECT_EQ(scale_observation(0.0, 0.0, 125.0), -1.0f);
  EXPECT_EQ(scale_observation(125.0, 0.0, 125.0), 1.0f);
  EXPECT_FLOAT_EQ(scale_observation(100.0, 0.0, 125.0), 0.6f);
  EXPECT_EQ(scale_observation(200.0, 0.0, 125.0), 1.0f);
  EXPECT_EQ(scale_observation(-9.0, -5.0, 5.0), -1.0f);
}

TEST(Observation, WaypointToStarboardHasPositiveTrajectoryAngle) {
  const BoatState s = initial_state(testing::eboat(), {0.0, 0.0, 0.0, 0.0}, 1);  // heading north
  const NavValues east = nav_values(testing::eboat(), World{}, s, Vec2(0.0, 50.0));
  EXPECT_NEAR(east.distance_m, 50.0, 1e-12);
  EXPECT_NEAR(east.trajectory_angle_rad, kPi / 2, 1e-12);
  const NavValues behind = nav_values(testing::eboat(), World{}, s, Vec2(-10.0, -1e-9));
  EXPECT_NEAR(std::abs(behind.trajectory_angle_rad), kPi, 1e-9);
  EXPECT_NEAR(raw_observation(ObsKind::trajectory_angle_yara, east, s), -kPi / 2, 1e-12);
}

TEST(Observation, ApparentWindAngleConventions) {
  const BoatState s = initial_state(testing::eboat(), {0.0, 0.0, 0.0, 0.0}, 1);  // heading north, at rest
  World w;
  w.wind.set_from(5.0, deg2rad(90.0));  // from the east: the starboard beam
  const NavValues nav = nav_values(testing::eboat(), w, s, Vec2(100.0, 0.0));
  EXPECT_NEAR(nav.awa_rad, kPi / 2, 0.02);  // the boat rests with a small heel and trim
  EXPECT_NEAR(raw_observation(ObsKind::awa_yara, nav, s), kPi / 2, 0.02);  // beam stays beam
  w.wind.set_from(5.0, deg2rad(10.0));  // nearly head to wind, from starboard
  const NavValues head = nav_values(testing::eboat(), w, s, Vec2(100.0, 0.0));
  EXPECT_NEAR(head.awa_rad, deg2rad(10.0), 0.02);
  EXPECT_NEAR(raw_observation(ObsKind::awa_yara, head, s), deg2rad(170.0), 0.02);  // Yara: from the stern
  // the masthead is below the 10 m reference height: sheared wind, (h / 10)^0.11 of 5 m/s
  EXPECT_LT(head.aws_mps, 5.0);
  EXPECT_GT(head.aws_mps, 4.0);
}

}  // namespace
}  // namespace brisa::rl
