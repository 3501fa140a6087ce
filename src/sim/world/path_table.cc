#include "sim/world/path_table.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/world/obstacle.h"

namespace brisa {

namespace {

// Leg k runs from points[k] to points[k + 1] (the closing leg last for a loop).
Vec2 leg_vector(const WaypointPath& w, std::size_t k) { return w.points[(k + 1) % w.points.size()] - w.points[k]; }

// The leg holding arc length x in [0, total].
int leg_at(const std::vector<double>& cum, double x) {
  const int k = static_cast<int>(std::upper_bound(cum.begin(), cum.end(), x) - cum.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(cum.size()) - 2);
}

// h(s), the legs' heading, for any s: a loop repeats with its winding per
// lap, an open path keeps its first and last legs' headings beyond its ends.
double heading_at(const WaypointPath& w, const PathTable& t, double s) {
  const double total = t.cum.back();
  if (!w.loop) return t.heading[static_cast<std::size_t>(leg_at(t.cum, std::clamp(s, 0.0, total)))];
  const double laps = std::floor(s / total);
  return t.heading[static_cast<std::size_t>(leg_at(t.cum, s - laps * total))] + laps * t.winding_rad;
}

// The integral of h from 0 to s. A loop: with s = x + m L (x in [0, L)),
// I = I(x) + m I(L) + W (m x + L m (m - 1) / 2), since h(s + L) = h(s) + W.
double integral_at(const WaypointPath& w, const PathTable& t, double s) {
  const double total = t.cum.back();
  const auto within = [&](double x) {
    const auto k = static_cast<std::size_t>(leg_at(t.cum, x));
    return t.integral[k] + t.heading[k] * (x - t.cum[k]);
  };
  if (w.loop) {
    const double m = std::floor(s / total), x = s - m * total;
    return within(x) + m * t.integral.back() + t.winding_rad * (m * x + total * m * (m - 1.0) / 2.0);
  }
  if (s < 0.0) return t.heading.front() * s;
  if (s > total) return t.integral.back() + t.heading.back() * (s - total);
  return within(s);
}

// The windowed heading: (I(s + r) - I(s - r)) / 2r; the leg's own heading
// where no corner lies within r.
double smoothed_heading(const WaypointPath& w, const PathTable& t, double s) {
  const double r = t.half_window_m;
  const auto k = static_cast<std::size_t>(leg_at(t.cum, s));
  if (!(r > 0.0) || (s - r >= t.cum[k] && s + r <= t.cum[k + 1])) return heading_at(w, t, s);
  return (integral_at(w, t, s + r) - integral_at(w, t, s - r)) / (2.0 * r);
}

}  // namespace

PathTable make_path_table(const WaypointPath& w, double reach_m) {
  PathTable t;
  const std::size_t n = w.points.size();
  if (n < 2) return t;
  const std::size_t legs = w.loop ? n : n - 1;
  t.cum.assign(legs + 1, 0.0);
  t.heading.assign(legs, 0.0);
  t.integral.assign(legs + 1, 0.0);
  for (std::size_t k = 0; k < legs; ++k) {
    const Vec2 d = leg_vector(w, k);
    const double psi = std::atan2(d.y(), d.x());
    t.heading[k] = k == 0 ? psi : t.heading[k - 1] + std::remainder(psi - t.heading[k - 1], kTwoPi);
    t.cum[k + 1] = t.cum[k] + d.norm();
    t.integral[k + 1] = t.integral[k] + t.heading[k] * (t.cum[k + 1] - t.cum[k]);
  }
  if (w.loop) {  // leg 0 again after the closing leg
    const double back = t.heading.back();
    t.winding_rad = back + std::remainder(t.heading.front() - back, kTwoPi) - t.heading.front();
  }
  const double total = t.cum.back();
  t.half_window_m = std::min(std::max(reach_m, 0.0), 0.5 * total);
  // The fastest point: the path speed plus the reach times the turn rate
  // v (h(s + r) - h(s - r)) / 2r, which is constant between the arc lengths
  // cum_k +- r (a loop's taken modulo its length): its largest |value| is at
  // one of the midpoints between them.
  double turn = 0.0;  // the largest |h(s + r) - h(s - r)|
  const double r = t.half_window_m;
  if (r > 0.0) {
    std::vector<double> edges = {0.0, total};
    for (const double c : t.cum)
      for (const double e : {c - r, c + r})
        for (const double x : {e - total, e, e + total})
          if (x > 0.0 && x < total && (w.loop || x == e)) edges.push_back(x);
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const double s = 0.5 * (edges[i] + edges[i + 1]);
      turn = std::max(turn, std::abs(heading_at(w, t, s + r) - heading_at(w, t, s - r)));
    }
  }
  t.point_speed_mps = w.speed_mps * (1.0 + (r > 0.0 ? reach_m * turn / (2.0 * r) : 0.0));
  return t;
}

Pose2 path_pose(const WaypointPath& w, const PathTable& t, double s) {
  const double total = t.cum.back();
  if (w.loop) {
    s = std::fmod(s, total);
    if (s < 0.0) s += total;
  } else {
    s = std::clamp(s, 0.0, total);
  }
  const auto k = static_cast<std::size_t>(leg_at(t.cum, s));
  const double u = (s - t.cum[k]) / (t.cum[k + 1] - t.cum[k]);
  const Vec2 p = w.points[k] + std::clamp(u, 0.0, 1.0) * leg_vector(w, k);
  return {p.x(), p.y(), std::remainder(smoothed_heading(w, t, s), kTwoPi)};
}

}  // namespace brisa
