// Wind sensor conventions (docs/sensors.md): AWA 0 = head to wind, +90 deg
// = from starboard, +-180 = dead run; deck-plane measurement; shear and
// omega x r at the masthead.
#include "sim/sensors/wind_sensor.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/body_point.h"
#include "sensor_fixture.h"

namespace brisa {
namespace {

using test::eboat;
using test::rotation_of;
using test::still_state;
using test::wind_world;

double mast_height(const BoatState& s) {
  return point_height(s, rotation_of(s), eboat().params.sensors.wind_sensor_m);
}

TEST(WindSensorTest, StarboardBeamWindOnStillBoatIsPlus90AndShearedSpeed) {
  const BoatState s = still_state(0.0, 0.0, 0.0, 0.3);
  const World w = wind_world(6.0, deg2rad(90.0));  // from the east, boat heads north
  const ApparentWind a = apparent_wind_at(w, s, rotation_of(s), eboat().params.sensors.wind_sensor_m);
  EXPECT_NEAR(a.angle_rad, deg2rad(90.0), 1e-12);
  const double h = 3.822575 - 0.3;  // masthead above still water
  EXPECT_NEAR(mast_height(s), h, 1e-12);
  EXPECT_NEAR(a.speed_mps, 6.0 * w.wind.shear_factor(h), 1e-12);
  EXPECT_LT(a.speed_mps, 6.0);  // below the 10 m reference height
}

TEST(WindSensorTest, ConventionsHeadPortRunAndRotatedHeading) {
  const Vec3 r = eboat().params.sensors.wind_sensor_m;
  const auto awa = [&](double heading_deg, double from_deg) {
    const BoatState s = still_state(deg2rad(heading_deg));
    return apparent_wind_at(wind_world(5.0, deg2rad(from_deg)), s, rotation_of(s), r).angle_rad;
  };
  EXPECT_NEAR(awa(0.0, 0.0), 0.0, 1e-12);                      // head wind
  EXPECT_NEAR(awa(0.0, 270.0), deg2rad(-90.0), 1e-12);         // from port
  EXPECT_NEAR(std::abs(awa(0.0, 180.0)), kPi, 1e-12);          // dead run
  EXPECT_NEAR(awa(30.0, 120.0), deg2rad(90.0), 1e-12);         // beam, any heading
  EXPECT_NEAR(awa(200.0, 245.0), deg2rad(45.0), 1e-12);        // close-hauled starboard tack
}

TEST(WindSensorTest, BoatMovingNorthInCalmAirSeesHeadWindOfItsSpeed) {
  BoatState s = still_state();
  s.nu[0] = 2.0;
  const ApparentWind a = apparent_wind_at(World{}, s, rotation_of(s), eboat().params.sensors.wind_sensor_m);
  EXPECT_NEAR(a.speed_mps, 2.0, 1e-12);
  EXPECT_NEAR(a.angle_rad, 0.0, 1e-12);
}

TEST(WindSensorTest, RollingToStarboardMovesMastheadIntoWindFromStarboard) {
  BoatState s = still_state();
  s.nu[3] = 0.5;  // p > 0: starboard goes down, the masthead swings to starboard
  const Vec3 r = eboat().params.sensors.wind_sensor_m;
  const ApparentWind a = apparent_wind_at(World{}, s, rotation_of(s), r);
  EXPECT_NEAR(a.angle_rad, deg2rad(90.0), 1e-12);
  EXPECT_NEAR(a.speed_mps, 0.5 * -r.z(), 1e-12);
}

TEST(WindSensorTest, HeeledSensorMeasuresInTheDeckPlane) {
  const double phi = deg2rad(30.0);
  const BoatState s = still_state(0.0, phi);
  const World w = wind_world(8.0, deg2rad(90.0));
  const ApparentWind a = apparent_wind_at(w, s, rotation_of(s), eboat().params.sensors.wind_sensor_m);
  EXPECT_NEAR(a.angle_rad, deg2rad(90.0), 1e-12);
  EXPECT_NEAR(a.speed_mps, 8.0 * w.wind.shear_factor(mast_height(s)) * std::cos(phi), 1e-12);
}

TEST(WindSensorTest, ZeroNoiseSampleIsExactAndNoiseIsClippedWrapped) {
  const BoatModel m = test::eboat_noiseless();
  const BoatState s = still_state(0.0, 0.0, 0.0, 0.2);
  const World w = wind_world(5.0, deg2rad(180.0));  // dead run: AWA near +-pi
  const Mat3 R = rotation_of(s);
  const ApparentWind truth = apparent_wind_at(w, s, R, m.params.sensors.wind_sensor_m);
  Rng rng(3);
  WindSensorReading r;
  sample_wind_sensor(m.params.sensors, w, s, R, rng, r);
  EXPECT_EQ(r.aws_mps, truth.speed_mps);
  EXPECT_EQ(r.awa_rad, truth.angle_rad);

  SensorParams noisy = m.params.sensors;
  noisy.wind_speed_noise_mps = 50.0;
  noisy.wind_angle_noise_deg = 20.0;
  for (int i = 0; i < 1000; ++i) {
    sample_wind_sensor(noisy, w, s, R, rng, r);
    EXPECT_GE(r.aws_mps, 0.0);
    EXPECT_LE(r.awa_rad, kPi);
    EXPECT_GT(r.awa_rad, -kPi);
  }
}

}  // namespace
}  // namespace brisa
