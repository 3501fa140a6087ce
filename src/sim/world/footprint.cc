#include "sim/world/footprint.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace brisa {

HullFootprint HullFootprint::eboat() {
  // spec §1.6: x in [-1.2547, +1.2447] m, beam 0.9584 m
  constexpr double kBow = 1.2447, kStern = -1.2547, kHalfBeam = 0.9584 / 2.0;
  constexpr double kHalfTransom = 0.40;
  const Vec2 v[] = {
      {kBow, 0.0},           {0.75, 0.40},          {0.20, kHalfBeam}, {-0.60, kHalfBeam},
      {kStern, kHalfTransom}, {kStern, -kHalfTransom}, {-0.60, -kHalfBeam}, {0.20, -kHalfBeam},
      {0.75, -0.40},
  };
  return HullFootprint(v, static_cast<int>(std::size(v)));
}

HullFootprint::HullFootprint(const Vec2* body_vertices, int n) {
  if (n < 3 || n > kMaxVertices)
    throw std::invalid_argument("hull footprint: " + std::to_string(n) + " vertices: needs 3.." +
                                std::to_string(kMaxVertices));
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(body_vertices[i].x()) || !std::isfinite(body_vertices[i].y()))
      throw std::invalid_argument("hull footprint: vertex " + std::to_string(i) + " is not finite");
    v_[i] = body_vertices[i];
  }
  for (int i = 0; i < n; ++i)
    if (v_[i] == v_[(i + 1) % n])
      throw std::invalid_argument("hull footprint: vertex " + std::to_string((i + 1) % n) + " repeats vertex " +
                                  std::to_string(i));
  n_ = n;
  if (signed_area(v_.data(), n) < 0.0) std::reverse(v_.begin(), v_.begin() + n);
  min_width_ = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Vec2& a = v_[i];
    const Vec2& b = v_[(i + 1) % n];
    const double len = (b - a).norm();
    double width = 0.0;
    for (int k = 0; k < n; ++k) {
      const double side = cross(b - a, v_[k] - a);
      if (side < -1e-12 * len * len || len == 0.0)  // tolerance: FMA makes cross(e, e) ~ -1e-17
        throw std::invalid_argument("hull footprint: not convex at vertex " + std::to_string(k));
      width = std::max(width, side / len);
    }
    min_width_ = std::min(min_width_, width);  // a caliper is flush with an edge at the minimum
    radius_ = std::max(radius_, a.norm());
  }
}

void HullFootprint::place(const Frame2& boat, const Frame2& to_frame, Vec2* out) const {
  for (int i = 0; i < n_; ++i) out[i] = to_frame.to_local(boat.to_world(v_[i]));
}

void HullFootprint::place(const Frame2& boat, Vec2* out) const {
  for (int i = 0; i < n_; ++i) out[i] = boat.to_world(v_[i]);
}

}  // namespace brisa
