#include "agents/common/rollout_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace brisa::agents {
namespace {

// One env, three steps, gamma 0.9, lambda 0.8: every number below worked out by hand.
TEST(RolloutBuffer, GaeOnAHandComputedTrace) {
  RolloutBuffer b(3, 1, 1, 1);
  const float obs = 0, act = 0, logp = 0;
  const std::uint8_t start = 0;
  const float rewards[3] = {1.0f, 0.0f, 2.0f}, values[3] = {0.5f, 1.0f, 1.5f};
  for (int t = 0; t < 3; ++t) b.add(&obs, &act, &rewards[t], &start, &values[t], &logp);
  const float last_value = 2.0f;
  const std::uint8_t last_done = 0;
  b.compute_returns_and_advantage(&last_value, &last_done, 0.9, 0.8);
  // delta2 = 2 + 0.9*2 - 1.5 = 2.3;      A2 = 2.3
  // delta1 = 0 + 0.9*1.5 - 1 = 0.35;     A1 = 0.35 + 0.72*2.3 = 2.006
  // delta0 = 1 + 0.9*1 - 0.5 = 1.4;      A0 = 1.4 + 0.72*2.006 = 2.84432
  EXPECT_NEAR(b.advantages[2], 2.3, 1e-6);
  EXPECT_NEAR(b.advantages[1], 2.006, 1e-6);
  EXPECT_NEAR(b.advantages[0], 2.84432, 1e-6);
  EXPECT_NEAR(b.returns[0], 2.84432 + 0.5, 1e-6);
  EXPECT_NEAR(b.returns[2], 3.8, 1e-6);
}

// An episode ends after step 0 (obs of step 1 starts a new one): the trace
// is cut there. Truncated: its reward carries gamma V(final obs); a
// termination would not.
TEST(RolloutBuffer, TruncationBootstrapsAndEpisodeEndsCutTheTrace) {
  for (const bool truncated : {true, false}) {
    RolloutBuffer b(2, 1, 1, 1);
    const float obs = 0, act = 0, logp = 0;
    float r0 = 1.0f;
    const float final_value = 3.0f;
    const std::uint8_t trunc = truncated ? 1 : 0;
    bootstrap_truncated(&r0, &trunc, &final_value, 1, 0.9);
    EXPECT_FLOAT_EQ(r0, truncated ? 1.0f + 0.9f * 3.0f : 1.0f);
    const float v0 = 0.5f, v1 = 10.0f, r1 = 0.0f;
    const std::uint8_t s0 = 1, s1 = 1;  // step 1's obs starts an episode
    b.add(&obs, &act, &r0, &s0, &v0, &logp);
    b.add(&obs, &act, &r1, &s1, &v1, &logp);
    const float last_value = 4.0f;
    const std::uint8_t last_done = 0;
    b.compute_returns_and_advantage(&last_value, &last_done, 0.9, 0.95);
    // A0 = r0 - V0: neither V1 = 10 nor A1 leaks across the episode end.
    EXPECT_NEAR(b.advantages[0], r0 - 0.5, 1e-6);
    EXPECT_NEAR(b.returns[0], r0, 1e-6);
    EXPECT_NEAR(b.advantages[1], 0.0 + 0.9 * 4.0 - 10.0, 1e-6);
  }
}

TEST(RolloutBuffer, LastDoneStopsTheBootstrapAndEnvsStayApart) {
  RolloutBuffer b(1, 2, 1, 1);
  const float obs[2] = {0, 0}, act[2] = {0, 0}, logp[2] = {0, 0}, rew[2] = {1.0f, 1.0f}, val[2] = {0.0f, 0.0f};
  const std::uint8_t start[2] = {0, 0};
  b.add(obs, act, rew, start, val, logp);
  const float last[2] = {5.0f, 5.0f};
  const std::uint8_t done[2] = {1, 0};
  b.compute_returns_and_advantage(last, done, 0.5, 1.0);
  EXPECT_NEAR(b.returns[0], 1.0, 1e-6);        // ended: no bootstrap
  EXPECT_NEAR(b.returns[1], 1.0 + 2.5, 1e-6);  // running: r + gamma V
  EXPECT_TRUE(b.full());
  EXPECT_THROW(b.add(obs, act, rew, start, val, logp), std::logic_error);
}

}  // namespace
}  // namespace brisa::agents
