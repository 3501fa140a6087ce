#include "common.h"

#include "core/units.h"

namespace brisa::pid_experiments {

SailingPid task_pid(const agents::PidTaskLayout& l, const rl::TaskSpec& t, const PidParams& p) {
  return SailingPid(p, l.limits(t.control_period_s));
}

PidParams course_holder() {
  PidParams p;
  p.beat_angle_rad = 0.0;
  return p;
}

std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (double x = from; x <= to + 1e-9; x += step) v.push_back(x);
  return v;
}

double quantile(const std::vector<double>& sorted, double q) {
  return sorted.empty() ? kNaN : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
}

Held held_course(Episode& e, const SailingPid& hold, double wind_mps, double twa_deg, double sheet_deg) {
  const double twa = deg2rad(twa_deg);
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = twa;
  o.waypoint_distance_m = kFarM, o.waypoint_bearing_rad = twa;
  e.reset(o);
  double sum = 0.0, awa = 0.0;
  int n = 0;
  for (int k = 1; k <= 60; ++k) {
    if (!e.step(hold, sheet_deg >= 0.0 ? deg2rad(sheet_deg) : -1.0)) return {};
    if (k > 40) sum += e.state().nu[0], awa += e.awa(), ++n;
  }
  return {sum / n, rad2deg(awa / n)};
}


}  // namespace brisa::pid_experiments
