#include "sim/sensors/imu.h"

#include "core/units.h"

namespace brisa {

Vec3 specific_force_at(const BoatState& s, const Vec6& nu_dot, const Mat3& R, double gravity,
                       const Vec3& r) {
  const Vec3 v = s.nu.head<3>();
  const Vec3 w = s.nu.tail<3>();
  const Vec3 a = nu_dot.head<3>() + w.cross(v) + nu_dot.tail<3>().cross(r) + w.cross(w.cross(r));
  const Vec3 g_b = gravity * R.row(2).transpose();  // NED (0, 0, g) in body axes
  return a - g_b;
}

void sample_imu(const BoatModel& m, const BoatState& s, const Vec6& nu_dot, const Mat3& R, Rng& rng,
                ImuReading& out) {
  const SensorParams& p = m.params.sensors;
  const double att = deg2rad(p.imu_attitude_noise_deg);
  const double gyro = deg2rad(p.imu_gyro_noise_dps);
  out.roll_rad = wrap_pi(s.eta[3] + att * rng.normal());
  out.pitch_rad = wrap_pi(s.eta[4] + att * rng.normal());
  out.heading_rad = wrap_2pi(s.eta[5] + att * rng.normal());
  for (int i = 0; i < 3; ++i) out.rate_radps[static_cast<std::size_t>(i)] = s.nu[3 + i] + gyro * rng.normal();
  const Vec3 f = specific_force_at(s, nu_dot, R, m.gravity, p.imu_m);
  for (int i = 0; i < 3; ++i)
    out.specific_force_mps2[static_cast<std::size_t>(i)] = f[i] + p.imu_accel_noise_mps2 * rng.normal();
}

}  // namespace brisa
