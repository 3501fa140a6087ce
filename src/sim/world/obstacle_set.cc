#include "sim/world/obstacle_set.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace brisa {
namespace {

// Appends the outline's vertices (positive orientation) and fills the body.
void prepare(const Shape& s, ObstacleBody& b, std::vector<Vec2>& vertices) {
  b.first_vertex = static_cast<int>(vertices.size());
  if (const auto* c = std::get_if<Circle>(&s)) {
    b.kind = ShapeKind::circle;
    b.radius_m = b.bound_m = c->radius_m;
    return;
  }
  if (const auto* x = std::get_if<Box>(&s)) {
    b.kind = ShapeKind::box;
    b.half_x_m = x->half_length_m;
    b.half_y_m = x->half_width_m;
    const double hx = b.half_x_m, hy = b.half_y_m;
    for (const Vec2& v : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)}) vertices.push_back(v);
  } else {
    b.kind = ShapeKind::polygon;
    const std::vector<Vec2>& v = std::get<Polygon>(s).vertices;
    const std::size_t at = vertices.size();
    vertices.insert(vertices.end(), v.begin(), v.end());
    if (signed_area(vertices.data() + at, static_cast<int>(v.size())) < 0.0)
      std::reverse(vertices.begin() + static_cast<std::ptrdiff_t>(at), vertices.end());
  }
  b.vertex_count = static_cast<int>(vertices.size()) - b.first_vertex;
  // a polygon given in world coordinates lies far from its local origin:
  // bound it about its box centre instead (a tight circle for the scanner's cull)
  Aabb2 box;
  for (int k = 0; k < b.vertex_count; ++k) box.add(vertices[b.first_vertex + k]);
  b.bound_centre = 0.5 * (box.lo + box.hi);
  b.bound_m = 0.0;
  for (int k = 0; k < b.vertex_count; ++k)
    b.bound_m = std::max(b.bound_m, (vertices[b.first_vertex + k] - b.bound_centre).norm());
}

}  // namespace

ObstacleSet::ObstacleSet(std::vector<Obstacle> obstacles, double cell_m)
    : obstacles_(std::move(obstacles)) {
  const std::size_t n = obstacles_.size();
  bodies_.resize(n);
  frames_.resize(n);
  paths_.resize(n);
  std::vector<Aabb2> static_boxes;
  for (std::size_t i = 0; i < n; ++i) {
    const Obstacle& o = obstacles_[i];
    const std::string problem = obstacle_problem(o);
    if (!problem.empty())
      throw std::invalid_argument("obstacle " + std::to_string(i) +
                                  (o.name.empty() ? "" : " (" + o.name + ")") + ": " + problem);
    ObstacleBody& b = bodies_[i];
    prepare(o.shape, b, vertices_);
    b.moving = !std::holds_alternative<Fixed>(o.motion);
    paths_[i] = path_table(o);
    frames_[i] = Frame2(o.pose);
    max_speed_ = std::max(max_speed_, point_speed_mps(o, paths_[i]));
    if (b.moving) {
      moving_.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    Aabb2 box;
    if (b.kind == ShapeKind::circle) {
      box = Aabb2::around(frames_[i].origin, b.radius_m);
    } else {
      for (int k = 0; k < b.vertex_count; ++k) box.add(frames_[i].to_world(vertices_[b.first_vertex + k]));
    }
    static_.push_back(static_cast<std::uint32_t>(i));
    static_boxes.push_back(box);
  }
  grid_.build(static_boxes, cell_m);
}

Pose2 ObstacleSet::pose(int i, double t_s) const {
  return bodies_[i].moving ? pose_at(obstacles_[i], t_s, paths_[i]) : obstacles_[i].pose;
}

}  // namespace brisa
