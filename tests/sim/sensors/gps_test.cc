// GPS: NED -> WGS84 through the scenario origin (GeographicLib's local
// tangent plane, ENU inside), antenna offset, SOG / COG.
#include "sim/sensors/gps.h"

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sensor_fixture.h"

namespace brisa {
namespace {

using test::rotation_of;
using test::still_state;

// WGS84 radii of curvature (meridian M, prime vertical N) at latitude phi.
constexpr double kA = 6378137.0, kF = 1.0 / 298.257223563;
double meridian_radius(double phi) {
  const double e2 = kF * (2.0 - kF), w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  return kA * (1.0 - e2) / (w * std::sqrt(w));
}
double normal_radius(double phi) {
  const double e2 = kF * (2.0 - kF);
  return kA / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
}

TEST(GpsTest, ThousandMetresNorthRaisesLatitudeByAboutPoint009Degrees) {
  const Gps gps(45.0, 10.0);
  double lat, lon, alt;
  gps.ned_to_geodetic(Vec3(1000.0, 0.0, 0.0), lat, lon, alt);
  // hand value: 1000 m / M(45 deg) = 0.0089983 deg
  EXPECT_NEAR(lat - 45.0, rad2deg(1000.0 / meridian_radius(deg2rad(45.0))), 1e-7);
  EXPECT_NEAR(lat - 45.0, 0.00899, 1e-5);
  EXPECT_NEAR(lon, 10.0, 1e-12);
  // independent check: the geodesic 1000 m due north
  double lat2, lon2;
  GeographicLib::Geodesic::WGS84().Direct(45.0, 10.0, 0.0, 1000.0, lat2, lon2);
  EXPECT_NEAR(lat, lat2, 1e-8);  // ~1 mm
  EXPECT_NEAR(alt, 1000.0 * 1000.0 / (2.0 * 6.37e6), 0.01);  // tangent plane rises above the ellipsoid
}

TEST(GpsTest, EastIncreasesLongitudeAndUpIncreasesAltitude) {
  const Gps gps(-22.87, -43.15, 5.0);  // Guanabara Bay, 5 m origin height
  double lat, lon, alt;
  gps.ned_to_geodetic(Vec3(0.0, 1000.0, 0.0), lat, lon, alt);
  const double phi = deg2rad(-22.87);
  EXPECT_NEAR(lon + 43.15, rad2deg(1000.0 / (normal_radius(phi) * std::cos(phi))), 1e-7);
  EXPECT_NEAR(lat, -22.87, 1e-5);
  gps.ned_to_geodetic(Vec3(0.0, 0.0, -2.0), lat, lon, alt);  // 2 m up (NED z down)
  EXPECT_NEAR(alt, 7.0, 1e-9);
  EXPECT_NEAR(lat, -22.87, 1e-12);
  EXPECT_NEAR(lon, -43.15, 1e-12);
}

TEST(GpsTest, SampleUsesAntennaOffsetAndGivesSogCog) {
  const Gps gps(45.0, 10.0);
  BoatState s = still_state(deg2rad(90.0));  // heading east
  s.eta[1] = 1000.0;
  s.nu[0] = 3.0;
  const Vec3 r_ant(0.79, 0.0, -0.55);
  Rng rng(1);
  GpsReading g;
  gps.sample(r_ant, GpsNoise{}, s, rotation_of(s), rng, g);
  EXPECT_NEAR(g.north_m, 0.0, 1e-12);
  EXPECT_NEAR(g.east_m, 1000.79, 1e-12);
  EXPECT_NEAR(g.down_m, -0.55, 1e-12);
  double lat, lon, alt;
  gps.ned_to_geodetic(Vec3(0.0, 1000.79, -0.55), lat, lon, alt);
  EXPECT_EQ(g.lat_deg, lat);
  EXPECT_EQ(g.lon_deg, lon);
  EXPECT_GT(g.lon_deg, 10.0);
  EXPECT_NEAR(g.sog_mps, 3.0, 1e-12);
  EXPECT_NEAR(g.cog_rad, deg2rad(90.0), 1e-12);

  s.nu[0] = -1.0;  // going astern: course west
  gps.sample(r_ant, GpsNoise{}, s, rotation_of(s), rng, g);
  EXPECT_NEAR(g.cog_rad, deg2rad(270.0), 1e-12);
  s.nu[0] = 0.0;
  gps.sample(r_ant, GpsNoise{}, s, rotation_of(s), rng, g);
  EXPECT_EQ(g.sog_mps, 0.0);
  EXPECT_EQ(g.cog_rad, 0.0);
}

}  // namespace
}  // namespace brisa
