// IMU: attitude, rates and specific force a - g at the IMU (FRD): level at
// rest (0, 0, -g); heel; centripetal terms; the calm-water equilibrium.
#include "sim/sensors/imu.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sensor_fixture.h"
#include "sim/simulator.h"

namespace brisa {
namespace {

using test::rotation_of;
using test::still_state;

TEST(ImuTest, LevelBoatAtRestReadsMinusGOnZ) {
  const BoatModel m = test::eboat_noiseless();
  const BoatState s = still_state();
  Rng rng(1);
  ImuReading r;
  sample_imu(m, s, Vec6::Zero(), rotation_of(s), rng, r);
  EXPECT_EQ(r.specific_force_mps2[0], 0.0);
  EXPECT_EQ(r.specific_force_mps2[1], 0.0);
  EXPECT_EQ(r.specific_force_mps2[2], -9.81);
  EXPECT_EQ(r.roll_rad, 0.0);
  EXPECT_EQ(r.pitch_rad, 0.0);
  EXPECT_EQ(r.heading_rad, 0.0);
}

TEST(ImuTest, FloatingAtEquilibriumReadsMinusG) {
  // the simulator's own accelerations (forward) at the calm-water equilibrium
  const BoatModel& m = test::eboat();
  Simulator sim(m, World{});
  sim.reset(initial_state(m, StartPose{}, 1));
  sim.refresh_data();
  const Vec3 f = specific_force_at(sim.state(), sim.data().nu_dot, rotation_of(sim.state()), m.gravity,
                                   m.params.sensors.imu_m);
  EXPECT_NEAR(f.norm(), 9.81, 1e-3);
  EXPECT_NEAR(f.z(), -9.81, 2e-3);
}

TEST(ImuTest, HeelToStarboardTiltsGravityReactionToPort) {
  const double phi = deg2rad(20.0), theta = deg2rad(-5.0);
  const BoatState s = still_state(deg2rad(123.0), phi, theta);
  const Vec3 f = specific_force_at(s, Vec6::Zero(), rotation_of(s), 9.81, Vec3(-0.13, 0.0, -0.2));
  EXPECT_NEAR(f.x(), 9.81 * std::sin(theta), 1e-12);  // bow down: reads aft (x < 0)
  EXPECT_NEAR(f.y(), -9.81 * std::cos(theta) * std::sin(phi), 1e-12);
  EXPECT_NEAR(f.z(), -9.81 * std::cos(theta) * std::cos(phi), 1e-12);
}

TEST(ImuTest, TurningToStarboardGivesCentripetalForceToStarboard) {
  BoatState s = still_state();
  s.nu[0] = 2.0;   // surge
  s.nu[5] = 0.1;   // yaw rate to starboard
  const Vec3 r(-0.13, 0.0, -0.2);
  const Vec3 f = specific_force_at(s, Vec6::Zero(), rotation_of(s), 9.81, r);
  EXPECT_NEAR(f.y(), 2.0 * 0.1, 1e-12);        // omega x v
  EXPECT_NEAR(f.x(), 0.13 * 0.1 * 0.1, 1e-12);  // omega x (omega x r), IMU aft of the origin
  // angular acceleration at an offset point: omega_dot x r
  Vec6 nu_dot = Vec6::Zero();
  nu_dot[5] = 1.0;
  const Vec3 g = specific_force_at(still_state(), nu_dot, Mat3::Identity(), 9.81, Vec3(1.0, 0.0, 0.0));
  EXPECT_NEAR(g.y(), 1.0, 1e-12);
}

TEST(ImuTest, HeadingIsCompassAndRatesPassThrough) {
  const BoatModel m = test::eboat_noiseless();
  BoatState s = still_state(-0.5);
  s.nu.tail<3>() << 0.1, -0.2, 0.3;
  Rng rng(1);
  ImuReading r;
  sample_imu(m, s, Vec6::Zero(), rotation_of(s), rng, r);
  EXPECT_NEAR(r.heading_rad, kTwoPi - 0.5, 1e-12);
  EXPECT_EQ(r.rate_radps[0], 0.1);
  EXPECT_EQ(r.rate_radps[1], -0.2);
  EXPECT_EQ(r.rate_radps[2], 0.3);
}

}  // namespace
}  // namespace brisa
