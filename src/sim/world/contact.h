// Narrow phase: a convex polygon h[0..m) (the hull footprint, positive
// orientation) against one shape, all in the shape's local frame
// (docs/world.md, "Collisions"). Touching outlines count as contact.
// Pure and allocation-free.
#pragma once

#include "core/types.h"

namespace brisa {

/// Where two outlines overlap. The normal points from the obstacle toward
/// the hull (the direction that separates them); depth is how far the
/// hull reaches into the obstacle along it (an estimate for polygons).
struct Contact {
  Vec2 point = Vec2::Zero();   ///< [m]
  Vec2 normal = Vec2::UnitX(); ///< unit
  double depth_m = 0.0;
};

/// Convex h vs the circle of radius r about the origin.
bool convex_vs_circle(const Vec2* h, int m, double r, Contact* out);

/// Convex h vs a simple polygon p[0..n) of positive orientation (concave
/// allowed; a box is its 4 corners): edges crossing, or one inside the other.
bool convex_vs_polygon(const Vec2* h, int m, const Vec2* p, int n, Contact* out);

}  // namespace brisa
