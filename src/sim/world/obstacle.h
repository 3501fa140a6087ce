// Obstacles of the world (world issue; spec §8: buoys, boxes, island;
// §9.4: the 1.5 m box of Eboat103): a shape in its own local frame, placed
// by a pose that is static or a pure function of time (docs/world.md).
// Obstacles are vertical prisms: only their horizontal outline matters to
// the hull footprint and to the (horizontal) ray scanner.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/types.h"
#include "sim/world/geometry.h"
#include "sim/world/path_table.h"

namespace brisa {

/// Buoy: a circle about the local origin.
struct Circle {
  double radius_m = 0.5;
};

/// Box: a rectangle centred on the local origin, length along the local x
/// axis (the heading), width across.
struct Box {
  double half_length_m = 0.75;  ///< Eboat103's box2: 1.5 x 1.5 m (spec §9.4)
  double half_width_m = 0.75;
};

/// Island: a simple polygon (concave allowed, no self-crossing, >= 3
/// vertices, either orientation) in the local frame. With the default
/// identity pose the vertices are world (north, east) coordinates.
struct Polygon {
  std::vector<Vec2> vertices;
};

using Shape = std::variant<Circle, Box, Polygon>;

/// Does not move: the pose is the obstacle's pose.
struct Fixed {};

/// Moves at a constant velocity from the obstacle's pose at t = 0; the
/// heading stays the pose's (set it to atan2(v_east, v_north) for a vessel).
struct ConstantVelocity {
  Vec2 velocity_mps = Vec2::Zero();  ///< (north, east) [m/s]
};

/// Follows waypoints at a constant speed from points[0] at t = 0, heading
/// along the legs and turning through each corner over the shape's reach
/// either side of it (path_table.h); loop: back to points[0] and again (the
/// last point is not points[0] repeated); else it stops at the last point.
/// The pose's own position and heading are not used.
struct WaypointPath {
  std::vector<Vec2> points;  ///< (north, east) [m], >= 2, no two consecutive equal (nor last and first of a loop)
  double speed_mps = 1.0;    ///< > 0
  bool loop = false;
};

using Motion = std::variant<Fixed, ConstantVelocity, WaypointPath>;

struct Obstacle {
  Shape shape;
  Pose2 pose;             ///< placement of the local frame (at t = 0 when moving)
  Motion motion;
  std::string name;       ///< for reports (e.g. "buoy_3"); may be empty
};

/// The fastest an obstacle may move [m/s] (about 200 kn, past any vessel):
/// the contact check's sub-steps then always cover its travel in a step.
inline constexpr double kMaxObstacleSpeed_mps = 100.0;

/// How far north or east an obstacle's shape or path may reach from the world
/// origin [m] (far beyond any harbour; keeps the spatial grid's extent finite).
inline constexpr double kMaxWorldCoordinate_m = 1e9;

/// Empty when the obstacle is usable, else the first problem found, e.g.
/// "shape: circle radius_m = -1: must be finite and > 0"; a shape or
/// path reaching beyond kMaxWorldCoordinate_m is a problem.
std::string obstacle_problem(const Obstacle& o);

/// A path-following obstacle's tables (sim/world/path_table.h; empty for
/// other motions): build once (ObstacleSet does), then pass to pose_at.
PathTable path_table(const Obstacle& o);

/// Pose of the obstacle's local frame at time t [s] (pure, no allocation;
/// O(log legs) on a path, whose heading turns through each corner over the
/// shape's reach either side of it).
Pose2 pose_at(const Obstacle& o, double t_s, const PathTable& path);

/// The fastest any point of the moving shape goes [m/s]: the velocity's
/// norm, or on a path its speed plus the reach times the fastest turn.
double point_speed_mps(const Obstacle& o, const PathTable& path);

}  // namespace brisa
