// Plane geometry of the world layer (docs/world.md): poses, frames, boxes
// and the few primitives every shape test uses. The plane is the
// horizontal NED plane: x = north, y = east [m]; headings are compass
// angles (0 = north, pi/2 = east) [rad]. A local frame (an obstacle's, or
// the boat's body frame FRD seen from above) has x along its heading and
// y to its starboard: world = centre + R(heading) local.
// "Positive orientation" below means a positive signed area in (north,
// east) coordinates, which is clockwise on a north-up map.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.h"

namespace brisa {

/// A position and heading in the horizontal plane (NED).
struct Pose2 {
  double north_m = 0.0;
  double east_m = 0.0;
  double heading_rad = 0.0;  ///< compass, 0 = north, + = clockwise seen from above

  Vec2 position() const { return {north_m, east_m}; }
  bool finite() const {
    return std::isfinite(north_m) && std::isfinite(east_m) && std::isfinite(heading_rad);
  }
};

/// 2-D cross product (z of a x b).
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A rotation by a heading, kept as its cosine and sine.
struct Rot2 {
  double c = 1.0, s = 0.0;
  Rot2() = default;
  explicit Rot2(double heading_rad) : c(std::cos(heading_rad)), s(std::sin(heading_rad)) {}
  Vec2 apply(const Vec2& v) const { return {c * v.x() - s * v.y(), s * v.x() + c * v.y()}; }
  Vec2 inverse(const Vec2& v) const { return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()}; }
};

/// A placed frame: world = origin + rot.apply(local).
struct Frame2 {
  Vec2 origin = Vec2::Zero();
  Rot2 rot;
  Frame2() = default;
  explicit Frame2(const Pose2& p) : origin(p.position()), rot(p.heading_rad) {}
  // written out in scalars: a Vec2 built from two scalar stores and then
  // read as one packed value stalls store forwarding (collision check 112 -> 42 ns)
  Vec2 to_world(const Vec2& l) const {
    return {origin.x() + rot.c * l.x() - rot.s * l.y(), origin.y() + rot.s * l.x() + rot.c * l.y()};
  }
  Vec2 to_local(const Vec2& w) const {
    const double dx = w.x() - origin.x(), dy = w.y() - origin.y();
    return {rot.c * dx + rot.s * dy, -rot.s * dx + rot.c * dy};
  }
};

/// Axis-aligned box (north, east). Empty when lo > hi.
struct Aabb2 {
  Vec2 lo = Vec2::Constant(INFINITY);
  Vec2 hi = Vec2::Constant(-INFINITY);

  void add(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool overlaps(const Aabb2& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  static Aabb2 around(const Vec2& c, double r) { return {c - Vec2::Constant(r), c + Vec2::Constant(r)}; }
};

/// Closest point to p on segment [a, b].
inline Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + u * ab;
}

/// Segments [a, b] and [c, d] meet (touching counts); *at = a meeting point.
inline bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Vec2* at) {
  const Vec2 r = b - a, s = d - c, ac = c - a;
  const double den = cross(r, s);
  if (den == 0.0) {  // parallel: meet only if collinear and overlapping
    if (cross(ac, r) != 0.0) return false;
    const double rr = r.squaredNorm();
    if (rr == 0.0) return false;
    const double t0 = ac.dot(r) / rr, t1 = (d - a).dot(r) / rr;
    if (std::max(t0, t1) < 0.0 || std::min(t0, t1) > 1.0) return false;
    *at = a + std::clamp(std::max(0.0, std::min(t0, t1)), 0.0, 1.0) * r;
    return true;
  }
  const double t = cross(ac, s) / den, u = cross(ac, r) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return false;
  *at = a + t * r;
  return true;
}

/// Signed area (positive orientation > 0) of a closed polygon.
inline double signed_area(const Vec2* v, int n) {
  double a = 0.0;
  for (int i = 0, j = n - 1; i < n; j = i++) a += cross(v[j], v[i]);
  return 0.5 * a;
}

/// Point in a simple polygon (any orientation, concave allowed): crossing
/// number (Shimrat 1962; the half-open rule makes each edge count once).
inline bool point_in_polygon(const Vec2& p, const Vec2* v, int n) {
  bool in = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y())) {
      const double x = v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

/// Outward unit normal of edge a -> b of a positively oriented polygon.
inline Vec2 outward_normal(const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  return Vec2(e.y(), -e.x()).normalized();
}

}  // namespace brisa
