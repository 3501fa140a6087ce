// Hull footprint: the hull outline in the water plane as a convex polygon
// in the body frame (x forward, y starboard, about the body origin),
// placed by the boat's pose (north, east, heading). Heel and pitch are
// ignored (the outline at zero heel is the deck edge seen from above).
#pragma once

#include <array>

#include "core/types.h"
#include "sim/world/geometry.h"

namespace brisa {

class HullFootprint {
 public:
  static constexpr int kMaxVertices = 16;

  /// The E-Boat: hull mesh x from -1.2547 to +1.2447 m about base_link, beam
  /// 0.9584 m (spec §1.6; "2.5 m long", README). The plan shape is Brisa's
  /// (the spec has no outline): a pointed bow, full beam from 0.6 m aft to
  /// 0.2 m forward of the origin, a transom 0.8 m wide (docs/world.md).
  static HullFootprint eboat();

  /// Any convex polygon of 3..kMaxVertices body points; throws
  /// std::invalid_argument when it is not convex, not finite or too large.
  explicit HullFootprint(const Vec2* body_vertices, int n);

  int size() const { return n_; }
  const Vec2& vertex(int i) const { return v_[i]; }
  /// Smallest width over all directions [m] (the beam for the E-Boat).
  double min_width_m() const { return min_width_; }
  /// Largest distance of a vertex from the body origin [m].
  double radius_m() const { return radius_; }

  /// Vertices in another frame: out[i] = to_frame.to_local(boat.to_world(v_i)).
  /// Positive orientation is kept (rotations preserve it).
  void place(const Frame2& boat, const Frame2& to_frame, Vec2* out) const;
  /// Vertices in the world (NED plane).
  void place(const Frame2& boat, Vec2* out) const;

 private:
  HullFootprint() = default;
  std::array<Vec2, kMaxVertices> v_{};
  int n_ = 0;
  double min_width_ = 0.0;
  double radius_ = 0.0;
};

}  // namespace brisa
