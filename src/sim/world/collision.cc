#include "sim/world/collision.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/units.h"

namespace brisa {

CollisionResult CollisionChecker::check(const ObstacleSet& set, const Pose2& boat, double t_s) const {
  CollisionResult res;
  res.t_s = t_s;
  if (!boat.finite() || !std::isfinite(t_s)) {
    res.invalid_input = true;
    return res;
  }
  const Frame2 bf(boat);
  std::array<Vec2, HullFootprint::kMaxVertices> world;
  hull_.place(bf, world.data());
  Aabb2 q;
  for (int k = 0; k < hull_.size(); ++k) q.add(world[k]);

  set.for_each_overlapping(q, t_s, [&](int i, const Frame2& fr) {
    const ObstacleBody& b = set.body(i);
    const double reach = b.bound_m + hull_.radius_m();
    if ((set.bound_centre(i, fr) - bf.origin).squaredNorm() > reach * reach) return;  // bounding circles apart
    std::array<Vec2, HullFootprint::kMaxVertices> local;
    for (int k = 0; k < hull_.size(); ++k) local[k] = fr.to_local(world[k]);
    Contact c;
    const bool hit = b.kind == ShapeKind::circle
                         ? convex_vs_circle(local.data(), hull_.size(), b.radius_m, &c)
                         : convex_vs_polygon(local.data(), hull_.size(), set.vertices(i), b.vertex_count, &c);
    if (!hit) return;
    ++res.count;
    if (res.collided && i > res.obstacle) return;  // report the lowest index (grid order is not)
    res.collided = true;
    res.obstacle = i;
    res.contact = {fr.to_world(c.point), fr.rot.apply(c.normal), c.depth_m};
  });
  return res;
}

CollisionResult CollisionChecker::check_motion(const ObstacleSet& set, const Pose2& from, const Pose2& to,
                                               double t0_s, double t1_s) const {
  if (!from.finite() || !to.finite() || !std::isfinite(t0_s) || !std::isfinite(t1_s)) {
    CollisionResult res;
    res.invalid_input = true;
    res.t_s = t1_s;
    return res;
  }
  const double turn = wrap_pi(to.heading_rad - from.heading_rad);
  const double travel = (to.position() - from.position()).norm() + std::abs(turn) * hull_.radius_m() +
                        set.max_speed_mps() * std::abs(t1_s - t0_s);
  const int n = static_cast<int>(std::clamp(std::ceil(travel / max_check_spacing_m()), 1.0, 10000.0));
  for (int k = 1; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    const Pose2 p{from.north_m + u * (to.north_m - from.north_m), from.east_m + u * (to.east_m - from.east_m),
                  from.heading_rad + u * turn};
    const CollisionResult res = check(set, p, t0_s + u * (t1_s - t0_s));
    if (res.collided || k == n) return res;
  }
  return {};
}

}  // namespace brisa
