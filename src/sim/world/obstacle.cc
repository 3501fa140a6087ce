#include "sim/world/obstacle.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace brisa {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string polygon_problem(const std::vector<Vec2>& v) {
  const int n = static_cast<int>(v.size());
  if (n < 3) return "shape: polygon has " + std::to_string(n) + " vertices: needs >= 3";
  for (int i = 0; i < n; ++i)
    if (!finite(v[i])) return "shape: polygon vertex " + std::to_string(i) + " is not finite";
  if (!(std::abs(signed_area(v.data(), n)) > 0.0)) return "shape: polygon has zero area";
  // simple: no two non-adjacent edges meet (O(n^2), once at build)
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n;
    if (v[i] == v[i1]) return "shape: polygon vertices " + std::to_string(i) + " and " +
                              std::to_string(i1) + " coincide";
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      Vec2 at;
      if (segments_intersect(v[i], v[i1], v[j], v[(j + 1) % n], &at))
        return "shape: polygon edges " + std::to_string(i) + " and " + std::to_string(j) +
               " cross: must be a simple polygon";
    }
  }
  return {};
}

struct ShapeProblem {
  std::string operator()(const Circle& c) const {
    if (std::isfinite(c.radius_m) && c.radius_m > 0.0) return {};
    return "shape: circle radius_m = " + number(c.radius_m) + ": must be finite and > 0";
  }
  std::string operator()(const Box& b) const {
    if (std::isfinite(b.half_length_m) && std::isfinite(b.half_width_m) && b.half_length_m > 0.0 &&
        b.half_width_m > 0.0)
      return {};
    return "shape: box half_length_m = " + number(b.half_length_m) + ", half_width_m = " +
           number(b.half_width_m) + ": must be finite and > 0";
  }
  std::string operator()(const Polygon& p) const { return polygon_problem(p.vertices); }
};

// Distance of the shape's farthest point from its local origin [m].
struct ShapeReach {
  double operator()(const Circle& c) const { return c.radius_m; }
  double operator()(const Box& b) const { return std::hypot(b.half_length_m, b.half_width_m); }
  double operator()(const Polygon& p) const {
    double r = 0.0;
    for (const Vec2& v : p.vertices) r = std::max(r, v.norm());
    return r;
  }
};

struct MotionProblem {
  std::string operator()(const Fixed&) const { return {}; }
  std::string operator()(const ConstantVelocity& c) const {
    if (!finite(c.velocity_mps)) return "motion: velocity_mps is not finite";
    if (c.velocity_mps.norm() > kMaxObstacleSpeed_mps)
      return "motion: velocity " + number(c.velocity_mps.norm()) + " m/s: must be at most 100 m/s";
    return {};
  }
  std::string operator()(const WaypointPath& w) const {
    if (w.points.size() < 2) return "motion: path needs >= 2 points";
    if (!(std::isfinite(w.speed_mps) && w.speed_mps > 0.0 && w.speed_mps <= kMaxObstacleSpeed_mps))
      return "motion: speed_mps = " + number(w.speed_mps) + ": must be in (0, 100]";
    for (std::size_t i = 0; i < w.points.size(); ++i) {
      if (!finite(w.points[i])) return "motion: path point " + std::to_string(i) + " is not finite";
      if (i > 0 && w.points[i] == w.points[i - 1])
        return "motion: path points " + std::to_string(i - 1) + " and " + std::to_string(i) +
               " coincide";
    }
    if (w.loop && w.points.back() == w.points.front())
      return "motion: the loop's last point repeats its first (a loop closes by itself: leave it out)";
    return {};
  }
};

}  // namespace

std::string obstacle_problem(const Obstacle& o) {
  if (!o.pose.finite()) return "pose: not finite";
  std::string p = std::visit(ShapeProblem{}, o.shape);
  if (p.empty()) p = std::visit(MotionProblem{}, o.motion);
  if (!p.empty()) return p;
  // within the world's extent (the spatial grid spans all obstacles); a path
  // places the shape at its points, else the pose does
  const double reach = std::visit(ShapeReach{}, o.shape);
  const auto beyond = [&](const Vec2& at) { return at.cwiseAbs().maxCoeff() + reach > kMaxWorldCoordinate_m; };
  const auto* path = std::get_if<WaypointPath>(&o.motion);
  const bool out = path ? std::any_of(path->points.begin(), path->points.end(), beyond) : beyond(o.pose.position());
  return out ? "extent: the shape reaches beyond 1e9 m of the origin in north or east" : "";
}

PathTable path_table(const Obstacle& o) {
  const auto* w = std::get_if<WaypointPath>(&o.motion);
  return w ? make_path_table(*w, std::visit(ShapeReach{}, o.shape)) : PathTable{};
}

double point_speed_mps(const Obstacle& o, const PathTable& path) {
  if (const auto* c = std::get_if<ConstantVelocity>(&o.motion)) return c->velocity_mps.norm();
  return std::holds_alternative<WaypointPath>(o.motion) ? path.point_speed_mps : 0.0;
}

Pose2 pose_at(const Obstacle& o, double t_s, const PathTable& path) {
  if (const auto* c = std::get_if<ConstantVelocity>(&o.motion)) {
    const Vec2 p = o.pose.position() + t_s * c->velocity_mps;
    return {p.x(), p.y(), o.pose.heading_rad};
  }
  if (const auto* w = std::get_if<WaypointPath>(&o.motion)) {
    if (path.cum.size() < 2 || !(path.cum.back() > 0.0)) return o.pose;
    return path_pose(*w, path, w->speed_mps * std::max(t_s, 0.0));
  }
  return o.pose;
}

}  // namespace brisa
