#include "sim/world/contact.h"

#include <algorithm>
#include <cmath>

#include "sim/world/geometry.h"

namespace brisa {
namespace {

// Nearest edge of polygon p to point q: its index (edge i runs p[i] -> p[i+1]) and distance.
int nearest_edge(const Vec2& q, const Vec2* p, int n, double* dist) {
  int best = 0;
  double best_d2 = INFINITY;
  for (int i = 0; i < n; ++i) {
    const double d2 = (closest_on_segment(q, p[i], p[(i + 1) % n]) - q).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = i;
  }
  *dist = std::sqrt(best_d2);
  return best;
}

// Largest distance to the boundary of `poly` of the points of `pts` inside it (0 if none).
double deepest_inside(const Vec2* pts, int np, const Vec2* poly, int n) {
  double depth = 0.0;
  for (int k = 0; k < np; ++k) {
    if (!point_in_polygon(pts[k], poly, n)) continue;
    double d;
    nearest_edge(pts[k], poly, n, &d);
    depth = std::max(depth, d);
  }
  return depth;
}

Vec2 centroid(const Vec2* p, int n) {
  Vec2 c = Vec2::Zero();
  for (int i = 0; i < n; ++i) c += p[i];
  return c / n;
}

// One polygon lies wholly inside the other: contact at `inner`'s vertex 0,
// normal out through the outer's nearest edge (hull inside) or from the
// obstacle's centroid to the hull's (obstacle inside).
void containment(const Vec2* h, int m, const Vec2* p, int n, bool hull_inside, Contact* out) {
  double d;
  if (hull_inside) {
    const int e = nearest_edge(h[0], p, n, &d);
    out->point = h[0];
    out->normal = outward_normal(p[e], p[(e + 1) % n]);
    out->depth_m = deepest_inside(h, m, p, n);
  } else {
    nearest_edge(p[0], h, m, &d);
    const Vec2 towards = centroid(h, m) - centroid(p, n);
    out->point = p[0];
    out->normal = towards.squaredNorm() > 0.0 ? towards.normalized() : Vec2::UnitX();
    out->depth_m = d;
  }
}

}  // namespace

bool convex_vs_circle(const Vec2* h, int m, double r, Contact* out) {
  bool inside = true;
  double best_d2 = INFINITY;
  int best = 0;
  Vec2 best_q = Vec2::Zero();
  const Vec2 o = Vec2::Zero();
  for (int i = 0; i < m; ++i) {
    const Vec2& a = h[i];
    const Vec2& b = h[(i + 1) % m];
    if (cross(b - a, o - a) < 0.0) inside = false;
    const Vec2 q = closest_on_segment(o, a, b);
    const double d2 = q.squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = i, best_q = q;
  }
  const double d = std::sqrt(best_d2);
  if (inside) {  // centre inside the hull: out through the hull's nearest edge
    out->point = best_q;
    out->normal = -outward_normal(h[best], h[(best + 1) % m]);
    out->depth_m = r + d;
    return true;
  }
  if (!(d <= r)) return false;
  out->point = best_q;
  out->normal = d > 0.0 ? Vec2(best_q / d) : outward_normal(h[best], h[(best + 1) % m]);
  out->depth_m = r - d;
  return true;
}

bool convex_vs_polygon(const Vec2* h, int m, const Vec2* p, int n, Contact* out) {
  Aabb2 hb, pb;
  for (int k = 0; k < m; ++k) hb.add(h[k]);
  int crossings = 0;
  Vec2 at_sum = Vec2::Zero(), normal_sum = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % n];
    pb.add(a);
    Aabb2 eb;
    eb.add(a);
    eb.add(b);
    if (!eb.overlaps(hb)) continue;  // most island edges stop here
    for (int k = 0; k < m; ++k) {
      Vec2 at;
      if (!segments_intersect(a, b, h[k], h[(k + 1) % m], &at)) continue;
      ++crossings;
      at_sum += at;
      normal_sum += outward_normal(a, b);
    }
  }
  if (crossings > 0) {
    out->point = at_sum / crossings;
    out->normal = normal_sum.squaredNorm() > 0.0 ? normal_sum.normalized() : Vec2::UnitX();
    out->depth_m = std::max(deepest_inside(h, m, p, n), deepest_inside(p, n, h, m));
    return true;
  }
  // no crossing: disjoint, or one wholly inside the other (one vertex decides)
  if (pb.overlaps(Aabb2{h[0], h[0]}) && point_in_polygon(h[0], p, n)) {
    containment(h, m, p, n, true, out);
    return true;
  }
  if (hb.overlaps(Aabb2{p[0], p[0]}) && point_in_polygon(p[0], h, m)) {
    containment(h, m, p, n, false, out);
    return true;
  }
  return false;
}

}  // namespace brisa
