#include "rl/observation.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"
#include "core/units.h"
#include "sim/sensors/speed_log.h"
#include "sim/sensors/wind_sensor.h"

namespace brisa::rl {

NavValues nav_values(const BoatModel& m, const World& w, const BoatState& s, const Vec2& waypoint_ne) {
  NavValues v;
  const Mat3 R = rzyx(s.eta[3], s.eta[4], s.eta[5]);
  const double dn = waypoint_ne.x() - s.eta[0], de = waypoint_ne.y() - s.eta[1];
  v.distance_m = std::hypot(dn, de);
  v.trajectory_angle_rad = v.distance_m > 0.0 ? wrap_pi(std::atan2(de, dn) - s.eta[5]) : 0.0;
  v.surge_mps = surge_through_water(w, s, R);
  const ApparentWind a = apparent_wind_at(w, s, R, m.params.sensors.wind_sensor_m);
  v.aws_mps = a.speed_mps;
  v.awa_rad = a.angle_rad;
  return v;
}

// Yara measured the AWA from the stern: AWA_Yara = sign(AWA) pi - AWA (docs/sensors.md).
static double yara_awa(double awa_rad) {
  if (awa_rad == 0.0) return kPi;
  return std::copysign(kPi, awa_rad) - awa_rad;
}

double raw_observation(ObsKind k, const NavValues& nav, const BoatState& s) {
  switch (k) {
    case ObsKind::distance: return nav.distance_m;
    case ObsKind::trajectory_angle: return nav.trajectory_angle_rad;
    case ObsKind::trajectory_angle_yara: return -nav.trajectory_angle_rad;
    case ObsKind::surge: return nav.surge_mps;
    case ObsKind::aws: return nav.aws_mps;
    case ObsKind::awa: return nav.awa_rad;
    case ObsKind::awa_yara: return nav.aws_mps > 0.0 ? yara_awa(nav.awa_rad) : 0.0;
    case ObsKind::sheet: return s.sheet_limit_rad;
    case ObsKind::boom: return s.boom_rad;
    case ObsKind::rudder: return s.rudder_rad;
    case ObsKind::propeller: return static_cast<double>(s.propeller_level);
    case ObsKind::roll: return s.eta[3];
    case ObsKind::sector_port_outer:
    case ObsKind::sector_port:
    case ObsKind::sector_ahead:
    case ObsKind::sector_starboard:
    case ObsKind::sector_starboard_outer:
      return nav.sectors_m[static_cast<std::size_t>(static_cast<int>(k) - static_cast<int>(ObsKind::sector_port_outer))];
  }
  return 0.0;
}

float scale_observation(double x, double low, double high) {
  const double y = 2.0 * (x - low) / (high - low) - 1.0;
  if (!(y == y)) return 0.0f;  // NaN: flagged by the env as divergence
  return static_cast<float>(std::clamp(y, -1.0, 1.0));
}

void default_range(ObsKind k, double d_max_m, double& low, double& high) {
  switch (k) {
    case ObsKind::distance: low = 0.0, high = d_max_m; return;
    case ObsKind::trajectory_angle:
    case ObsKind::trajectory_angle_yara:
    case ObsKind::awa:
    case ObsKind::awa_yara:
    case ObsKind::roll: low = -kPi, high = kPi; return;
    case ObsKind::surge: low = -10.0, high = 10.0; return;
    case ObsKind::aws: low = 0.0, high = 30.0; return;
    case ObsKind::sheet: low = 0.0, high = kPi / 2; return;
    case ObsKind::boom: low = -kPi / 2, high = kPi / 2; return;
    case ObsKind::rudder: low = -deg2rad(60.0), high = deg2rad(60.0); return;
    case ObsKind::propeller: low = -5.0, high = 5.0; return;
    case ObsKind::sector_port_outer:
    case ObsKind::sector_port:
    case ObsKind::sector_ahead:
    case ObsKind::sector_starboard:
    case ObsKind::sector_starboard_outer: low = 0.0, high = 60.0; return;
  }
}

void write_observation(std::span<const ObsTerm> terms, const NavValues& nav, const BoatState& s,
                       double d_max_m, float* out) {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const ObsTerm& t = terms[i];
    const double high = t.high ? *t.high : d_max_m;
    out[i] = scale_observation(raw_observation(t.kind, nav, s), t.low, high);
  }
}

}  // namespace brisa::rl
