#include "sim/sensors/sensor_suite.h"

#include "core/rotation.h"
#include "sim/sensors/imu.h"
#include "sim/sensors/sensor_array.h"
#include "sim/sensors/speed_log.h"
#include "sim/sensors/wind_sensor.h"

namespace brisa {

namespace {

// stamps a reading sampled (or not) at t
bool tick(SampleClock& clock, double t, SampleStamp& stamp) {
  stamp.fresh = clock.due(t);
  if (stamp.fresh) {
    stamp.t_s = t;
    stamp.valid = true;
    ++stamp.count;
  }
  return stamp.fresh;
}

}  // namespace

SensorSuite::SensorSuite(const BoatModel& m, double origin_lat_deg, double origin_lon_deg,
                         const SensorOptions& options)
    : options_(options),
      gps_(origin_lat_deg, origin_lon_deg, options.origin_alt_m),
      scanner_([&] {
        RayScannerConfig c = ray_scanner_config(m.params.sensors);
        c.noise_on_hits_only = true;  // its own stream: no draws for rays that see nothing
        return c;
      }()) {
  const SensorParams& p = m.params.sensors;
  gps_noise_.horizontal_m = p.gps_horizontal_noise_m;
  gps_noise_.vertical_m = options.gps_vertical_noise_ratio * p.gps_horizontal_noise_m;
  gps_noise_.velocity_mps = options.gps_velocity_noise_hz * p.gps_horizontal_noise_m;
  wind_clock_ = SampleClock(1.0 / p.wind_rate_hz);
  gps_clock_ = SampleClock(1.0 / p.gps_rate_hz);
  imu_clock_ = SampleClock(1.0 / p.imu_rate_hz);
  log_clock_ = SampleClock(1.0 / p.speed_log_rate_hz);
  array_clock_ = SampleClock(p.sensor_array_period_s);
  scan_clock_ = SampleClock(1.0 / p.ray_scanner_rate_hz);
  reset();
}

void SensorSuite::reset(std::uint64_t seed) {
  for (SampleClock* c : {&wind_clock_, &gps_clock_, &imu_clock_, &log_clock_, &array_clock_, &scan_clock_})
    c->reset();
  readings_ = SensorReadings{};
  readings_.scan.sectors_m.fill(scanner_.config().max_range_m);
  scanner_.reset();
  scan_rng_.reseed(derive_seed(seed, kScanNoiseStream));
}

void SensorSuite::update_at(double t, const BoatModel& m, const World& w, const BoatState& s, const StepData& d,
                            Rng& rng, const Vec2* waypoint_ne, const ObstacleSet* obstacles) {
  SensorReadings& r = readings_;
  const bool wind = tick(wind_clock_, t, r.wind);
  const bool gps = tick(gps_clock_, t, r.gps);
  const bool imu = tick(imu_clock_, t, r.imu);
  const bool log = tick(log_clock_, t, r.speed_log);
  const bool array = tick(array_clock_, t, r.array);
  const bool scan = tick(scan_clock_, t, r.scan);
  const bool cast = scan && obstacles != nullptr && obstacles->size() > 0;
  if (scan && !cast) {  // nothing to see: cast nothing, draw nothing
    scanner_.clear(t);
    r.scan.sectors_m = scanner_.reading().sectors_m;
    r.scan.scanned = false;
    r.scan.pose_valid = scanner_.reading().pose_valid;
  }
  if (!(wind || gps || imu || log || array || cast)) return;

  // fixed order: wind, GPS, IMU, speed log, then the array (no draws); the
  // scanner draws from its own stream only
  const SensorParams& p = m.params.sensors;
  const Mat3 R = rzyx(s.eta[3], s.eta[4], s.eta[5]);
  if (cast) {
    scanner_.scan(*obstacles, s, R, scan_rng_);
    r.scan.sectors_m = scanner_.reading().sectors_m;
    r.scan.scanned = true;
    r.scan.pose_valid = scanner_.reading().pose_valid;
  }
  if (wind) sample_wind_sensor(p, w, s, R, rng, r.wind);
  if (gps) gps_.sample(p.gps_antenna_m, gps_noise_, s, R, rng, r.gps);
  if (imu) sample_imu(m, s, d.nu_dot, R, rng, r.imu);
  if (log) sample_speed_log(p, w, s, R, rng, r.speed_log);
  if (!array) return;

  ArrayInputs in;
  if (options_.array_source == ArraySource::measured) {
    in = {r.gps.north_m, r.gps.east_m, r.imu.heading_rad, r.imu.roll_rad,
          r.speed_log.surge_mps, r.wind.aws_mps, r.wind.awa_rad};
  } else {
    const ApparentWind a = apparent_wind_at(w, s, R, p.wind_sensor_m);
    in = {s.eta[0], s.eta[1], s.eta[5], s.eta[3], surge_through_water(w, s, R), a.speed_mps,
          a.angle_rad};
  }
  compose_sensor_array(in, s, waypoint_ne, r.array);
}

}  // namespace brisa
