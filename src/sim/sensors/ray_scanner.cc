#include "sim/sensors/ray_scanner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"
#include "sim/body_point.h"
#include "sim/world/raycast.h"

namespace brisa {

std::string ray_scanner_problem(const RayScannerConfig& c) {
  if (!c.mount_m.allFinite()) return "mount_m: not finite";
  if (c.rays < 2 || c.rays > 100000) return "rays = " + std::to_string(c.rays) + ": must be 2..100000";
  if (!(c.half_fov_rad > 0.0 && c.half_fov_rad <= kPi)) return "half_fov_rad: must be in (0, pi]";
  if (!(c.min_range_m >= 0.0 && c.min_range_m < c.max_range_m && std::isfinite(c.max_range_m)))
    return "min_range_m, max_range_m: need 0 <= min < max, finite";
  if (!(c.noise_m >= 0.0 && std::isfinite(c.noise_m))) return "noise_m: must be finite and >= 0";
  if (!(c.rate_hz > 0.0 && std::isfinite(c.rate_hz))) return "rate_hz: must be finite and > 0";
  for (std::size_t k = 0; k < kScanSectors; ++k)
    if (c.sectors[k].first < 0 || c.sectors[k].first > c.sectors[k].last || c.sectors[k].last >= c.rays)
      return "sectors[" + std::to_string(k) + "]: need 0 <= first <= last < rays";
  return {};
}

RayScannerConfig ray_scanner_config(const SensorParams& p) {
  RayScannerConfig c;
  c.mount_m = p.ray_scanner_m;
  c.rate_hz = p.ray_scanner_rate_hz;
  c.noise_m = p.ray_scanner_noise_m;
  c.min_range_m = p.ray_scanner_min_range_m;
  c.max_range_m = p.ray_scanner_max_range_m;
  return c;
}

RayScanner::RayScanner(const RayScannerConfig& c) : config_(c), clock_(1.0 / (c.rate_hz > 0 ? c.rate_hz : 1.0)) {
  const std::string problem = ray_scanner_problem(c);
  if (!problem.empty()) throw std::invalid_argument("ray scanner: " + problem);
  step_ = 2.0 * c.half_fov_rad / (c.rays - 1);
  const std::size_t n = static_cast<std::size_t>(c.rays);
  body_dirs_.resize(n);
  world_dirs_.resize(n);
  best_.resize(n);
  reading_.ranges_m.assign(n, c.max_range_m);
  reading_.obstacle.assign(n, -1);
  reading_.sectors_m.fill(c.max_range_m);
  for (int i = 0; i < c.rays; ++i) body_dirs_[i] = Vec2(std::cos(bearing_rad(i)), std::sin(bearing_rad(i)));
}

void RayScanner::reset() {
  clock_.reset();
  static_cast<SampleStamp&>(reading_) = SampleStamp{};
  std::fill(reading_.ranges_m.begin(), reading_.ranges_m.end(), config_.max_range_m);
  std::fill(reading_.obstacle.begin(), reading_.obstacle.end(), -1);
  reading_.sectors_m.fill(config_.max_range_m);
  reading_.pose_valid = true;
}

// Rays that may meet obstacle `i` (its bounding circle's angular window), cast in its local frame.
void RayScanner::cast(const ObstacleSet& set, int i, const Frame2& fr, const Vec2& origin, double heading) {
  const ObstacleBody& b = set.body(i);
  const Vec2 rel = set.bound_centre(i, fr) - origin;
  const double d = rel.norm();
  int lo = 0, hi = config_.rays - 1;
  double centre = 0.0, half = kPi;
  if (d > b.bound_m) {  // outside the bounding circle: only rays within asin(R / d) of its centre
    centre = wrap_pi(std::atan2(rel.y(), rel.x()) - heading);
    half = std::asin(b.bound_m / d) + 1e-9;
  }
  Ray2 ray;
  ray.origin = fr.to_local(origin);
  ray.t_min = config_.min_range_m;
  const Vec2* verts = set.vertices(i);
  // the window [centre - half, centre + half], also shifted by -+2 pi (a wide field of view)
  for (const double shift : {0.0, -kTwoPi, kTwoPi}) {
    const double c = centre + shift;
    if (half >= kPi) {
      if (shift != 0.0) break;
    } else {
      const double last = config_.rays - 1.0;  // clamp in double: no int overflow
      lo = static_cast<int>(std::clamp(std::ceil((config_.half_fov_rad - c - half) / step_), 0.0, last + 1.0));
      hi = static_cast<int>(std::clamp(std::floor((config_.half_fov_rad - c + half) / step_), -1.0, last));
    }
    for (int k = lo; k <= hi; ++k) {
      ray.dir = fr.rot.inverse(world_dirs_[k]);
      ray.t_max = best_[k];
      double t;
      switch (b.kind) {
        case ShapeKind::circle: t = ray_circle(ray, b.radius_m); break;
        case ShapeKind::box: t = ray_box(ray, b.half_x_m, b.half_y_m); break;
        default: t = ray_polygon(ray, verts, b.vertex_count); break;
      }
      if (t < best_[k]) {  // false for NaN (no hit)
        best_[k] = t;
        reading_.obstacle[k] = i;
      }
    }
  }
}

void RayScanner::scan(const ObstacleSet& set, const Vec2& origin_ne, double heading_rad, double t_s, Rng& rng) {
  const int n = config_.rays;
  std::fill(best_.begin(), best_.end(), config_.max_range_m);
  std::fill(reading_.obstacle.begin(), reading_.obstacle.end(), -1);
  reading_.pose_valid = origin_ne.allFinite() && std::isfinite(heading_rad) && std::isfinite(t_s);
  if (reading_.pose_valid) {
    const Rot2 boat(heading_rad);
    for (int k = 0; k < n; ++k) world_dirs_[k] = boat.apply(body_dirs_[k]);
    set.for_each_within(origin_ne, config_.max_range_m, t_s,
                        [&](int i, const Frame2& fr) { cast(set, i, fr, origin_ne, heading_rad); });
  }
  const bool every_ray = !config_.noise_on_hits_only;
  for (int k = 0; k < n; ++k) {
    const bool hit = reading_.obstacle[k] >= 0;
    const double z = hit || every_ray ? rng.normal() : 0.0;  // in ray order (fixed stream use)
    reading_.ranges_m[k] =
        hit ? std::clamp(best_[k] + config_.noise_m * z, config_.min_range_m, config_.max_range_m) : config_.max_range_m;
  }
  for (std::size_t s = 0; s < kScanSectors; ++s) {
    const ScanSector& sec = config_.sectors[s];
    reading_.sectors_m[s] = *std::min_element(reading_.ranges_m.begin() + sec.first,
                                              reading_.ranges_m.begin() + sec.last + 1);
  }
  reading_.t_s = t_s;
  reading_.valid = true;
  reading_.fresh = true;
  ++reading_.count;
}

void RayScanner::scan(const ObstacleSet& set, const Pose2& boat, double t_s, Rng& rng) {
  const Vec2 origin = Frame2(boat).to_world(config_.mount_m.head<2>());
  scan(set, origin, boat.heading_rad, t_s, rng);
}

void RayScanner::scan(const ObstacleSet& set, const BoatState& s, const Mat3& R, Rng& rng) {
  const Vec3 p = point_position_n(s, R, config_.mount_m);
  scan(set, Vec2(p.x(), p.y()), s.eta[5], s.time_s, rng);
}

void RayScanner::clear(double t_s) {
  std::fill(reading_.ranges_m.begin(), reading_.ranges_m.end(), config_.max_range_m);
  std::fill(reading_.obstacle.begin(), reading_.obstacle.end(), -1);
  reading_.sectors_m.fill(config_.max_range_m);
  reading_.pose_valid = std::isfinite(t_s);
  reading_.t_s = t_s;
  reading_.valid = true;
  reading_.fresh = true;
  ++reading_.count;
}

bool RayScanner::update(const ObstacleSet& set, const BoatState& s, const Mat3& R, Rng& rng) {
  reading_.fresh = false;
  if (!clock_.due(s.time_s)) return false;
  scan(set, s, R, rng);
  return true;
}

}  // namespace brisa
