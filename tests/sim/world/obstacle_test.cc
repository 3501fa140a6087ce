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
  // at most 100 m/s: a buoy at 1e7 m/s passed through the hull between the contact checks
  o.motion = WaypointPath{{{0, 0}, {1, 0}}, kMaxObstacleSpeed_mps, false};
  EXPECT_EQ(obstacle_problem(o), "");
  o.motion = WaypointPath{{{0, 0}, {1, 0}}, 150.0, false};
  EXPECT_EQ(obstacle_problem(o), "motion: speed_mps = 150: must be in (0, 100]");
  o.motion = ConstantVelocity{Vec2(60.0, -80.0)};  // 100 m/s
  EXPECT_EQ(obstacle_problem(o), "");
  o.motion = ConstantVelocity{Vec2(-1e7, 0.0)};
  EXPECT_EQ(obstacle_problem(o), "motion: velocity 1e+07 m/s: must be at most 100 m/s");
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
  auto cum = path_table(o);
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
  cum = path_table(o);
  const double total = 20.0 + std::sqrt(200.0);
  ASSERT_NEAR(cum.cum.back(), total, 1e-12);
  p = pose_at(o, (20.0 + 0.5 * std::sqrt(200.0)) / 2.0, cum);  // middle of the closing leg
  EXPECT_NEAR(p.north_m, 5.0, 1e-9);
  EXPECT_NEAR(p.east_m, 5.0, 1e-9);
  EXPECT_NEAR(p.heading_rad, -3.0 * kPi / 4.0, 1e-12);
  p = pose_at(o, total / 2.0 + 2.5, cum);  // one lap later: leg 0 again
  EXPECT_NEAR(p.north_m, 5.0, 1e-9);
  EXPECT_NEAR(p.east_m, 0.0, 1e-9);
}

// The fastest sampled speed of the box's corners along its path over
// `seconds`, and the largest heading change between samples (dt 0.01 s).
struct PathSamples {
  double fastest = 0.0, largest_turn = 0.0;
};
PathSamples sample_path(const Obstacle& o, double half_length, double half_width, double seconds) {
  const PathTable path = path_table(o);
  const Vec2 corners[4] = {{half_length, half_width}, {half_length, -half_width}, {-half_length, half_width},
                           {-half_length, -half_width}};
  const double dt = 0.01;
  PathSamples r;
  for (double t = 0.0; t < seconds; t += dt) {
    const Pose2 a = pose_at(o, t, path), b = pose_at(o, t + dt, path);
    r.largest_turn = std::max(r.largest_turn, std::abs(wrap_pi(b.heading_rad - a.heading_rad)));
    for (const Vec2& c : corners)
      r.fastest = std::max(r.fastest, (Frame2(b).to_world(c) - Frame2(a).to_world(c)).norm() / dt);
  }
  return r;
}

// A vessel on a path turns through its corners: its heading changes over
// its reach either side of the corner (no jump of its ends), and no point of
// it moves faster than ObstacleSet::max_speed_mps says (check_motion's bound).
TEST(ObstacleMotion, APathTurnsThroughItsCornersWithoutAJump) {
  Obstacle vessel{Box{5.0, 1.0}, {}, WaypointPath{{{0, 0}, {50, 0}, {50, 50}, {0, 50}}, 3.0, true}, "ferry"};
  const PathTable path = path_table(vessel);
  const double reach = std::hypot(5.0, 1.0);
  // at the corner (50, 0), reached at 50 m: halfway through the 90 deg turn
  const Pose2 at_corner = pose_at(vessel, 50.0 / 3.0, path);
  EXPECT_NEAR(at_corner.north_m, 50.0, 1e-9);
  EXPECT_NEAR(at_corner.east_m, 0.0, 1e-9);
  EXPECT_NEAR(at_corner.heading_rad, kPi / 4, 1e-9);
  // outside the turn, the leg's heading; the turn's ends at +-reach
  EXPECT_NEAR(pose_at(vessel, (50.0 - reach - 0.01) / 3.0, path).heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(pose_at(vessel, (50.0 + reach + 0.01) / 3.0, path).heading_rad, kPi / 2, 1e-12);
  // the loop's closing corner at (0, 0), at the start: from the closing leg's west (-90 deg)
  // to the first leg's north, through -45; and the same a lap later
  EXPECT_NEAR(wrap_pi(pose_at(vessel, 0.0, path).heading_rad + kPi / 4), 0.0, 1e-9);
  EXPECT_NEAR(wrap_pi(pose_at(vessel, 200.0 / 3.0, path).heading_rad + kPi / 4), 0.0, 1e-9);

  const double v_max = ObstacleSet({vessel}).max_speed_mps();
  EXPECT_NEAR(v_max, 3.0 * (1.0 + kPi / 4), 1e-9);  // 3 (1 + reach (pi/2) / (2 reach))
  const PathSamples s = sample_path(vessel, 5.0, 1.0, 2 * 200.0 / 3.0);
  EXPECT_LE(s.fastest, v_max * (1.0 + 1e-9));
  EXPECT_GT(s.fastest, 3.5);          // the ends do swing faster than the path speed ...
  EXPECT_LT(s.largest_turn, 0.01);    // ... but the heading never jumps (it did by 90 deg)
}

// Sharp and degenerate paths keep the bound finite and small: a U-turn
// through a 1 mm leg, a two-point shuttle (two 180 deg turns), short legs.
TEST(ObstacleMotion, UTurnsAndShortLegsKeepThePointSpeedBounded) {
  const std::vector<std::vector<Vec2>> paths = {
      {{0, 0}, {50, 0}, {50, 0.001}, {0, 0.001}},       // U-turn through a 1 mm leg
      {{0, 0}, {20, 0}},                                 // shuttle (loop)
      {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {3, 2}},  // a staircase of 1 m legs
      {{2, 1}, {1, 1}, {2, 1}, {1, 2}},                  // a short loop whose turns straddle its start
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // the last, a 1.5 x 0.5 box at 1 m/s: its bound missed the window edges that wrap past the
    // loop's start (3.75 for 5.32 m/s)
    const bool last = i + 1 == paths.size();
    const double hl = last ? 1.5 : 5.0, hw = last ? 0.5 : 1.0;
    const Obstacle o{Box{hl, hw}, {}, WaypointPath{paths[i], last ? 1.0 : 2.0, i == 1 || last}, ""};
    const double v_max = ObstacleSet({o}).max_speed_mps();
    // 2 (1 + pi/2) for the U-turns, 5.2 for the 5 m staircase (its window is half the path, under
    // the reach); turning each corner within half its legs gave 2.4e4 m/s for the 1 mm leg
    EXPECT_LT(v_max, 6.0) << i;
    const PathSamples s = sample_path(o, hl, hw, 60.0);
    EXPECT_LE(s.fastest, v_max * (1.0 + 1e-9)) << i;
    EXPECT_LT(s.largest_turn, 0.05) << i;  // per 0.01 s: turning (the short loop at 2.7 rad/s), no jump
  }
  // a loop written with its first point repeated is an error (its closing leg has no length)
  Obstacle closed = buoy(0, 0);
  closed.motion = WaypointPath{{{0, 0}, {10, 0}, {10, 10}, {0, 0}}, 1.0, true};
  EXPECT_NE(obstacle_problem(closed).find("repeats its first"), std::string::npos) << obstacle_problem(closed);
  std::get<WaypointPath>(closed.motion).loop = false;  // an open path may end where it began
  EXPECT_EQ(obstacle_problem(closed), "");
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
