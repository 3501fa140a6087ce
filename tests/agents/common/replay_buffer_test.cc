#include "agents/common/replay_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace brisa::agents {
namespace {

TEST(ReplayBuffer, WrapsAroundOverwritingTheOldest) {
  ReplayBuffer b(3, 2, 1);
  for (int k = 0; k < 5; ++k) {
    const float obs[2] = {float(k), float(10 * k)}, next[2] = {float(k + 1), 0}, act = float(-k);
    b.add(obs, &act, float(100 + k), next, k == 4);
  }
  EXPECT_EQ(b.size(), 3);
  EXPECT_EQ(b.pos(), 2);
  // Rows now hold transitions 3, 4, 2.
  const std::int64_t idx[3] = {0, 1, 2};
  float obs[6], act[3], rew[3], next[6], done[3];
  b.gather(idx, 3, obs, act, rew, next, done);
  EXPECT_FLOAT_EQ(obs[0], 3.0f);
  EXPECT_FLOAT_EQ(obs[1], 30.0f);
  EXPECT_FLOAT_EQ(rew[1], 104.0f);
  EXPECT_FLOAT_EQ(done[1], 1.0f);
  EXPECT_FLOAT_EQ(done[0], 0.0f);
  EXPECT_FLOAT_EQ(act[2], -2.0f);
  EXPECT_FLOAT_EQ(next[4], 3.0f);
}

TEST(ReplayBuffer, GatherRejectsRowsNotWrittenYet) {
  ReplayBuffer b(4, 1, 1);
  const float x = 1.0f;
  b.add(&x, &x, 0.0f, &x, false);
  const std::int64_t idx = 1;
  float o, a, r, n, d;
  EXPECT_THROW(b.gather(&idx, 1, &o, &a, &r, &n, &d), std::out_of_range);
}

}  // namespace
}  // namespace brisa::agents
