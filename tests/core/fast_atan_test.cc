#include "core/fast_atan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace brisa {
namespace {

TEST(FastAtan, MatchesStdAtan2Everywhere) {
  Rng rng(7);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = rng.uniform(-10.0, 10.0), x = rng.uniform(-10.0, 10.0);
    worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1e-13);
  // the reduction's lo + hi must not overflow near the largest doubles
  for (const double big : {1.7e308, 1e308, 9e307}) {
    for (const double other : {1e308, -1.5e308, 1.0, -3e307}) {
      EXPECT_NEAR(fast_atan2(big, other), std::atan2(big, other), 1e-13) << big << " " << other;
      EXPECT_NEAR(fast_atan2(other, -big), std::atan2(other, -big), 1e-13) << other << " " << -big;
    }
  }
}

TEST(FastAtan, AxesAndQuadrants) {
  EXPECT_DOUBLE_EQ(fast_atan2(0.0, 1.0), 0.0);
  EXPECT_NEAR(fast_atan2(1.0, 0.0), M_PI / 2, 1e-15);
  EXPECT_NEAR(fast_atan2(-1.0, 0.0), -M_PI / 2, 1e-15);
  EXPECT_NEAR(fast_atan2(0.0, -1.0), M_PI, 1e-15);
  EXPECT_NEAR(fast_atan2(1.0, 1.0), M_PI / 4, 1e-15);
  EXPECT_NEAR(fast_atan2(-1.0, -1.0), -3 * M_PI / 4, 1e-15);
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
}

TEST(FastAtan, FourLanesMatchScalarInTheUpperHalfPlane) {
  Rng rng(3);
  for (int i = 0; i < 50000; ++i) {
    Double4 y, x;
    for (int j = 0; j < 4; ++j) {
      y[j] = i % 1000 == 0 ? 0.0 : rng.uniform(0.0, 10.0);
      x[j] = i % 1000 == 0 && j < 2 ? 0.0 : rng.uniform(-10.0, 10.0);
    }
    const Double4 a = fast_atan2_upper(y, x);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a[j], fast_atan2(y[j], x[j]), 1e-15);
  }
  EXPECT_EQ(fast_atan2_upper(Double4{}, Double4{})[0], 0.0);
}

}  // namespace
}  // namespace brisa
