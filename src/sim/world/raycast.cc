#include "sim/world/raycast.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/geometry.h"

namespace brisa {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// The first of (entry, exit) that lies in [t_min, t_max].
double first_in_range(const Ray2& ray, double t_enter, double t_exit) {
  if (!(t_enter <= t_exit)) return kNone;
  if (t_enter >= ray.t_min && t_enter <= ray.t_max) return t_enter;
  if (t_exit >= ray.t_min && t_exit <= ray.t_max) return t_exit;
  return kNone;
}

}  // namespace

double ray_circle(const Ray2& ray, double r) {
  // |o + t d|^2 = r^2, |d| = 1: t = -b -+ sqrt(b^2 - c)
  const double b = ray.origin.dot(ray.dir);
  const double c = ray.origin.squaredNorm() - r * r;
  const double disc = b * b - c;
  if (!(disc >= 0.0)) return kNone;
  const double q = std::sqrt(disc);
  return first_in_range(ray, -b - q, -b + q);
}

double ray_box(const Ray2& ray, double hx, double hy) {
  if (!ray.origin.allFinite() || !ray.dir.allFinite()) return kNone;
  double t_enter = -INFINITY, t_exit = INFINITY;
  const double o[2] = {ray.origin.x(), ray.origin.y()};
  const double d[2] = {ray.dir.x(), ray.dir.y()};
  const double h[2] = {hx, hy};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {  // parallel to this slab: inside it or never
      if (!(std::abs(o[k]) <= h[k])) return kNone;
      continue;
    }
    const double inv = 1.0 / d[k];
    double t0 = (-h[k] - o[k]) * inv, t1 = (h[k] - o[k]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  return first_in_range(ray, t_enter, t_exit);
}

double ray_polygon(const Ray2& ray, const Vec2* v, int n) {
  double best = INFINITY;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    // o + t d = v[j] + u e, e = v[i] - v[j]
    const Vec2 e = v[i] - v[j];
    const double den = cross(ray.dir, e);
    if (den == 0.0) continue;  // parallel: a collinear graze is met at the neighbouring vertices
    const Vec2 w = v[j] - ray.origin;
    const double t = cross(w, e) / den;
    const double u = cross(w, ray.dir) / den;
    if (u >= 0.0 && u <= 1.0 && t >= ray.t_min && t <= ray.t_max && t < best) best = t;
  }
  return best < INFINITY ? best : kNone;
}

}  // namespace brisa
