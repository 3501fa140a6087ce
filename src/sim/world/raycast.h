// Exact ray / shape intersection in the shape's local frame (docs/world.md).
// A ray is origin o + t d, d a unit vector, t in [t_min, t_max] [m]. Each
// function returns the smallest t in that interval at which the ray meets
// the shape's outline, or NaN when there is none. A ray starting inside a
// shape therefore reports where it leaves it (Gazebo's ray sensor, spec §7,
// also casts from its minimum range and sees outlines only). Pure, no
// allocation; a non-finite input gives NaN.
#pragma once

#include "core/types.h"

namespace brisa {

struct Ray2 {
  Vec2 origin = Vec2::Zero();
  Vec2 dir = Vec2::UnitX();  ///< unit length
  double t_min = 0.0;
  double t_max = 1.0;
};

/// Circle of radius r about the local origin.
double ray_circle(const Ray2& ray, double r);

/// Axis-aligned rectangle |x| <= hx, |y| <= hy (slab method, Kay & Kajiya 1986).
double ray_box(const Ray2& ray, double hx, double hy);

/// Closed polygon v[0..n) (concave allowed): the nearest edge crossing.
double ray_polygon(const Ray2& ray, const Vec2* v, int n);

}  // namespace brisa
