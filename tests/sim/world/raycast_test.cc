// Exact ray / shape distances against hand-computed values (docs/world.md).
#include "sim/world/raycast.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace brisa {
namespace {

Ray2 ray(Vec2 o, Vec2 d, double t_max = 100.0, double t_min = 0.0) {
  return {o, d.normalized(), t_min, t_max};
}

// U-shaped island open to the north: arms east 0..7 and 13..20, notch floor at north 5.
std::vector<Vec2> u_island() {
  return {{0, 0}, {0, 20}, {20, 20}, {20, 13}, {5, 13}, {5, 7}, {20, 7}, {20, 0}};
}

TEST(RayCircle, HeadOnCentreHitsAtDistanceMinusRadius) {
  EXPECT_DOUBLE_EQ(ray_circle(ray({-5, 0}, {1, 0}), 1.0), 4.0);
  EXPECT_DOUBLE_EQ(ray_circle(ray({-3, -4}, {0.6, 0.8}), 1.0), 4.0);  // 5 - 1 along the diagonal
}

TEST(RayCircle, OffsetRayHitsTheChord) {
  // y = 0.6, r = 1: x = -sqrt(1 - 0.36) = -0.8, t = 5 - 0.8
  EXPECT_NEAR(ray_circle(ray({-5, 0.6}, {1, 0}), 1.0), 4.2, 1e-12);
}

TEST(RayCircle, MissBehindOutOfRangeAndFromInside) {
  EXPECT_TRUE(std::isnan(ray_circle(ray({-5, 1.2}, {1, 0}), 1.0)));   // passes 0.2 m clear
  EXPECT_TRUE(std::isnan(ray_circle(ray({5, 0}, {1, 0}), 1.0)));      // circle behind
  EXPECT_TRUE(std::isnan(ray_circle(ray({-5, 0}, {1, 0}, 3.9), 1.0))); // beyond t_max
  EXPECT_DOUBLE_EQ(ray_circle(ray({0, 0}, {0, 1}), 2.0), 2.0);         // inside: where it leaves
  EXPECT_DOUBLE_EQ(ray_circle(ray({-5, 0}, {1, 0}, 100.0, 4.5), 1.0), 6.0);  // entry before t_min
}

TEST(RayBox, AxisAndDiagonalHits) {
  EXPECT_DOUBLE_EQ(ray_box(ray({-5, 0.5}, {1, 0}), 2.0, 1.0), 3.0);
  // from (-4, -3) along (0.8, 0.6): x = -2 at t = 2.5 (y = -1.5, outside), y = -1 at t = 10/3
  EXPECT_NEAR(ray_box(ray({-4, -3}, {0.8, 0.6}), 2.0, 1.0), 10.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(ray_box(ray({0, 5}, {0, -1}), 2.0, 1.0), 4.0);  // along y
}

TEST(RayBox, GrazingEdgeCountsAndJustOutsideMisses) {
  EXPECT_DOUBLE_EQ(ray_box(ray({-5, 1.0}, {1, 0}), 2.0, 1.0), 3.0);
  EXPECT_TRUE(std::isnan(ray_box(ray({-5, 1.01}, {1, 0}), 2.0, 1.0)));
  EXPECT_DOUBLE_EQ(ray_box(ray({0, 0}, {1, 0}), 2.0, 1.0), 2.0);  // from inside: the exit
}

TEST(RayPolygon, ConcaveIslandNotchAndArms) {
  const auto v = u_island();
  const int n = static_cast<int>(v.size());
  EXPECT_DOUBLE_EQ(ray_polygon(ray({30, 10}, {-1, 0}), v.data(), n), 25.0);  // down the notch to its floor
  EXPECT_DOUBLE_EQ(ray_polygon(ray({30, 3}, {-1, 0}), v.data(), n), 10.0);   // onto the west arm
  EXPECT_DOUBLE_EQ(ray_polygon(ray({10, -5}, {0, 1}), v.data(), n), 5.0);    // west shore
  EXPECT_DOUBLE_EQ(ray_polygon(ray({10, 10}, {0, 1}), v.data(), n), 3.0);    // inside the notch: east wall
  EXPECT_DOUBLE_EQ(ray_polygon(ray({10, 10}, {0, -1}), v.data(), n), 3.0);   // and west wall
  // diagonal into the notch floor: from (15, 8) toward (5, 12): |(-10, 4)| = sqrt(116)
  EXPECT_NEAR(ray_polygon(ray({15, 8}, {-10, 4}), v.data(), n), std::sqrt(116.0), 1e-12);
  EXPECT_TRUE(std::isnan(ray_polygon(ray({30, 10}, {1, 0}), v.data(), n)));  // away from it
}

TEST(RayPolygon, ReversedWindingGivesTheSameDistance) {
  auto v = u_island();
  std::reverse(v.begin(), v.end());
  EXPECT_DOUBLE_EQ(ray_polygon(ray({30, 10}, {-1, 0}), v.data(), static_cast<int>(v.size())), 25.0);
}

TEST(Raycast, NonFiniteInputIsNoHit) {
  const auto v = u_island();
  const Ray2 bad = {{NAN, 0}, {1, 0}, 0.0, 100.0};
  EXPECT_TRUE(std::isnan(ray_circle(bad, 1.0)));
  EXPECT_TRUE(std::isnan(ray_box(bad, 1.0, 1.0)));
  EXPECT_TRUE(std::isnan(ray_polygon(bad, v.data(), static_cast<int>(v.size()))));
}

}  // namespace
}  // namespace brisa
