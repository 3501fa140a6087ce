#include "rl/action.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "support/eboat.h"

namespace brisa::rl {
namespace {

constexpr ActionKind kAll[] = {ActionKind::sheet, ActionKind::rudder, ActionKind::propeller};

Actuation act(float a0, float a1, float a2, PropellerMapping p = PropellerMapping::round) {
  const float a[3] = {a0, a1, a2};
  return map_action(kAll, p, testing::eboat(), a);
}

TEST(Action, SheetMapsMinusOneToZeroAndOneToNinetyDegrees) {
  EXPECT_DOUBLE_EQ(act(-1, 0, 0).sheet_rad, 0.0);
  EXPECT_DOUBLE_EQ(act(0, 0, 0).sheet_rad, deg2rad(45.0));
  EXPECT_DOUBLE_EQ(act(1, 0, 0).sheet_rad, deg2rad(90.0));
}

TEST(Action, RudderMapsToSixtyDegreesEachWay) {
  EXPECT_DOUBLE_EQ(act(0, 1, 0).rudder_rad, deg2rad(60.0));
  EXPECT_DOUBLE_EQ(act(0, -0.5f, 0).rudder_rad, deg2rad(-30.0));
}

TEST(Action, PropellerRoundsOrTruncates) {
  EXPECT_EQ(act(0, 0, 0.19f).propeller, 1);  // round(0.95)
  EXPECT_EQ(act(0, 0, 0.19f, PropellerMapping::truncate).propeller, 0);  // int(0.95), the original
  EXPECT_EQ(act(0, 0, -0.5f).propeller, -3);  // half away from zero
  EXPECT_EQ(act(0, 0, -0.5f, PropellerMapping::truncate).propeller, -2);
  EXPECT_EQ(act(0, 0, 1).propeller, 5);
}

TEST(Action, OutOfRangeComponentsAreClipped) {
  const Actuation a = act(3, -7, 2);
  EXPECT_DOUBLE_EQ(a.sheet_rad, deg2rad(90.0));
  EXPECT_DOUBLE_EQ(a.rudder_rad, deg2rad(-60.0));
  EXPECT_EQ(a.propeller, 5);
}

TEST(Action, KindsNotInTheTaskKeepTheBaseValue) {
  const ActionKind two[] = {ActionKind::sheet, ActionKind::rudder};
  const float a[2] = {0, 0};
  Actuation base;
  base.propeller = 0;
  EXPECT_EQ(map_action(two, PropellerMapping::round, testing::eboat(), a, base).propeller, 0);
}

}  // namespace
}  // namespace brisa::rl
