// SensorSuite with the bow ray scanner (docs/sensors.md, "Ray scanner"): its
// own rate from the boat file, obstacles seen in the right sector and range
// within noise (moving ones where they are at the state's time), max range
// and nothing cast without obstacles, and a noise stream of its own (the
// other sensors' noise does not move).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/units.h"
#include "sensor_fixture.h"
#include "sim/body_point.h"
#include "sim/sensors/sensor_suite.h"

namespace brisa {
namespace {

using test::rotation_of;
using test::still_state;

// The scanner's mount on a boat in state s (level: the mount's horizontal position).
Vec2 mount_of(const BoatState& s) {
  const Vec3 p = point_position_n(s, rotation_of(s), test::eboat().params.sensors.ray_scanner_m);
  return Vec2(p.x(), p.y());
}

// A buoy whose nearest point is `range_m` from the mount along `bearing_rad` (+ = starboard).
Obstacle buoy_at(const BoatState& s, double range_m, double bearing_rad, double radius_m = 1.0) {
  const Vec2 c = mount_of(s) + (range_m + radius_m) * Vec2(std::cos(s.eta[5] + bearing_rad),
                                                           std::sin(s.eta[5] + bearing_rad));
  return {Circle{radius_m}, {c.x(), c.y(), 0.0}, Fixed{}, "buoy"};
}

// Counts scanner samples over 0..10 s under 0.01 s updates; their times in t_out.
int count_scans(const BoatModel& m, const ObstacleSet* set, std::vector<double>* t_out = nullptr) {
  SensorSuite suite(m, 0.0, 0.0);
  suite.reset(3);
  BoatState s = still_state();
  const World w;
  const StepData d;
  Rng rng(2);
  for (int k = 0; k <= 1000; ++k) {
    s.time_s = k * 0.01;
    suite.update(m, w, s, d, rng, nullptr, set);
    EXPECT_EQ(suite.scanned_this_step(), suite.readings().scan.fresh);
    if (suite.readings().scan.fresh && t_out) t_out->push_back(suite.readings().scan.t_s);
  }
  return static_cast<int>(suite.readings().scan.count);
}

TEST(SensorSuiteScan, SamplesAtTheBoatFileRate) {
  const BoatModel& m = test::eboat();
  ASSERT_EQ(m.params.sensors.ray_scanner_rate_hz, 40.0);  // spec §7
  const BoatState s = still_state();
  const ObstacleSet set({buoy_at(s, 20.0, 0.0)});
  // 40 Hz grid (0.025 s) under 0.01 s updates: samples at 0, 0.03, 0.05, 0.08, 0.1, ...
  std::vector<double> t;
  EXPECT_EQ(count_scans(m, &set, &t), 401);
  ASSERT_GE(t.size(), 5u);
  EXPECT_NEAR(t[1], 0.03, 1e-9);
  EXPECT_NEAR(t[3], 0.08, 1e-9);
  EXPECT_EQ(count_scans(m, nullptr), 401);  // the clock runs without obstacles too

  BoatModel slow = m;
  slow.params.sensors.ray_scanner_rate_hz = 10.0;
  t.clear();
  EXPECT_EQ(count_scans(slow, &set, &t), 101);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 0.1 * i, 1e-9);
}

TEST(SensorSuiteScan, SeesObstaclesInTheRightSectorAndRangeWithinNoise) {
  const BoatModel& m = test::eboat();
  BoatState s = still_state(deg2rad(30.0));
  s.eta[0] = 5.0;
  s.eta[1] = -3.0;
  // dead ahead at 20 m (sector 2), 50 deg to port at 30 m (sector 0: port outer)
  const ObstacleSet set({buoy_at(s, 20.0, 0.0), buoy_at(s, 30.0, deg2rad(-50.0))});
  SensorSuite suite(m, 0.0, 0.0);
  suite.reset(1);
  Rng rng(1);
  suite.update(m, World{}, s, StepData{}, rng, nullptr, &set);
  const ScanReading& r = suite.readings().scan;
  ASSERT_TRUE(r.valid && r.fresh && r.scanned);
  const double tol = 5.0 * m.params.sensors.ray_scanner_noise_m;  // 5 sigma
  EXPECT_NEAR(r.sectors_m[2], 20.0, tol);
  EXPECT_NEAR(r.sectors_m[0], 30.0, tol);
  EXPECT_EQ(r.sectors_m[1], 60.0);
  EXPECT_EQ(r.sectors_m[3], 60.0);
  EXPECT_EQ(r.sectors_m[4], 60.0);
  // the full scan: ray 60 is dead ahead
  EXPECT_NEAR(suite.scanner().reading().ranges_m[60], 20.0, tol);
  EXPECT_EQ(suite.scanner().reading().obstacle[60], 0);
  EXPECT_EQ(suite.scanner().reading().ranges_m.size(), 121u);
}

TEST(SensorSuiteScan, SeesAMovingObstacleWhereItIsAtTheStateTime) {
  const BoatModel& m = test::eboat();
  BoatState s = still_state();
  // a buoy crossing west -> east at 1 m/s, 21 m north of the mount: dead ahead at t = 10 s
  const Vec2 mount = mount_of(s);
  Obstacle b{Circle{1.0}, {mount.x() + 21.0, mount.y() - 10.0, 0.0}, ConstantVelocity{{0.0, 1.0}}, "vessel"};
  const ObstacleSet set({b});
  SensorSuite suite(m, 0.0, 0.0);
  suite.reset();
  Rng rng(1);
  suite.update(m, World{}, s, StepData{}, rng, nullptr, &set);  // t = 0: 25 deg to port
  EXPECT_LT(suite.readings().scan.sectors_m[1], 60.0);
  EXPECT_EQ(suite.readings().scan.sectors_m[2], 60.0);
  s.time_s = 10.0;
  suite.update(m, World{}, s, StepData{}, rng, nullptr, &set);
  ASSERT_TRUE(suite.readings().scan.fresh);
  EXPECT_NEAR(suite.readings().scan.sectors_m[2], 20.0, 0.05);
  EXPECT_EQ(suite.readings().scan.sectors_m[1], 60.0);
}

TEST(SensorSuiteScan, NoObstaclesReadMaxRangeAndCastNothing) {
  const BoatModel& m = test::eboat();
  const ObstacleSet empty;
  for (const ObstacleSet* set : {static_cast<const ObstacleSet*>(nullptr), &empty}) {
    SensorSuite suite(m, 0.0, 0.0);
    suite.reset();
    Rng rng(1);
    BoatState s = still_state();
    suite.update(m, World{}, s, StepData{}, rng, nullptr, set);
    const ScanReading& r = suite.readings().scan;
    EXPECT_TRUE(r.valid && r.fresh);
    EXPECT_FALSE(r.scanned);  // nothing was cast, no noise drawn
    for (const double x : r.sectors_m) EXPECT_EQ(x, 60.0);
    for (const double x : suite.scanner().reading().ranges_m) EXPECT_EQ(x, 60.0);
  }
  // before the first sample the sectors read max range too
  SensorSuite fresh(m, 0.0, 0.0);
  for (const double x : fresh.readings().scan.sectors_m) EXPECT_EQ(x, 60.0);
}

// Every sensor samples at t = k (1 s grid); the scanner sees a buoy ahead or nothing.
struct NoiseRun {
  std::vector<double> values;  // wind, GPS, IMU, log, array
  std::vector<double> sectors;
  Rng rng_after{0};
};

NoiseRun run_noise(const ObstacleSet* set, std::uint64_t scan_seed) {
  const BoatModel& m = test::eboat();
  SensorSuite suite(m, -22.87, -43.15);
  suite.reset(scan_seed);
  BoatState s = still_state(deg2rad(10.0), deg2rad(4.0), 0.0, 0.3);
  s.nu << 1.2, 0.1, 0.0, 0.01, 0.0, 0.02;
  const World w = test::wind_world(5.0, deg2rad(120.0));
  const StepData d;
  const Vec2 wp(80.0, 10.0);
  NoiseRun out;
  Rng rng(42);
  for (int k = 0; k < 50; ++k) {
    s.time_s = k;
    suite.update(m, w, s, d, rng, &wp, set);
    const SensorReadings& r = suite.readings();
    out.values.insert(out.values.end(), {r.wind.aws_mps, r.wind.awa_rad, r.gps.lat_deg, r.gps.lon_deg, r.gps.alt_m,
                                         r.gps.sog_mps, r.gps.cog_rad, r.imu.roll_rad, r.imu.heading_rad,
                                         r.imu.rate_radps[2], r.imu.specific_force_mps2[1], r.speed_log.surge_mps});
    out.values.insert(out.values.end(), r.array.values.begin(), r.array.values.end());
    out.sectors.insert(out.sectors.end(), r.scan.sectors_m.begin(), r.scan.sectors_m.end());
  }
  out.rng_after = rng;
  return out;
}

TEST(SensorSuiteScan, NoiseStreamIsItsOwn) {
  const BoatState s = still_state(deg2rad(10.0));
  const ObstacleSet set({buoy_at(s, 15.0, 0.0), buoy_at(s, 25.0, 0.5)});
  const NoiseRun without = run_noise(nullptr, 1), with = run_noise(&set, 1), seed2 = run_noise(&set, 2),
                 again = run_noise(&set, 1);
  // the other sensors: bit for bit the same values and the same state-stream use
  ASSERT_EQ(with.values.size(), without.values.size());
  for (std::size_t i = 0; i < with.values.size(); ++i) ASSERT_EQ(with.values[i], without.values[i]) << i;
  EXPECT_TRUE(with.rng_after == without.rng_after);
  // 50 samples of wind (2 draws), GPS (6), IMU (9), log (1) and nothing else from the state's stream
  Rng ref(42);
  for (int i = 0; i < 50 * 18; ++i) ref.normal();
  EXPECT_TRUE(with.rng_after == ref);
  // the scanner's noise follows its own seed
  EXPECT_EQ(with.sectors, again.sectors);
  EXPECT_NE(with.sectors, seed2.sectors);
  EXPECT_NEAR(with.sectors[2], 15.0, 0.05);
  for (std::size_t i = 0; i < without.sectors.size(); ++i) EXPECT_EQ(without.sectors[i], 60.0);
}

TEST(SensorSuiteScan, ResetRestartsTheScanStream) {
  const BoatModel& m = test::eboat();
  const BoatState s = still_state();
  const ObstacleSet set({buoy_at(s, 12.0, 0.0)});
  SensorSuite suite(m, 0.0, 0.0);
  Rng rng(1);
  const auto first = [&] {
    suite.reset(9);
    suite.update(m, World{}, s, StepData{}, rng, nullptr, &set);
    return suite.scanner().reading().ranges_m;
  };
  const std::vector<double> a = first();
  EXPECT_EQ(suite.readings().scan.count, 1u);
  const std::vector<double> b = first();
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace brisa
