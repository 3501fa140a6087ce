// Paper Algorithm 2 on hand-computed cases (docs/tasks.md, "Reward").
#include "rl/reward.h"

#include <gtest/gtest.h>

namespace brisa::rl {
namespace {

constexpr double kDmax = 125.0;  // 1.25 * D_0 with D_0 = 100 m

TEST(Reward, MaxDistanceIsOneAndAQuarterOfTheStartDistance) {
  EXPECT_DOUBLE_EQ(max_distance(RewardParams{}, 100.0), 125.0);
  RewardParams yara53;
  yara53.dmax_factor = 1.2;
  EXPECT_DOUBLE_EQ(max_distance(yara53, 100.0), 120.0);
}

TEST(Reward, InsideFiveMetresIsSuccessPlusOne) {
  const RewardOutcome r = waypoint_reward(RewardParams{}, 6.0, 4.99, kDmax, 5.0);
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.too_far);
  EXPECT_FALSE(waypoint_reward(RewardParams{}, 6.0, 5.0, kDmax, 0.0).success);  // D_t < 5, strictly
}

TEST(Reward, BeyondDmaxIsMinusOne) {
  const RewardOutcome r = waypoint_reward(RewardParams{}, 124.0, 125.01, kDmax, 0.0);
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_TRUE(r.too_far);
  EXPECT_FALSE(r.success);
}

TEST(Reward, ProgressIsScaledByThePropellerTerm) {
  // dD = 2 m: 2 / 125 = 0.016; with |PS| = 5: * (1 - 0.9) = 0.0016; |PS| = 3: * 0.46
  EXPECT_NEAR(waypoint_reward(RewardParams{}, 100.0, 98.0, kDmax, 0.0).reward, 0.016, 1e-15);
  EXPECT_NEAR(waypoint_reward(RewardParams{}, 100.0, 98.0, kDmax, 5.0).reward, 0.0016, 1e-15);
  EXPECT_NEAR(waypoint_reward(RewardParams{}, 100.0, 98.0, kDmax, -3.0).reward, 0.016 * 0.46, 1e-15);
}

TEST(Reward, RegressionIsPenalisedPerPropellerLevel) {
  // dD = -2 m, |PS| = 2: -2 / 125 - 0.01 * 2 = -0.036; dD = 0 takes this branch too
  EXPECT_NEAR(waypoint_reward(RewardParams{}, 98.0, 100.0, kDmax, 2.0).reward, -0.036, 1e-15);
  EXPECT_NEAR(waypoint_reward(RewardParams{}, 50.0, 50.0, kDmax, -1.0).reward, -0.01, 1e-15);
  EXPECT_EQ(waypoint_reward(RewardParams{}, 50.0, 50.0, kDmax, 0.0).reward, 0.0);
}

TEST(Reward, PropellerLevelAboveFiveCountsAsFive) {
  EXPECT_NEAR(waypoint_reward(RewardParams{}, 100.0, 98.0, kDmax, 7.0).reward, 0.0016, 1e-15);
}

TEST(Reward, OriginalEboat53CountsRegressionTwice) {
  RewardParams p;
  p.success_radius_m = 5.1;
  p.dmax_factor = 1.2;
  p.regress_gain = 2.0;
  // 2 * (-3) / 120 - 0.01 * 1 = -0.06
  EXPECT_NEAR(waypoint_reward(p, 40.0, 43.0, 120.0, 1.0).reward, -0.06, 1e-15);
  EXPECT_TRUE(waypoint_reward(p, 6.0, 5.05, 120.0, 0.0).success);
}

}  // namespace
}  // namespace brisa::rl
