// Obstacles: validation of bad input, moving poses as pure functions of
// time, the hull footprint (docs/world.md).
#include "sim/world/obstacle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/units.h"
#include "sim/world/footprint.h"
#include "sim/world/obstacle_set.h"

namespace brisa {
namespace {

Obstacle buoy(double n, double e, double r = 0.5) { return {Circle{r}, {n, e, 0.0}, Fixed{}, ""}; }

TEST(ObstacleProblem, RejectsBadShapesPosesAndPaths) {
  EXPECT_EQ(obstacle_problem(buoy(0, 0)), "");
  EXPECT_NE(obstacle_problem(buoy(0, 0, -1.0)), "");
  EXPECT_NE(obstacle_problem(buoy(0, 0, NAN)), "");
  EXPECT_NE(obstacle_problem(buoy(NAN, 0)), "");
  EXPECT_NE(obstacle_problem({Box{0.0, 1.0}, {}, Fixed{}, ""}), "");
  EXPECT_NE(obstacle_problem({Polygon{{{0, 0}, {1, 0}}}, {}, Fixed{}, ""}), "");                  // 2 vertices
  EXPECT_NE(obstacle_problem({Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}, {}, Fixed{}, ""}), "");  // bow-tie
  EXPECT_NE(obstacle_problem({Polygon{{{0, 0}, {1, 1}, {2, 2}}}, {}, Fixed{}, ""}), "");          // no area
  Obstacle o = buoy(0, 0);
  o.motion = WaypointPath{{{0, 0}, {0, 0}}, 1.0, false};
  EXPECT_NE(obstacle_problem(o), "");
  o.motion = WaypointPath{{{0, 0}, {1, 0}}, 0.0, false};
  EXPECT_NE(obstacle_problem(o), "");
}

// Obstacles reach at most kMaxWorldCoordinate_m north or east (two buoys at
// +-1e308 made the grid's extent infinite: the run failed without file:line).
TEST(ObstacleProblem, ShapesAndPathsStayWithinTheWorldsExtent) {
  EXPECT_EQ(obstacle_problem(buoy(1e7, -1e7, 10.0)), "");
  EXPECT_EQ(obstacle_problem(buoy(kMaxWorldCoordinate_m - 1.0, 0.0, 0.5)), "");
  EXPECT_NE(obstacle_problem(buoy(kMaxWorldCoordinate_m - 0.25, 0.0, 0.5)), "");
  EXPECT_NE(obstacle_problem(buoy(1e308, -1e308, 1e308)), "");
  EXPECT_NE(obstacle_problem(buoy(0.0, 0.0, 2e9)), "");
  EXPECT_NE(obstacle_problem({Box{1.5e9, 1.0}, {}, Fixed{}, ""}), "");
  Obstacle o = buoy(1e300, 0);  // a path ignores the pose's position
  o.motion = WaypointPath{{{0, 0}, {100, 0}}, 1.0, false};
  EXPECT_EQ(obstacle_problem(o), "");
  o.motion = WaypointPath{{{0, 0}, {2e9, 0}}, 1.0, false};
  EXPECT_NE(obstacle_problem(o), "");
  EXPECT_THROW(ObstacleSet({buoy(1e308, 0), buoy(-1e308, 0)}), std::invalid_argument);
}

TEST(ObstacleSet, ConstructorNamesTheBadObstacle) {
  Obstacle bad = buoy(0, 0, -2.0);
  bad.name = "red_3";
  try {
    ObstacleSet set({buoy(5, 5), bad});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle 1 (red_3)"), std::string::npos) << e.what();
  }
}

TEST(ObstacleMotion, ConstantVelocityIsLinearInTime) {
  Obstacle o = buoy(10, 20);
  o.pose.heading_rad = 1.0;
  o.motion = ConstantVelocity{{1.0, -2.0}};
  const Pose2 p = pose_at(o, 3.0, {});
  EXPECT_DOUBLE_EQ(p.north_m, 13.0);
  EXPECT_DOUBLE_EQ(p.east_m, 14.0);
  EXPECT_DOUBLE_EQ(p.heading_rad, 1.0);
}

TEST(ObstacleMotion, WaypointPathStopsAtTheEndOrLoops) {
  Obstacle o = buoy(0, 0);
  o.motion = WaypointPath{{{0, 0}, {10, 0}, {10, 10}}, 2.0, false};
  auto cum = path_lengths(o.motion);
  Pose2 p = pose_at(o, 2.5, cum);  // 5 m along leg 0 (north)
  EXPECT_NEAR(p.north_m, 5.0, 1e-12);
  EXPECT_NEAR(p.east_m, 0.0, 1e-12);
  EXPECT_NEAR(p.heading_rad, 0.0, 1e-12);
  p = pose_at(o, 7.5, cum);  // 5 m along leg 1 (east)
  EXPECT_NEAR(p.north_m, 10.0, 1e-12);
  EXPECT_NEAR(p.east_m, 5.0, 1e-12);
  EXPECT_NEAR(p.heading_rad, kPi / 2, 1e-12);
  p = pose_at(o, 100.0, cum);  // stopped at the last point
  EXPECT_NEAR(p.north_m, 10.0, 1e-12);
  EXPECT_NEAR(p.east_m, 10.0, 1e-12);

  o.motion = WaypointPath{{{0, 0}, {10, 0}, {10, 10}}, 2.0, true};
  cum = path_lengths(o.motion);
  const double total = 20.0 + std::sqrt(200.0);
  ASSERT_NEAR(cum.back(), total, 1e-12);
  p = pose_at(o, (20.0 + 0.5 * std::sqrt(200.0)) / 2.0, cum);  // middle of the closing leg
  EXPECT_NEAR(p.north_m, 5.0, 1e-9);
  EXPECT_NEAR(p.east_m, 5.0, 1e-9);
  EXPECT_NEAR(p.heading_rad, -3.0 * kPi / 4.0, 1e-12);
  p = pose_at(o, total / 2.0 + 2.5, cum);  // one lap later: leg 0 again
  EXPECT_NEAR(p.north_m, 5.0, 1e-9);
  EXPECT_NEAR(p.east_m, 0.0, 1e-9);
}

TEST(HullFootprint, EboatOutlineHasTheSpecLengthAndBeam) {
  const HullFootprint h = HullFootprint::eboat();
  double x0 = 1e9, x1 = -1e9, y1 = 0.0;
  for (int i = 0; i < h.size(); ++i) {
    x0 = std::min(x0, h.vertex(i).x());
    x1 = std::max(x1, h.vertex(i).x());
    y1 = std::max(y1, std::abs(h.vertex(i).y()));
  }
  EXPECT_NEAR(x1 - x0, 2.4994, 1e-12);  // spec §1.6
  EXPECT_NEAR(2.0 * y1, 0.9584, 1e-12);
  EXPECT_NEAR(h.min_width_m(), 0.9584, 1e-12);  // the narrowest width is the beam
}

TEST(HullFootprint, RejectsConcaveOrNonFiniteOutlines) {
  const Vec2 dart[] = {{1, 0}, {-1, 1}, {-0.2, 0}, {-1, -1}};
  EXPECT_THROW(HullFootprint(dart, 4), std::invalid_argument);
  const Vec2 nan[] = {{1, 0}, {0, NAN}, {-1, 0}};
  EXPECT_THROW(HullFootprint(nan, 3), std::invalid_argument);
  const Vec2 repeated[] = {{1, 0}, {0, 1}, {0, 1}, {-1, 0}, {0, -1}};  // was "not convex at vertex 0"
  try {
    HullFootprint h(repeated, 5);
    ADD_FAILURE() << "a repeated vertex was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2 repeats vertex 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace brisa
