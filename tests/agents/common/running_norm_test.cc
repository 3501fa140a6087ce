#include "agents/common/running_norm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace brisa::agents {
namespace {

TEST(RunningNorm, MatchesTheStatisticsOfAllRowsSeen) {
  RunningNorm n(2);
  n.count = 0.0;  // exact statistics for the check (the default 1e-4 prior shifts them by ~1e-5)
  const std::vector<float> a = {1, 10, 2, 20, 3, 30}, b = {4, 40, 5, 50};
  n.update(a.data(), 3);
  n.update(b.data(), 2);
  EXPECT_NEAR(n.mean[0], 3.0, 1e-12);
  EXPECT_NEAR(n.mean[1], 30.0, 1e-12);
  EXPECT_NEAR(n.var[0], 2.0, 1e-12);    // population variance of 1..5
  EXPECT_NEAR(n.var[1], 200.0, 1e-10);
  float out[2];
  const float x[2] = {5, 30};
  n.apply(x, 1, out);
  EXPECT_NEAR(out[0], 2.0 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(out[1], 0.0, 1e-6);
  const float far[2] = {1000, 30};
  n.apply(far, 1, out);
  EXPECT_FLOAT_EQ(out[0], 10.0f);  // clipped
}

}  // namespace
}  // namespace brisa::agents
