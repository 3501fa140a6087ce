// A path-following obstacle's motion as tables built once (ObstacleSet):
// the position follows the legs at the path speed; the heading is the legs'
// heading averaged over a window of arc length +-r about the obstacle
// (r = its reach, at most half the path), so it turns through each corner
// over 2 r of travel and its ends swing instead of jumping (docs/world.md).
#pragma once

#include <vector>

#include "core/types.h"
#include "sim/world/geometry.h"

namespace brisa {

struct WaypointPath;

struct PathTable {
  std::vector<double> cum;       ///< cumulative leg lengths (0, |p1 - p0|, ...) [m]; empty: no path
  std::vector<double> heading;   ///< leg headings, unwrapped along the path [rad]
  std::vector<double> integral;  ///< integral of the heading over arc length up to cum[k] [rad m]
  double winding_rad = 0.0;      ///< a loop's heading gain per lap (a multiple of 2 pi)
  double half_window_m = 0.0;    ///< r
  double point_speed_mps = 0.0;  ///< the fastest any point of the shape goes
};

/// Tables of `path` for a shape of reach `reach_m` (its farthest point from
/// its local origin).
PathTable make_path_table(const WaypointPath& path, double reach_m);

/// Pose at arc length s along the path (wrapped for a loop, else clamped
/// to the ends); pure, no allocation, O(log legs).
Pose2 path_pose(const WaypointPath& path, const PathTable& table, double s_m);

}  // namespace brisa
