// Shared set-up of the sensor tests: the E-Boat model (loaded once), copies
// with chosen noise, and hand-set states.
#pragma once

#include <cmath>

#include "core/rotation.h"
#include "sim/io/boat_yaml.h"
#include "sim/model/boat_model.h"
#include "sim/state.h"
#include "sim/world.h"

namespace brisa::test {

inline const BoatModel& eboat() {
  static const BoatModel m = load_boat(BRISA_DATA_DIR "/boats/eboat.yaml");
  return m;
}

/// The E-Boat with every sensor noise set to 0.
inline BoatModel eboat_noiseless() {
  BoatModel m = eboat();
  SensorParams& p = m.params.sensors;
  p.wind_speed_noise_mps = p.wind_angle_noise_deg = 0.0;
  p.gps_horizontal_noise_m = 0.0;
  p.imu_attitude_noise_deg = p.imu_gyro_noise_dps = p.imu_accel_noise_mps2 = 0.0;
  p.speed_log_noise_mps = 0.0;
  return m;
}

/// A state at rest with the given pose (depth z [m], angles [rad]).
inline BoatState still_state(double heading_rad = 0.0, double roll_rad = 0.0, double pitch_rad = 0.0,
                             double z_m = 0.0) {
  BoatState s;
  s.eta << 0.0, 0.0, z_m, roll_rad, pitch_rad, heading_rad;
  return s;
}

inline Mat3 rotation_of(const BoatState& s) { return rzyx(s.eta[3], s.eta[4], s.eta[5]); }

/// A world with wind `speed` [m/s] blowing FROM compass `from_rad`.
inline World wind_world(double speed_mps, double from_rad) {
  World w;
  w.wind.set_from(speed_mps, from_rad);
  return w;
}

}  // namespace brisa::test
