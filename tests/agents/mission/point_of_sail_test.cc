#include "agents/mission/point_of_sail.h"

#include <gtest/gtest.h>

#include <numbers>

namespace brisa::agents {
namespace {

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

TEST(PointOfSail, BinsTheTrueWindAngleOnEitherSideAndAnyWrap) {
  EXPECT_EQ(point_of_sail(rad(0)), PointOfSail::in_irons);
  EXPECT_EQ(point_of_sail(rad(-29.9)), PointOfSail::in_irons);
  EXPECT_EQ(point_of_sail(rad(30.01)), PointOfSail::close_hauled);
  EXPECT_EQ(point_of_sail(rad(-45)), PointOfSail::close_hauled);
  EXPECT_EQ(point_of_sail(rad(70)), PointOfSail::close_reach);
  EXPECT_EQ(point_of_sail(rad(90)), PointOfSail::beam_reach);
  EXPECT_EQ(point_of_sail(rad(-120)), PointOfSail::broad_reach);
  EXPECT_EQ(point_of_sail(rad(180)), PointOfSail::running);
  EXPECT_EQ(point_of_sail(rad(-170)), PointOfSail::running);
  EXPECT_EQ(point_of_sail(rad(360 + 90)), PointOfSail::beam_reach);
  EXPECT_EQ(point_of_sail(rad(-360 - 10)), PointOfSail::in_irons);
  EXPECT_EQ(kPointOfSailNames[static_cast<int>(PointOfSail::broad_reach)], "broad_reach");
}

}  // namespace
}  // namespace brisa::agents
