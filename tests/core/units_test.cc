// Angle wrapping and compass degrees (core/units.h): the documented ranges
// hold at their edges.
#include "core/units.h"

#include <gtest/gtest.h>

#include <cmath>

namespace brisa {
namespace {

TEST(Units, Wrap2PiIsInZeroToTwoPi) {
  EXPECT_EQ(wrap_2pi(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap_2pi(-kPi / 2), 1.5 * kPi);
  EXPECT_DOUBLE_EQ(wrap_2pi(5 * kPi), kPi);
  EXPECT_FALSE(std::signbit(wrap_2pi(-0.0)));  // -0 is +0
  EXPECT_EQ(wrap_2pi(-1e-300), 0.0);           // 2 pi - 1e-300 rounds to 2 pi: 0
  EXPECT_LT(wrap_2pi(-1e-17), kTwoPi);
  for (const double a : {-1e-16, -1e-12, kTwoPi, -kTwoPi, 1e6, -1e6}) {
    EXPECT_GE(wrap_2pi(a), 0.0) << a;
    EXPECT_LT(wrap_2pi(a), kTwoPi) << a;
  }
}

TEST(Units, ANonFiniteAngleStaysNotANumber) {
  for (const double a : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    EXPECT_TRUE(std::isnan(wrap_2pi(a))) << a;  // not 0 (north)
    EXPECT_TRUE(std::isnan(compass_deg(a))) << a;
    EXPECT_TRUE(std::isnan(wrap_pi(a))) << a;
  }
}

TEST(Units, CompassDegreesAreInZeroTo360) {
  EXPECT_DOUBLE_EQ(compass_deg(kPi / 2), 90.0);
  EXPECT_DOUBLE_EQ(compass_deg(-kPi / 2), 270.0);
  EXPECT_FALSE(std::signbit(compass_deg(-0.0)));
  for (const double a : {-1e-300, -1e-17, -1e-16, std::nextafter(kTwoPi, 0.0)}) {
    EXPECT_GE(compass_deg(a), 0.0) << a;
    EXPECT_LT(compass_deg(a), 360.0) << a;
  }
}

}  // namespace
}  // namespace brisa
