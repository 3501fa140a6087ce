// The obstacles of one world, prepared once for queries: outlines in their
// local frames (islands with positive orientation, boxes also as their 4
// corners), a uniform grid over the static ones and a list of the moving
// ones (checked by their bounding circle at the query time). Queries are
// const, allocation-free and thread-safe (docs/world.md).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/world/geometry.h"
#include "sim/world/obstacle.h"
#include "sim/world/uniform_grid.h"

namespace brisa {

enum class ShapeKind : std::uint8_t { circle, box, polygon };

/// An obstacle's prepared outline (local frame).
struct ObstacleBody {
  ShapeKind kind = ShapeKind::circle;
  double radius_m = 0.0;          ///< circle radius
  double half_x_m = 0.0, half_y_m = 0.0;  ///< box
  int first_vertex = 0, vertex_count = 0;  ///< box corners / polygon vertices in vertices()
  Vec2 bound_centre = Vec2::Zero();  ///< bounding circle: centre (local frame) ...
  double bound_m = 0.0;              ///< ... and radius [m]
  bool moving = false;
};

class ObstacleSet {
 public:
  ObstacleSet() = default;
  /// Validates every obstacle (obstacle_problem) and throws
  /// std::invalid_argument naming the first bad one; cell_m as UniformGrid.
  explicit ObstacleSet(std::vector<Obstacle> obstacles, double cell_m = 0.0);

  int size() const { return static_cast<int>(obstacles_.size()); }
  bool empty() const { return obstacles_.empty(); }
  const Obstacle& obstacle(int i) const { return obstacles_[i]; }
  const ObstacleBody& body(int i) const { return bodies_[i]; }
  const Vec2* vertices(int i) const { return vertices_.data() + bodies_[i].first_vertex; }
  const UniformGrid& grid() const { return grid_; }
  int moving_count() const { return static_cast<int>(moving_.size()); }
  /// The fastest any point of a moving obstacle goes [m/s] (0 when none;
  /// point_speed_mps: a path's turns included).
  double max_speed_mps() const { return max_speed_; }

  /// Pose of obstacle i at time t [s].
  Pose2 pose(int i, double t_s) const;
  /// Its local frame at t (static obstacles: precomputed).
  Frame2 frame(int i, double t_s) const {
    return bodies_[i].moving ? Frame2(pose(i, t_s)) : frames_[i];
  }

  /// Centre of obstacle i's bounding circle in the world, given its frame.
  Vec2 bound_centre(int i, const Frame2& fr) const { return fr.to_world(bodies_[i].bound_centre); }

  /// Calls f(i, frame_at_t) for each obstacle whose bounding box at t may
  /// overlap q (static through the grid, moving by bounding circle).
  template <class F>
  void for_each_overlapping(const Aabb2& q, double t_s, F&& f) const {
    grid_.for_each(q, [&](int k) { f(static_cast<int>(static_[k]), frames_[static_[k]]); });
    for_each_moving(q, t_s, f);
  }

  /// Calls f(i, frame_at_t) for each obstacle whose bounding circle at t
  /// comes within r of c (the ray scanner's cull: distance <= range + radius).
  /// Walks the grid or the list, whichever visits fewer entries.
  template <class F>
  void for_each_within(const Vec2& c, double r, double t_s, F&& f) const {
    const Aabb2 q = Aabb2::around(c, r);
    auto near = [&](int i, const Frame2& fr) {
      const double reach = r + bodies_[i].bound_m;
      if ((bound_centre(i, fr) - c).squaredNorm() <= reach * reach) f(i, fr);
    };
    if (grid_.cells_touched(q) <= static_cast<long>(static_.size())) {
      grid_.for_each(q, [&](int k) { near(static_cast<int>(static_[k]), frames_[static_[k]]); });
    } else {
      for (std::uint32_t i : static_) near(static_cast<int>(i), frames_[i]);
    }
    for_each_moving(q, t_s, near);
  }

 private:
  template <class F>
  void for_each_moving(const Aabb2& q, double t_s, F&& f) const {
    for (std::uint32_t i : moving_) {
      const Frame2 fr(pose(static_cast<int>(i), t_s));
      if (Aabb2::around(bound_centre(static_cast<int>(i), fr), bodies_[i].bound_m).overlaps(q))
        f(static_cast<int>(i), fr);
    }
  }

  std::vector<Obstacle> obstacles_;
  std::vector<ObstacleBody> bodies_;
  std::vector<Vec2> vertices_;
  std::vector<Frame2> frames_;                  ///< static obstacles' frames (moving: unused)
  std::vector<PathTable> paths_;                ///< a WaypointPath's tables
  std::vector<std::uint32_t> static_, moving_;  ///< obstacle indices
  UniformGrid grid_;
  double max_speed_ = 0.0;
};

}  // namespace brisa
