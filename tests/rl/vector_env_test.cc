// VectorEnv: seeding (env i = seed + i), NEXT_STEP autoreset, thread-count
// determinism, bad actions (ARCHITECTURE.md §7, docs/tasks.md).
#include "rl/vector_env.h"

#include <gtest/gtest.h>

#include <cmath>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "rl/registry.h"

namespace brisa::rl {
namespace {

struct Buffers {
  explicit Buffers(const VectorEnv& v)
      : n(static_cast<std::size_t>(v.num_envs())),
        obs(n * v.obs_dim()), act(n * v.act_dim()), rew(n), term(n), trunc(n), info(n) {}
  std::size_t n;
  std::vector<float> obs, act, rew;
  std::vector<std::uint8_t> term, trunc;
  std::vector<EnvInfo> info;
  void step(VectorEnv& v) { v.step(act.data(), obs.data(), rew.data(), term.data(), trunc.data(), info.data()); }
};

void fill_random(Rng& rng, std::vector<float>& a) {
  for (auto& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
}

// FNV-1a over bytes.
void hash_bytes(std::uint64_t& h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ULL;
}

TEST(VectorEnv, EnvIIsSeededWithSeedPlusI) {
  VectorEnv v(load_task_spec("Eboat63-v0"), 4, 2);
  Buffers b(v);
  v.reset(100, b.obs.data(), b.info.data());
  auto single = make_env("Eboat63-v0");
  std::vector<float> o(5);
  EnvInfo info;
  for (int i = 0; i < 4; ++i) {
    single->reset(100 + i, {}, o.data(), info);
    EXPECT_EQ(std::memcmp(o.data(), &b.obs[5 * i], 5 * sizeof(float)), 0) << i;
    EXPECT_EQ(info.wind_speed_mps, b.info[i].wind_speed_mps);
  }
}

// Env i of the vector behaves like a single env with NEXT_STEP autoreset
// done by hand: same observations, rewards and flags, step by step.
TEST(VectorEnv, NextStepAutoresetMatchesASingleEnvResetByHand) {
  const auto spec = load_task_spec("Eboat63-v0", "{max_episode_steps: 7}");
  VectorEnv v(spec, 3, 2);
  Buffers b(v);
  std::vector<std::unique_ptr<WaypointEnv>> ref;
  std::vector<std::vector<float>> ro(3, std::vector<float>(5));
  std::vector<bool> ended(3, false);
  v.reset(9, b.obs.data(), b.info.data());
  EnvInfo info;
  for (int i = 0; i < 3; ++i) {
    ref.push_back(make_env("Eboat63-v0", "{max_episode_steps: 7}"));
    ref[i]->reset(9 + i, {}, ro[i].data(), info);
  }
  Rng rng(4);
  int autoresets = 0;
  for (int k = 0; k < 40; ++k) {
    fill_random(rng, b.act);
    b.step(v);
    for (int i = 0; i < 3; ++i) {
      float reward = 0.0f;
      bool term = false, trunc = false;
      if (ended[i]) {  // this step resets env i and ignores its action
        ref[i]->reset(std::nullopt, {}, ro[i].data(), info);
        ended[i] = false;
        ++autoresets;
        EXPECT_EQ(b.info[i].episode_length, 0);
      } else {
        StepResult r;
        ref[i]->step(&b.act[3 * i], ro[i].data(), r);
        reward = static_cast<float>(r.reward), term = r.terminated, trunc = r.truncated;
        ended[i] = term || trunc;
      }
      ASSERT_EQ(std::memcmp(ro[i].data(), &b.obs[5 * i], 5 * sizeof(float)), 0) << "step " << k << " env " << i;
      EXPECT_EQ(b.rew[i], reward);
      EXPECT_EQ(b.term[i], term);
      EXPECT_EQ(b.trunc[i], trunc);
    }
  }
  EXPECT_GE(autoresets, 9);  // 7-step episodes: at least 5 per env in 40 steps
}

TEST(VectorEnv, ResultsAreBitIdenticalForOneTwoAndEightThreads) {
  std::vector<std::uint64_t> hashes;
  for (int threads : {1, 2, 8}) {
    VectorEnv v(load_task_spec("Eboat63-v0"), 8, threads);
    EXPECT_EQ(v.num_threads(), threads);
    Buffers b(v);
    v.reset(2024, b.obs.data(), b.info.data());
    Rng rng(11);
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (int k = 0; k < 125; ++k) {  // 125 batched steps of 8 envs: 1,000 env steps
      fill_random(rng, b.act);
      b.step(v);
      hash_bytes(h, b.obs.data(), b.obs.size() * sizeof(float));
      hash_bytes(h, b.rew.data(), b.rew.size() * sizeof(float));
      hash_bytes(h, b.term.data(), b.n);
      hash_bytes(h, b.trunc.data(), b.n);
    }
    hashes.push_back(h);
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[0], hashes[2]);
}

TEST(VectorEnv, ANonFiniteActionIsRejectedBeforeAnyEnvMoves) {
  VectorEnv v(load_task_spec("Eboat63-v0"), 2, 2);
  Buffers b(v);
  EXPECT_THROW(b.step(v), std::logic_error);  // before reset
  v.reset(0, b.obs.data(), b.info.data());
  b.act[4] = std::nanf("");
  try {
    b.step(v);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("actions[1][1]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(v.env(0).steps(), 0);
  EXPECT_EQ(v.env(1).steps(), 0);
}

// The step that autoresets an env ignores its action (docs/tasks.md), so a
// NaN there is not an error; the other envs' actions are still checked.
TEST(VectorEnv, AResettingEnvsActionIsNotChecked) {
  VectorEnv v(load_task_spec("Eboat63-v0", "{max_episode_steps: 1}"), 2, 1);
  Buffers b(v);
  v.reset(0, b.obs.data(), b.info.data());
  b.step(v);  // both episodes end (truncated)
  ASSERT_TRUE(b.trunc[0] && b.trunc[1]);
  b.act[0] = std::nanf("");
  b.step(v);  // resets both
  EXPECT_EQ(b.info[0].episode_length, 0);
  b.act[0] = std::nanf("");
  EXPECT_THROW(b.step(v), std::invalid_argument);  // env 0 steps now
}

// A refused reset (a bad option value) changes no env and ends every episode:
// step() needs a good reset first, as for one env.
TEST(VectorEnv, ARefusedResetEndsEveryEpisode) {
  VectorEnv v(load_task_spec("Eboat63-v0"), 3, 1);
  Buffers b(v);
  v.reset(0, b.obs.data(), b.info.data());
  b.step(v);
  ResetOptions bad;
  bad.heading_rad = std::nan("");
  EXPECT_THROW(v.reset(1, b.obs.data(), b.info.data(), bad), std::invalid_argument);
  for (int i = 0; i < v.num_envs(); ++i) EXPECT_FALSE(v.env(i).running()) << i;
  EXPECT_THROW(b.step(v), std::logic_error);
  v.reset(1, b.obs.data(), b.info.data());
  EXPECT_NO_THROW(b.step(v));
}

}  // namespace
}  // namespace brisa::rl
