// Sensor-array vector (paper §4.2.2): layout, trajectory-angle sign
// (+ = waypoint to starboard), default period 2 s, sources.
#include "sim/sensors/sensor_array.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "sensor_fixture.h"
#include "sim/sensors/sensor_suite.h"

namespace brisa {
namespace {

using test::still_state;

double trajectory_angle(double heading_deg, double wp_n, double wp_e) {
  ArrayInputs in;
  in.heading_rad = deg2rad(heading_deg);
  const Vec2 wp(wp_n, wp_e);
  SensorArrayReading r;
  compose_sensor_array(in, still_state(), &wp, r);
  return r[kArrayTrajectoryAngle];
}

TEST(SensorArrayTest, TrajectoryAngleIsZeroAheadAndPositiveToStarboard) {
  EXPECT_EQ(trajectory_angle(0.0, 100.0, 0.0), 0.0);                        // dead ahead
  EXPECT_NEAR(trajectory_angle(0.0, 100.0, 100.0), deg2rad(45.0), 1e-12);    // starboard bow
  EXPECT_NEAR(trajectory_angle(0.0, 0.0, -100.0), deg2rad(-90.0), 1e-12);    // port beam
  EXPECT_NEAR(trajectory_angle(90.0, 100.0, 0.0), deg2rad(-90.0), 1e-12);    // heading east, wp north
  EXPECT_NEAR(trajectory_angle(350.0, 100.0, 100.0), deg2rad(55.0), 1e-12);  // wraps through north
  EXPECT_NEAR(std::abs(trajectory_angle(0.0, -100.0, 0.0)), kPi, 1e-12);     // astern
}

TEST(SensorArrayTest, LayoutFollowsThePaper) {
  ArrayInputs in{3.0, 4.0, 0.0, 0.05, 1.2, 4.5, -0.7};
  BoatState s = still_state();
  s.boom_rad = -0.3;
  s.sheet_limit_rad = 0.4;
  s.rudder_rad = 0.2;
  s.propeller_level = -2;
  const Vec2 wp(3.0, 14.0);
  SensorArrayReading r;
  compose_sensor_array(in, s, &wp, r);
  EXPECT_EQ(kArraySize, 9u);
  EXPECT_TRUE(r.has_waypoint);
  EXPECT_NEAR(r[kArrayDistance], 10.0, 1e-12);
  EXPECT_NEAR(r[kArrayTrajectoryAngle], deg2rad(90.0), 1e-12);
  EXPECT_EQ(r[kArraySurge], 1.2);
  EXPECT_EQ(r[kArrayAws], 4.5);
  EXPECT_EQ(r[kArrayAwa], -0.7);
  EXPECT_EQ(r[kArrayBoom], -0.3);
  EXPECT_EQ(r[kArrayRudder], 0.2);
  EXPECT_EQ(r[kArrayPropeller], -2.0);
  EXPECT_EQ(r[kArrayRoll], 0.05);
  EXPECT_EQ(r.sheet_limit_rad, 0.4);

  compose_sensor_array(in, s, nullptr, r);  // no waypoint: zeros, as Yara
  EXPECT_FALSE(r.has_waypoint);
  EXPECT_EQ(r[kArrayDistance], 0.0);
  EXPECT_EQ(r[kArrayTrajectoryAngle], 0.0);
}

TEST(SensorArrayTest, DefaultPeriodIsTwoSeconds) {
  const BoatModel& m = test::eboat();
  EXPECT_EQ(m.params.sensors.sensor_array_period_s, 2.0);
  SensorSuite suite(m, 0.0, 0.0);
  BoatState s = still_state();
  const World w;
  const StepData d;
  Rng rng(1);
  const Vec2 wp(100.0, 0.0);
  int n = 0;
  double last = -1.0;
  for (int k = 1; k <= 1000; ++k) {  // 0.01 .. 10 s
    s.time_s = 0.01 * k;
    suite.update(m, w, s, d, rng, &wp);
    if (suite.sampled_array_this_step()) {
      ++n;
      if (last > 0.05) {
        EXPECT_NEAR(suite.readings().array.t_s - last, 2.0, 1e-6);
      }
      last = suite.readings().array.t_s;
    }
  }
  EXPECT_EQ(n, 6);  // first update (0.01 s), then 2, 4, 6, 8, 10 s
}

TEST(SensorArrayTest, SourcesMeasuredUsesTheAntennaTruthUsesTheOrigin) {
  const BoatModel m = test::eboat_noiseless();
  const BoatState s = still_state();
  const World w = test::wind_world(5.0, deg2rad(45.0));
  const StepData d;
  const Vec2 wp(100.0, 0.0);
  SensorSuite measured(m, 0.0, 0.0);
  SensorOptions o;
  o.array_source = ArraySource::truth;
  SensorSuite truth(m, 0.0, 0.0, o);
  Rng rng(1);
  measured.update(m, w, s, d, rng, &wp);
  truth.update(m, w, s, d, rng, &wp);
  const SensorArrayReading& a = measured.readings().array;
  const SensorArrayReading& b = truth.readings().array;
  EXPECT_EQ(a[kArrayTrajectoryAngle], 0.0);
  EXPECT_EQ(b[kArrayTrajectoryAngle], 0.0);
  EXPECT_NEAR(a[kArrayDistance], 100.0 - m.params.sensors.gps_antenna_m.x(), 1e-12);
  EXPECT_NEAR(b[kArrayDistance], 100.0, 1e-12);
  EXPECT_EQ(a[kArrayAwa], measured.readings().wind.awa_rad);
  EXPECT_NEAR(b[kArrayAwa], deg2rad(45.0), 1e-12);
  EXPECT_NEAR(a[kArrayAwa], b[kArrayAwa], 1e-12);
  EXPECT_NEAR(a[kArrayAws], b[kArrayAws], 1e-12);
}

}  // namespace
}  // namespace brisa
