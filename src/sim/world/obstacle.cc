#include "sim/world/obstacle.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/units.h"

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
    return finite(c.velocity_mps) ? std::string() : "motion: velocity_mps is not finite";
  }
  std::string operator()(const WaypointPath& w) const {
    if (w.points.size() < 2) return "motion: path needs >= 2 points";
    if (!(std::isfinite(w.speed_mps) && w.speed_mps > 0.0))
      return "motion: speed_mps = " + number(w.speed_mps) + ": must be finite and > 0";
    for (std::size_t i = 0; i < w.points.size(); ++i) {
      if (!finite(w.points[i])) return "motion: path point " + std::to_string(i) + " is not finite";
      if (i > 0 && w.points[i] == w.points[i - 1])
        return "motion: path points " + std::to_string(i - 1) + " and " + std::to_string(i) +
               " coincide";
    }
    return {};
  }
};

// The legs of a path: heading of leg k, its length, and the turn at a corner.
struct PathLegs {
  const WaypointPath& w;
  const std::vector<double>& cum;
  int legs() const { return static_cast<int>(cum.size()) - 1; }
  double heading(int k) const {
    const Vec2 d = w.points[static_cast<std::size_t>((k + 1) % static_cast<int>(w.points.size()))] -
                   w.points[static_cast<std::size_t>(k)];
    return std::atan2(d.y(), d.x());
  }
  double length(int k) const { return cum[k + 1] - cum[k]; }
  // the corner between leg k and the next (none at a non-looping path's end)
  bool has_corner_after(int k) const { return w.loop || k + 1 < legs(); }
  int next(int k) const { return (k + 1) % legs(); }
  double turn_after(int k) const { return wrap_angle(heading(next(k)) - heading(k)); }
  // half the arc over which the heading turns there: the shape's reach, at
  // most half of either leg
  double blend_after(int k, double reach) const {
    return std::min({reach, 0.5 * length(k), 0.5 * length(next(k))});
  }
  static double wrap_angle(double a) { return std::remainder(a, kTwoPi); }
};

// Position and heading on a path at arc length s along it. The position
// follows the legs; the heading turns linearly in arc length through each
// corner, over the shape's reach either side of it (at most half a leg), so
// the shape's ends never jump.
Pose2 along_path(const WaypointPath& w, const std::vector<double>& cum, double s, double reach) {
  const PathLegs path{w, cum};
  const int n = static_cast<int>(w.points.size());
  const int legs = path.legs();
  const double total = cum.back();
  if (w.loop) {
    s = std::fmod(s, total);
    if (s < 0.0) s += total;
  } else {
    s = std::clamp(s, 0.0, total);
  }
  // leg k spans [cum[k], cum[k+1]]
  int k = static_cast<int>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin()) - 1;
  k = std::clamp(k, 0, legs - 1);
  const Vec2& a = w.points[k];
  const Vec2& b = w.points[(k + 1) % n];
  const double u = (s - cum[k]) / (cum[k + 1] - cum[k]);
  const Vec2 p = a + std::clamp(u, 0.0, 1.0) * (b - a);
  double heading = path.heading(k);
  const double into = s - cum[k], left = cum[k + 1] - s;
  const int prev = (k + legs - 1) % legs;
  if (path.has_corner_after(k)) {  // the corner at its end
    const double half = path.blend_after(k, reach);
    if (left < half) heading += path.turn_after(k) * (half - left) / (2.0 * half);
  }
  if (k > 0 || w.loop) {  // the corner at the leg's start
    const double half = path.blend_after(prev, reach);
    if (into < half) heading -= path.turn_after(prev) * (half - into) / (2.0 * half);
  }
  return {p.x(), p.y(), PathLegs::wrap_angle(heading)};
}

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

std::vector<double> path_lengths(const Motion& m) {
  const auto* w = std::get_if<WaypointPath>(&m);
  if (!w || w->points.size() < 2) return {};
  const std::size_t n = w->points.size(), legs = w->loop ? n : n - 1;
  std::vector<double> cum(legs + 1, 0.0);
  for (std::size_t k = 0; k < legs; ++k)
    cum[k + 1] = cum[k] + (w->points[(k + 1) % n] - w->points[k]).norm();
  return cum;
}

double point_speed_mps(const Obstacle& o, const std::vector<double>& path_cumulative_m) {
  if (const auto* c = std::get_if<ConstantVelocity>(&o.motion)) return c->velocity_mps.norm();
  const auto* w = std::get_if<WaypointPath>(&o.motion);
  if (!w || path_cumulative_m.size() < 2) return 0.0;
  // along the leg, plus the turn's rate (speed x turn / (2 half)) times the reach
  const double reach = std::visit(ShapeReach{}, o.shape);
  const PathLegs path{*w, path_cumulative_m};
  double rate_per_m = 0.0;
  for (int k = 0; k < path.legs(); ++k)
    if (path.has_corner_after(k) && path.blend_after(k, reach) > 0.0)
      rate_per_m = std::max(rate_per_m, std::abs(path.turn_after(k)) / (2.0 * path.blend_after(k, reach)));
  return w->speed_mps * (1.0 + rate_per_m * reach);
}

Pose2 pose_at(const Obstacle& o, double t_s, const std::vector<double>& path_cumulative_m) {
  if (const auto* c = std::get_if<ConstantVelocity>(&o.motion)) {
    const Vec2 p = o.pose.position() + t_s * c->velocity_mps;
    return {p.x(), p.y(), o.pose.heading_rad};
  }
  if (const auto* w = std::get_if<WaypointPath>(&o.motion)) {
    if (path_cumulative_m.size() < 2 || !(path_cumulative_m.back() > 0.0)) return o.pose;
    return along_path(*w, path_cumulative_m, w->speed_mps * std::max(t_s, 0.0), std::visit(ShapeReach{}, o.shape));
  }
  return o.pose;
}

}  // namespace brisa
