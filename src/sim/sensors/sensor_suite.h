// SensorSuite: every sensor of one boat (docs/sensors.md). Call update()
// after every physics step; each sensor samples on its own simulation-time
// grid t = k / rate (the first update after reset() samples them all, so
// readings are valid from then on) and otherwise holds its last value.
// Noise comes from the Rng passed in (the BoatState's), drawn in a fixed
// order and only when a sensor samples: same seed and same call sequence
// -> same readings. The bow ray scanner scans the obstacles given to
// update() (none: nothing is cast) and draws its noise from a stream of its
// own, seeded at reset(), so it never shifts the other sensors' noise.
// update() never allocates.
#pragma once

#include <cstdint>

#include "core/rng.h"
#include "core/types.h"
#include "sim/model/boat_model.h"
#include "sim/sensors/gps.h"
#include "sim/sensors/ray_scanner.h"
#include "sim/sensors/readings.h"
#include "sim/sensors/sample_clock.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/world.h"
#include "sim/world/obstacle_set.h"

namespace brisa {

/// Where the sensor-array vector takes its navigation terms from.
enum class ArraySource {
  measured,  ///< latest readings: GPS position, IMU heading / roll, speed log, wind sensor
  truth,     ///< the state, noise-free, at the body origin (as Yara's plugin)
};

/// derive_seed() stream of the ray scanner's own noise: reset(seed) seeds it
/// with derive_seed(seed, kScanNoiseStream) (streams in use: 1 wave phases,
/// 7 the RL envs' boat noise).
inline constexpr std::uint64_t kScanNoiseStream = 11;

/// Settings not (yet) in the boat file.
struct SensorOptions {
  double origin_alt_m = 0.0;               ///< ellipsoidal height of the NED origin [m]
  double gps_vertical_noise_ratio = 2.0;   ///< sigma_down / sigma_horizontal [1]
  double gps_velocity_noise_hz = 1.0 / 30.0;  ///< sigma_velocity / sigma_horizontal [1/s]
  ArraySource array_source = ArraySource::measured;
};

class SensorSuite {
 public:
  /// Rates, mounts and noise from m.params.sensors; GPS origin of the scenario.
  SensorSuite(const BoatModel& m, double origin_lat_deg, double origin_lon_deg,
              const SensorOptions& options = {});

  /// Invalidates every reading and restarts the sample grids (new episode)
  /// and the scanner's noise stream at derive_seed(seed, kScanNoiseStream)
  /// (the scenario / episode seed).
  void reset(std::uint64_t seed = 0);

  /// Samples the sensors that are due at s.time_s. m must be the model given
  /// to the constructor; d the StepData of the latest step (its nu_dot feeds
  /// the accelerometer); rng the noise stream (normally the state's);
  /// waypoint_ne (north, east) [m] may be null; obstacles (at time s.time_s)
  /// is what the ray scanner sees: null or empty -> nothing is cast and
  /// every ray reads max range.
  void update(const BoatModel& m, const World& w, const BoatState& s, const StepData& d, Rng& rng,
              const Vec2* waypoint_ne, const ObstacleSet* obstacles = nullptr) {
    update_at(s.time_s, m, w, s, d, rng, waypoint_ne, obstacles);
  }
  /// The same with the sample clocks at t_s: a run passes its step time k dt,
  /// which does not drift as the state's summed time_s does (by 1e-6 s after
  /// about 7 h at dt 0.01, when a sample would come a step late).
  void update_at(double t_s, const BoatModel& m, const World& w, const BoatState& s, const StepData& d, Rng& rng,
                 const Vec2* waypoint_ne, const ObstacleSet* obstacles = nullptr);

  const SensorReadings& readings() const { return readings_; }
  /// True when the sensor-array vector was sampled on the latest update().
  bool sampled_array_this_step() const { return readings_.array.fresh; }
  /// True when the ray scanner sampled on the latest update().
  bool scanned_this_step() const { return readings_.scan.fresh; }
  /// The ray scanner; its reading() is the full scan of the latest sample.
  const RayScanner& scanner() const { return scanner_; }
  const SensorOptions& options() const { return options_; }
  const Gps& gps() const { return gps_; }

 private:
  SensorOptions options_;
  Gps gps_;
  GpsNoise gps_noise_;
  SampleClock wind_clock_, gps_clock_, imu_clock_, log_clock_, array_clock_, scan_clock_;
  RayScanner scanner_;
  Rng scan_rng_;  ///< the scanner's own noise stream
  SensorReadings readings_;
};

}  // namespace brisa
