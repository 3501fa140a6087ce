#include "core/rotation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace brisa {
namespace {

TEST(Rotation, YawNinetyMapsBodyForwardToEast) {
  const Mat3 r = rzyx(0.0, 0.0, deg2rad(90.0));
  const Vec3 east = r * Vec3(1.0, 0.0, 0.0);
  EXPECT_NEAR(east.x(), 0.0, 1e-12);
  EXPECT_NEAR(east.y(), 1.0, 1e-12);
}

TEST(Rotation, PositiveRollPutsStarboardDown) {
  const Mat3 r = rzyx(deg2rad(30.0), 0.0, 0.0);
  const Vec3 stbd = r * Vec3(0.0, 1.0, 0.0);
  EXPECT_GT(stbd.z(), 0.0);  // NED z is down
}

TEST(Rotation, PositivePitchPutsBowUp) {
  const Mat3 r = rzyx(0.0, deg2rad(10.0), 0.0);
  const Vec3 bow = r * Vec3(1.0, 0.0, 0.0);
  EXPECT_LT(bow.z(), 0.0);
}

TEST(Rotation, IsOrthonormal) {
  const Mat3 r = rzyx(0.3, -0.2, 2.5);
  EXPECT_TRUE((r * r.transpose()).isApprox(Mat3::Identity(), 1e-12));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(Rotation, EulerRatesOfPureYawRate) {
  const Mat3 t = tzyx(0.0, 0.0);
  const Vec3 rates = t * Vec3(0.0, 0.0, 0.5);
  EXPECT_NEAR(rates.z(), 0.5, 1e-12);
}

TEST(Rotation, FastAttitudeMatchesReferenceMatrices) {
  const Attitude a = attitude(0.3, -0.2, 2.5);
  EXPECT_TRUE(a.R.isApprox(rzyx(0.3, -0.2, 2.5), 1e-14));
  EXPECT_TRUE(a.T.isApprox(tzyx(0.3, -0.2), 1e-14));
}

TEST(Units, WrapPi) {
  EXPECT_NEAR(wrap_pi(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(deg2rad(370.0)), deg2rad(10.0), 1e-12);
}

TEST(Rotation, EulerRatesMatchTheMatrix) {
  const double phi = 0.4, theta = -0.3;
  const Vec3 w(0.2, -0.7, 1.1);
  const Vec3 r = euler_rates(std::cos(phi), std::sin(phi), std::cos(theta), std::sin(theta), w);
  EXPECT_TRUE(r.isApprox(tzyx(phi, theta) * w, 1e-15));
}

}  // namespace
}  // namespace brisa
