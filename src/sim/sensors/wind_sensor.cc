#include "sim/sensors/wind_sensor.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/body_point.h"

namespace brisa {

ApparentWind deck_plane_wind(const Vec3& va) {
  ApparentWind a;
  a.speed_mps = std::hypot(va.x(), va.y());  // deck plane
  // the air goes along va, so it comes from -va; calm -> 0 (not atan2(-0, -0) = -pi)
  a.angle_rad = a.speed_mps > 0.0 ? wrap_pi(std::atan2(-va.y(), -va.x())) : 0.0;
  return a;
}

ApparentWind apparent_wind_at(const World& w, const BoatState& s, const Mat3& R, const Vec3& r_b) {
  // true wind at the sensor height, into body axes, minus the sensor's own velocity
  const Vec3 wind_n = w.wind.at_height(point_height(s, R, r_b));
  return deck_plane_wind(R.transpose() * wind_n - point_velocity_b(s, r_b));
}

void sample_wind_sensor(const SensorParams& p, const World& w, const BoatState& s, const Mat3& R,
                        Rng& rng, WindSensorReading& out) {
  const ApparentWind a = apparent_wind_at(w, s, R, p.wind_sensor_m);
  const double n_speed = rng.normal();
  const double n_angle = rng.normal();
  out.aws_mps = std::max(0.0, a.speed_mps + p.wind_speed_noise_mps * n_speed);
  out.awa_rad = wrap_pi(a.angle_rad + deg2rad(p.wind_angle_noise_deg) * n_angle);
}

}  // namespace brisa
