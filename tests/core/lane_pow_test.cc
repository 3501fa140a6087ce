// lane_pow / lane_log / lane_exp against libm, and the same bits for a
// double and for each Double4 lane.
#include "core/lane_pow.h"

#include <gtest/gtest.h>

#include <cmath>

namespace brisa {
namespace {

TEST(LanePow, WithinAFewUlpOfLibmOverTheWindProfileRange) {
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.005 + 0.005 * i;           // h / h_ref, 0.005..100
    const double a = 0.05 + 0.1 * (i % 10);       // shear exponents 0.05..0.95
    const double f = lane_pow(x, a);
    worst = std::max(worst, std::abs(f - std::pow(x, a)) / std::pow(x, a));
    const Double4 v = lane_pow(Double4{x, 2.0 * x, x, 0.5 * x}, Double4{a, a, a, a});
    ASSERT_EQ(v[0], f);
    ASSERT_EQ(v[2], f);
    ASSERT_EQ(v[1], lane_pow(2.0 * x, a));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(LanePow, LogAndExpOverTheirRanges) {
  for (double x : {1e-300, 1e-10, 0.3, 1.0, 1.5, 2.0, 7.0, 1e10, 1e300})
    EXPECT_NEAR(lane_log(x), std::log(x), 1e-15 * std::max(1.0, std::abs(std::log(x)))) << x;
  for (double y : {-700.0, -20.0, -1.0, -1e-9, 0.0, 0.3, 1.0, 50.0, 700.0})
    EXPECT_NEAR(lane_exp(y) / std::exp(y), 1.0, 1e-15) << y;
  EXPECT_EQ(lane_exp(0.0), 1.0);
  EXPECT_EQ(lane_log(1.0), 0.0);
}

}  // namespace
}  // namespace brisa
