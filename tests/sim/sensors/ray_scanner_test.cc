// Ray scanner (spec §7): an obstacle at a known range and bearing is seen
// on the right ray within noise; nothing -> max range; the five sectors of
// the original envs; fixed noise-draw order; rate; bad input.
#include "sim/sensors/ray_scanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/rotation.h"
#include "core/units.h"

namespace brisa {
namespace {

const Vec3 kMount(0.966718, 0.0, -1.179962);  // data/boats/eboat.yaml sensors.ray_scanner_m

RayScannerConfig eboat_scanner(double noise_m = 0.01) {
  RayScannerConfig c;
  c.mount_m = kMount;
  c.noise_m = noise_m;
  return c;
}

// A point at range r and bearing b (+ = starboard) from the mount of a boat at `boat`.
Vec2 from_mount(const Pose2& boat, double r, double b) {
  const Vec2 m = Frame2(boat).to_world(kMount.head<2>());
  return m + r * Vec2(std::cos(boat.heading_rad + b), std::sin(boat.heading_rad + b));
}

TEST(RayScanner, GeometryIsTheOriginalsSweep) {
  const RayScanner s(eboat_scanner());
  EXPECT_EQ(s.reading().ranges_m.size(), 121u);
  EXPECT_DOUBLE_EQ(s.bearing_rad(0), 1.05);     // starboard outer = Gazebo's first sample
  EXPECT_NEAR(s.bearing_rad(60), 0.0, 1e-15);  // dead ahead
  EXPECT_NEAR(s.bearing_rad(120), -1.05, 1e-12);
  EXPECT_NEAR(s.bearing_rad(1) - s.bearing_rad(0), -0.0175, 1e-12);  // spec §7: 0.0175 rad step
}

TEST(RayScanner, BuoyAtKnownRangeAndBearingIsSeenOnTheRightRay) {
  // ray 30: bearing 1.05 - 30 x 0.0175 = 0.525 rad to starboard; buoy r 0.5
  // centred 20.5 m out along it -> 20.0 m, within noise (sigma 0.01)
  const Pose2 boat{10.0, -4.0, 0.7};
  RayScanner s(eboat_scanner());
  const Vec2 c = from_mount(boat, 20.5, s.bearing_rad(30));
  const ObstacleSet set({{Circle{0.5}, {c.x(), c.y(), 0.0}, Fixed{}, "buoy"}});
  Rng rng(1);
  s.scan(set, boat, 0.0, rng);
  const RayScanReading& r = s.reading();
  EXPECT_NEAR(r.ranges_m[30], 20.0, 0.05);
  EXPECT_EQ(r.obstacle[30], 0);
  // a 0.5 m buoy at 20 m spans +-1.4 deg: rays 29..31 only
  for (int i = 0; i < 121; ++i) {
    if (i < 29 || i > 31) {
      EXPECT_EQ(r.ranges_m[i], 60.0) << i;
    }
  }
  // starboard sector (samples 24..46); the others see nothing
  EXPECT_NEAR(r.sectors_m[3], 20.0, 0.05);
  for (const int k : {0, 1, 2, 4}) EXPECT_EQ(r.sectors_m[k], 60.0);
}

TEST(RayScanner, RotatedBoxCornerOnAPortRayWithoutNoise) {
  // ray 80: bearing -0.35 rad (port). A 1.5 m box (spec §9.4) at 30 m,
  // turned 45 deg: its corner points at the scanner, 30 - 0.75 sqrt 2 away
  const Pose2 boat{0, 0, 0};
  RayScanner s(eboat_scanner(0.0));
  const double b = s.bearing_rad(80);
  const Vec2 c = from_mount(boat, 30.0, b);
  const ObstacleSet set({{Box{0.75, 0.75}, {c.x(), c.y(), b + kPi / 4}, Fixed{}, "box2"}});
  Rng rng(2);
  s.scan(set, boat, 0.0, rng);
  EXPECT_NEAR(s.reading().ranges_m[80], 30.0 - 0.75 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(s.reading().sectors_m[1], 30.0 - 0.75 * std::sqrt(2.0), 1e-9);  // port (73..95)
}

TEST(RayScanner, IslandShoreAheadAndNearestOfTwo) {
  // a shore 25 m north of the mount across the whole sweep; a buoy at 10 m dead ahead hides it on ray 60
  const Pose2 boat{0, 0, 0};
  RayScanner s(eboat_scanner(0.0));
  const double shore = kMount.x() + 25.0;
  const Vec2 buoy = from_mount(boat, 10.5, 0.0);
  const ObstacleSet set({{Polygon{{{shore, -500}, {shore, 500}, {shore + 50, 500}, {shore + 50, -500}}}, {}, Fixed{}, ""},
                         {Circle{0.5}, {buoy.x(), buoy.y(), 0}, Fixed{}, ""}});
  Rng rng(3);
  s.scan(set, boat, 0.0, rng);
  const RayScanReading& r = s.reading();
  EXPECT_NEAR(r.ranges_m[60], 10.0, 1e-9);
  EXPECT_EQ(r.obstacle[60], 1);
  EXPECT_NEAR(r.ranges_m[0], 25.0 / std::cos(1.05), 1e-9);  // 50.2 m at the outer ray
  EXPECT_NEAR(r.ranges_m[100], 25.0 / std::cos(s.bearing_rad(100)), 1e-9);
  EXPECT_NEAR(r.sectors_m[2], 10.0, 1e-9);
  EXPECT_NEAR(r.sectors_m[0], 25.0 / std::cos(s.bearing_rad(97)), 1e-9);  // nearest of 97..119
}

TEST(RayScanner, NothingInRangeGivesMaxRangeEverywhere) {
  const Pose2 boat{0, 0, 0};
  // one buoy behind, one 70 m ahead (beyond 60 m)
  const ObstacleSet set({{Circle{1.0}, {-10, 0, 0}, Fixed{}, ""}, {Circle{1.0}, {71, 0, 0}, Fixed{}, ""}});
  RayScanner s(eboat_scanner());
  Rng rng(4);
  s.scan(set, boat, 0.0, rng);
  for (double r : s.reading().ranges_m) EXPECT_EQ(r, 60.0);
  for (double r : s.reading().sectors_m) EXPECT_EQ(r, 60.0);
  s.scan(ObstacleSet(), boat, 0.0, rng);  // an empty world
  for (double r : s.reading().ranges_m) EXPECT_EQ(r, 60.0);
}

TEST(RayScanner, TakesExactlyOneNormalPerRayInOrder) {
  const Pose2 boat{0, 0, 0};
  const Vec2 c = from_mount(boat, 15.5, 0.0);
  const ObstacleSet set({{Circle{0.5}, {c.x(), c.y(), 0}, Fixed{}, ""}});
  RayScanner s(eboat_scanner(0.01));
  Rng rng(5), ref(5);
  s.scan(set, boat, 0.0, rng);
  double z60 = 0.0;
  for (int i = 0; i < 121; ++i) {
    const double z = ref.normal();
    if (i == 60) z60 = z;
  }
  EXPECT_EQ(rng, ref);  // 121 draws, whatever was hit
  EXPECT_NEAR(s.reading().ranges_m[60], 15.0 + 0.01 * z60, 1e-9);  // ray 60 got draw 60
}

TEST(RayScanner, NoiseOnHitsOnlyDrawsOncePerRayThatHits) {
  const Pose2 boat{0, 0, 0};
  const Vec2 c = from_mount(boat, 15.5, 0.0);  // r 0.5 at 16 m: rays 59..61
  const ObstacleSet set({{Circle{0.5}, {c.x(), c.y(), 0}, Fixed{}, ""}});
  RayScannerConfig cfg = eboat_scanner(0.01);
  cfg.noise_on_hits_only = true;
  RayScanner s(cfg);
  Rng rng(5), ref(5);
  s.scan(set, boat, 0.0, rng);
  std::vector<double> z;
  for (int i = 0; i < 121; ++i)
    if (s.reading().obstacle[i] >= 0) z.push_back(ref.normal());
  ASSERT_EQ(z.size(), 3u);
  EXPECT_EQ(rng, ref);  // one draw per hit, none for the 118 rays that see nothing
  EXPECT_NEAR(s.reading().ranges_m[60], 15.0 + 0.01 * z[1], 1e-9);  // in ray order
  EXPECT_EQ(s.reading().ranges_m[0], 60.0);
  const ObstacleSet empty;
  s.scan(empty, boat, 0.0, rng);
  EXPECT_EQ(rng, ref);  // nothing hit: nothing drawn
}

TEST(RayScanner, SeesAMovingVesselWhereItIsAtTheScanTime) {
  // a 4 x 2 m vessel crossing ahead, heading west at 2 m/s, starting 10 m east of the bow line
  const Pose2 boat{0, 0, 0};
  const double n = kMount.x() + 30.0 + 1.0;  // its near side 30 m ahead
  const ObstacleSet set({{Box{2.0, 1.0}, {n, 10.0, -kPi / 2}, ConstantVelocity{{0, -2}}, "ferry"}});
  RayScanner s(eboat_scanner(0.0));
  Rng rng(6);
  s.scan(set, boat, 0.0, rng);
  EXPECT_EQ(s.reading().ranges_m[60], 60.0);  // not yet ahead
  s.scan(set, boat, 5.0, rng);                // t = 5 s: centred on the bow line
  EXPECT_NEAR(s.reading().ranges_m[60], 30.0, 1e-9);
}

TEST(RayScanner, UpdateSamplesAtTheRate) {
  RayScanner s(eboat_scanner());
  const ObstacleSet set;
  BoatState st;
  const Mat3 R = rzyx(0, 0, 0);
  Rng rng(7);
  int samples = 0;
  for (int k = 0; k <= 100; ++k) {  // 1 s at dt 0.01, 40 Hz grid: t = 0, 0.025, ..., 1.0
    st.time_s = k * 0.01;
    samples += s.update(set, st, R, rng);
  }
  EXPECT_EQ(samples, 41);
  EXPECT_EQ(s.reading().count, 41u);
}

TEST(RayScanner, HeelMovesTheMountWithTheState) {
  // 0.3 rad heel to starboard: the mount (1.18 m above the origin) moves 1.18 sin 0.3 m to starboard
  BoatState st;
  st.eta[3] = 0.3;
  const Mat3 R = rzyx(0.3, 0.0, 0.0);
  const double shift = -kMount.z() * std::sin(0.3);
  // a shore 20 m to starboard of the origin, facing west; ray 0 looks 1.05 rad to starboard
  const ObstacleSet set({{Polygon{{{-100, 20}, {100, 20}, {100, 40}, {-100, 40}}}, {}, Fixed{}, ""}});
  RayScanner s(eboat_scanner(0.0));
  Rng rng(8);
  s.scan(set, st, R, rng);
  EXPECT_NEAR(s.reading().ranges_m[0], (20.0 - shift) / std::sin(1.05), 1e-9);
}

TEST(RayScanner, BadPoseReportsMaxRangeAndBadConfigThrows) {
  const ObstacleSet set({{Circle{1.0}, {10, 0, 0}, Fixed{}, ""}});
  RayScanner s(eboat_scanner());
  Rng rng(9), ref(9);
  s.scan(set, Pose2{NAN, 0, 0}, 0.0, rng);
  EXPECT_FALSE(s.reading().pose_valid);
  for (double r : s.reading().ranges_m) EXPECT_EQ(r, 60.0);
  for (int i = 0; i < 121; ++i) ref.normal();
  EXPECT_EQ(rng, ref);  // same stream use as a good scan
  RayScannerConfig c = eboat_scanner();
  c.rays = 1;
  EXPECT_THROW(RayScanner{c}, std::invalid_argument);
  c = eboat_scanner();
  c.max_range_m = NAN;
  EXPECT_THROW(RayScanner{c}, std::invalid_argument);
  c = eboat_scanner();
  c.sectors[2].last = 121;
  EXPECT_THROW(RayScanner{c}, std::invalid_argument);
}

}  // namespace
}  // namespace brisa
