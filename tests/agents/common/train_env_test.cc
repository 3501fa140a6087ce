#include "agents/common/train_env.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/error.h"

namespace brisa::agents {
namespace {

struct Buffers {
  explicit Buffers(const TrainVecEnv& e)
      : obs(static_cast<std::size_t>(e.num_envs() * e.obs_dim())),
        final_obs(obs.size()),
        act(static_cast<std::size_t>(e.num_envs() * e.action_space().dim())),
        rew(static_cast<std::size_t>(e.num_envs())),
        term(rew.size()),
        trunc(rew.size()) {}
  void step(TrainVecEnv& e) { e.step(act.data(), obs.data(), rew.data(), term.data(), trunc.data(), final_obs.data()); }
  std::vector<float> obs, final_obs, act, rew;
  std::vector<std::uint8_t> term, trunc;
};

TEST(TrainVecEnv, AutoresetHandsOutTheFinalObservationAndCountsTheEpisode) {
  TrainVecEnv env(train_env_factory("CartPole-v1"), 2, 1);
  Buffers b(env);
  env.reset(7, b.obs.data());
  b.act = {1.0f, 1.0f};  // always right: both fall within 100 steps
  int ended = 0;
  for (int k = 0; k < 100 && ended == 0; ++k) {
    b.step(env);
    for (const EpisodeEnd& e : env.ended()) {
      ++ended;
      EXPECT_TRUE(b.term[static_cast<std::size_t>(e.env)]);
      EXPECT_EQ(e.length, k + 1);
      EXPECT_DOUBLE_EQ(e.episode_return, k + 1.0);
      // The final obs is past the limits; the returned obs is a fresh start.
      const float* f = b.final_obs.data() + e.env * 4;
      EXPECT_TRUE(std::abs(f[2]) > 0.2 || std::abs(f[0]) > 2.4);
      EXPECT_LE(std::abs(b.obs[static_cast<std::size_t>(e.env * 4 + 2)]), 0.05f);
    }
  }
  EXPECT_GT(ended, 0);
}

TEST(TrainVecEnv, RestoreReplaysToTheSameState) {
  TrainVecEnv a(train_env_factory("Eboat63-v0"), 3, 2);
  Buffers ba(a);
  a.reset(11, ba.obs.data());
  for (int k = 0; k < 25; ++k) {
    for (std::size_t i = 0; i < ba.act.size(); ++i) ba.act[i] = static_cast<float>(((k * 7 + static_cast<int>(i) * 3) % 11) / 5.0 - 1.0);
    ba.step(a);
  }
  const TrainVecEnv::Snapshot snap = a.snapshot();
  TrainVecEnv b(train_env_factory("Eboat63-v0"), 3, 1);
  Buffers bb(b);
  b.restore(snap, bb.obs.data());
  EXPECT_EQ(ba.obs, bb.obs);  // bit-identical
  bb.act = ba.act;
  for (int k = 0; k < 5; ++k) {
    ba.step(a);
    bb.step(b);
  }
  EXPECT_EQ(ba.obs, bb.obs);
  EXPECT_EQ(ba.rew, bb.rew);
}

TEST(TrainVecEnv, UnknownIdIsAnInputError) {
  EXPECT_THROW(train_env_factory("NoSuchEnv-v9"), InputError);
  EXPECT_TRUE(is_classic_env("Pendulum-v1"));
  EXPECT_FALSE(is_classic_env("Eboat62-v0"));
}

}  // namespace
}  // namespace brisa::agents
