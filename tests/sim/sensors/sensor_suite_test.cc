// SensorSuite: sample grids (rates), noise statistics, zero noise exact,
// determinism from the seed, reset.
#include "sim/sensors/sensor_suite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/units.h"
#include "sensor_fixture.h"
#include "sim/body_point.h"
#include "sim/sensors/imu.h"
#include "sim/sensors/speed_log.h"
#include "sim/sensors/wind_sensor.h"
#include "sim/simulator.h"

namespace brisa {
namespace {

using test::rotation_of;
using test::still_state;

struct Stats {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  void add(double x) { sum += x; sum2 += x * x; ++n; }
  double mean() const { return sum / n; }
  double stddev() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

void expect_noise(const Stats& s, double sigma, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_NEAR(s.stddev(), sigma, 0.1 * sigma);
  EXPECT_NEAR(s.mean(), 0.0, 5.0 * sigma / std::sqrt(s.n));
}

TEST(SensorSuiteTest, NoiseStandardDeviationsMatchTheBoatFile) {
  const BoatModel& m = test::eboat();
  const SensorParams& p = m.params.sensors;
  SensorSuite suite(m, -22.87, -43.15);
  BoatState s = still_state(deg2rad(100.0), deg2rad(5.0), 0.0, 0.3);
  s.nu << 1.5, 0.1, 0.0, 0.01, 0.02, 0.03;
  const World w = test::wind_world(6.0, deg2rad(150.0));
  const StepData d;
  const Mat3 R = rotation_of(s);
  const ApparentWind aw = apparent_wind_at(w, s, R, p.wind_sensor_m);
  const Vec3 ant = point_position_n(s, R, p.gps_antenna_m);
  const Vec3 f = specific_force_at(s, d.nu_dot, R, m.gravity, p.imu_m);
  Rng rng(42);
  Stats aws, awa, north, east, down, roll, heading, gyro, accel, log;
  for (int k = 0; k < 10000; ++k) {
    s.time_s = k;  // on every sensor's grid
    suite.update(m, w, s, d, rng, nullptr);
    const SensorReadings& r = suite.readings();
    aws.add(r.wind.aws_mps - aw.speed_mps);
    awa.add(wrap_pi(r.wind.awa_rad - aw.angle_rad));
    north.add(r.gps.north_m - ant.x());
    east.add(r.gps.east_m - ant.y());
    down.add(r.gps.down_m - ant.z());
    roll.add(r.imu.roll_rad - s.eta[3]);
    heading.add(wrap_pi(r.imu.heading_rad - s.eta[5]));
    gyro.add(r.imu.rate_radps[2] - s.nu[5]);
    accel.add(r.imu.specific_force_mps2[0] - f.x());
    log.add(r.speed_log.surge_mps - 1.5);
  }
  expect_noise(aws, p.wind_speed_noise_mps, "aws");
  expect_noise(awa, deg2rad(p.wind_angle_noise_deg), "awa");
  expect_noise(north, p.gps_horizontal_noise_m, "gps north");
  expect_noise(east, p.gps_horizontal_noise_m, "gps east");
  expect_noise(down, 2.0 * p.gps_horizontal_noise_m, "gps down (2 x horizontal)");
  expect_noise(roll, deg2rad(p.imu_attitude_noise_deg), "roll");
  expect_noise(heading, deg2rad(p.imu_attitude_noise_deg), "heading");
  expect_noise(gyro, deg2rad(p.imu_gyro_noise_dps), "gyro r");
  expect_noise(accel, p.imu_accel_noise_mps2, "accelerometer x");
  expect_noise(log, p.speed_log_noise_mps, "speed log");
}

TEST(SensorSuiteTest, ZeroNoiseGivesExactValues) {
  const BoatModel m = test::eboat_noiseless();
  const SensorParams& p = m.params.sensors;
  SensorSuite suite(m, 10.0, 20.0);
  BoatState s = still_state(deg2rad(-30.0), deg2rad(8.0), deg2rad(-2.0), 0.25);
  s.eta[0] = 12.0;
  s.eta[1] = -7.0;
  s.nu << 2.0, -0.2, 0.05, 0.1, -0.02, 0.04;
  World w = test::wind_world(7.0, deg2rad(20.0));
  w.current.set_to(0.3, deg2rad(200.0));
  const StepData d;
  Rng rng(5);
  suite.update(m, w, s, d, rng, nullptr);
  const SensorReadings& r = suite.readings();
  const Mat3 R = rotation_of(s);
  const ApparentWind aw = apparent_wind_at(w, s, R, p.wind_sensor_m);
  EXPECT_EQ(r.wind.aws_mps, aw.speed_mps);
  EXPECT_EQ(r.wind.awa_rad, aw.angle_rad);
  const Vec3 ant = point_position_n(s, R, p.gps_antenna_m);
  EXPECT_EQ(r.gps.north_m, ant.x());
  EXPECT_EQ(r.gps.east_m, ant.y());
  EXPECT_EQ(r.gps.down_m, ant.z());
  double lat, lon, alt;
  suite.gps().ned_to_geodetic(ant, lat, lon, alt);
  EXPECT_EQ(r.gps.lat_deg, lat);
  EXPECT_EQ(r.gps.lon_deg, lon);
  EXPECT_EQ(r.gps.alt_m, alt);
  EXPECT_EQ(r.imu.roll_rad, s.eta[3]);
  EXPECT_EQ(r.imu.pitch_rad, s.eta[4]);
  EXPECT_EQ(r.imu.heading_rad, wrap_2pi(s.eta[5]));
  EXPECT_EQ(r.imu.rate_radps[1], s.nu[4]);
  EXPECT_EQ(r.speed_log.surge_mps, surge_through_water(w, s, R));
}

// Runs 5 s of a sailing boat with update() after every step; returns every sample.
std::vector<double> run_readings(std::uint64_t seed) {
  const BoatModel& m = test::eboat();
  World w = test::wind_world(5.0, deg2rad(60.0));
  Simulator sim(m, w);
  sim.reset(initial_state(m, StartPose{}, seed));
  SensorSuite suite(m, -22.87, -43.15);
  const Vec2 wp(100.0, 20.0);
  Actuation a;
  a.sheet_rad = deg2rad(30.0);
  a.rudder_rad = deg2rad(5.0);
  std::vector<double> out;
  suite.update(m, sim.world(), sim.state(), sim.data(), sim.mutable_state().rng, &wp);
  for (int k = 0; k < 500; ++k) {
    sim.step(a);
    suite.update(m, sim.world(), sim.state(), sim.data(), sim.mutable_state().rng, &wp);
    const SensorReadings& r = suite.readings();
    out.insert(out.end(), {r.wind.aws_mps, r.wind.awa_rad, r.gps.lat_deg, r.gps.lon_deg, r.gps.sog_mps,
                           r.imu.roll_rad, r.imu.specific_force_mps2[2], r.speed_log.surge_mps});
    out.insert(out.end(), r.array.values.begin(), r.array.values.end());
  }
  return out;
}

TEST(SensorSuiteTest, SameSeedSameReadingsDifferentSeedDifferent) {
  const std::vector<double> a = run_readings(7), b = run_readings(7), c = run_readings(8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "at " << i;  // bitwise
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != c[i];
  EXPECT_GT(differ, a.size() / 2);
}

TEST(SensorSuiteTest, EachSensorSamplesAtItsRateUnderHundredHertzUpdates) {
  const BoatModel& m = test::eboat();  // wind 1 Hz, GPS 1 Hz, IMU 50 Hz, log 1 Hz, array 0.5 Hz
  Simulator sim(m, World{});
  sim.reset(initial_state(m, StartPose{}, 1));
  SensorSuite suite(m, 0.0, 0.0);
  Rng rng(2);
  std::vector<double> wind_t;
  int imu = 0, array = 0;
  WindSensorReading held;
  suite.update(m, sim.world(), sim.state(), sim.data(), rng, nullptr);  // t = 0
  for (int k = 0; k < 1000; ++k) {  // to t = 10 s
    const SensorReadings& r = suite.readings();
    if (r.wind.fresh) {
      wind_t.push_back(r.wind.t_s);
      held = r.wind;
    } else {
      EXPECT_EQ(r.wind.aws_mps, held.aws_mps);  // holds between samples
    }
    imu += r.imu.fresh;
    array += r.array.fresh;
    sim.step(Actuation{});
    suite.update(m, sim.world(), sim.state(), sim.data(), rng, nullptr);
  }
  const SensorReadings& r = suite.readings();
  if (r.wind.fresh) wind_t.push_back(r.wind.t_s);
  imu += r.imu.fresh;
  array += r.array.fresh;
  ASSERT_EQ(wind_t.size(), 11u);  // t = 0, 1, ..., 10 s
  for (std::size_t i = 0; i < wind_t.size(); ++i) EXPECT_NEAR(wind_t[i], double(i), 1e-6);
  EXPECT_EQ(r.wind.count, 11u);
  EXPECT_EQ(r.gps.count, 11u);
  EXPECT_EQ(r.speed_log.count, 11u);
  EXPECT_EQ(imu, 501);  // every 0.02 s
  EXPECT_EQ(array, 6);  // every 2 s
}

TEST(SensorSuiteTest, FirstUpdateSamplesEverythingAndResetInvalidates) {
  const BoatModel& m = test::eboat();
  SensorSuite suite(m, 0.0, 0.0);
  EXPECT_FALSE(suite.readings().wind.valid);
  BoatState s = still_state();
  s.time_s = 0.37;  // off-grid start
  const World w;
  const StepData d;
  Rng rng(1);
  suite.update(m, w, s, d, rng, nullptr);
  const SensorReadings& r = suite.readings();
  EXPECT_TRUE(r.wind.valid && r.gps.valid && r.imu.valid && r.speed_log.valid && r.array.valid);
  EXPECT_TRUE(suite.sampled_array_this_step());
  EXPECT_EQ(r.array.t_s, 0.37);
  s.time_s = 0.5;
  suite.update(m, w, s, d, rng, nullptr);
  EXPECT_FALSE(r.wind.fresh);
  EXPECT_FALSE(suite.sampled_array_this_step());
  s.time_s = 1.0;
  suite.update(m, w, s, d, rng, nullptr);
  EXPECT_TRUE(r.wind.fresh);
  EXPECT_FALSE(suite.sampled_array_this_step());  // next array sample at 2 s

  suite.reset();
  EXPECT_FALSE(r.wind.valid || r.array.valid);
  EXPECT_EQ(r.wind.count, 0u);
  s.time_s = 0.0;
  suite.update(m, w, s, d, rng, nullptr);
  EXPECT_TRUE(r.array.fresh);
  EXPECT_EQ(r.array.count, 1u);
}

TEST(SensorSuiteTest, TimeRunningBackwardRestartsTheGrid) {
  const BoatModel& m = test::eboat();
  SensorSuite suite(m, 0.0, 0.0);
  BoatState s = still_state();
  const World w;
  const StepData d;
  Rng rng(1);
  s.time_s = 5.0;
  suite.update(m, w, s, d, rng, nullptr);
  s.time_s = 0.01;  // state reset without suite.reset()
  suite.update(m, w, s, d, rng, nullptr);
  EXPECT_TRUE(suite.sampled_array_this_step());
  EXPECT_EQ(suite.readings().array.t_s, 0.01);
}

}  // namespace
}  // namespace brisa
