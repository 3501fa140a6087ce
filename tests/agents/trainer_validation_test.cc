// The trainers against published Stable-Baselines3 results (issue 6):
// PPO solves CartPole-v1 (mean return >= 475) within 100k steps and SAC
// reaches >= -250 on Pendulum-v1 within 20k steps, seeded. The return is
// that of the deterministic policy on 20 episodes with seeds the training
// never used.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "agents/algorithm.h"
#include "agents/io/agent_yaml.h"

namespace brisa::agents {
namespace {

double evaluate(Algorithm& a, const std::string& env_id, int episodes) {
  auto env = train_env_factory(env_id)();
  std::vector<float> obs(static_cast<std::size_t>(env->obs_dim())), act(static_cast<std::size_t>(env->action_space().dim()));
  double total = 0.0;
  for (int e = 0; e < episodes; ++e) {
    env->reset(900000 + static_cast<std::uint64_t>(e), obs.data());
    for (;;) {
      a.deterministic_actions(obs.data(), 1, act.data());
      const EnvStepOut r = env->step(act.data(), obs.data());
      total += r.reward;
      if (r.terminated || r.truncated) break;
    }
  }
  return total / episodes;
}

double train_and_evaluate(const std::string& preset, const std::string& env_id, long steps) {
  const AgentConfig c = load_agent_config(preset);
  TrainVecEnv env(train_env_factory(env_id), c.num_envs, 1);
  auto algo = c.algo == "ppo" ? make_ppo(c, env, 1, [](const EpisodeEnd&) {}) : make_sac(c, env, 1, [](const EpisodeEnd&) {});
  while (algo->timesteps() < steps) algo->iterate(steps);
  const double r = evaluate(*algo, env_id, 20);
  std::printf("%s on %s after %ld steps: mean return %.1f (20 deterministic episodes)\n", c.algo.c_str(), env_id.c_str(),
              algo->timesteps(), r);
  return r;
}

TEST(TrainerValidation, PpoSolvesCartPoleWithin100kSteps) {
  EXPECT_GE(train_and_evaluate("ppo_cartpole", "CartPole-v1", 100000), 475.0);
}

TEST(TrainerValidation, SacReachesMinus250OnPendulumWithin20kSteps) {
  EXPECT_GE(train_and_evaluate("sac_pendulum", "Pendulum-v1", 20000), -250.0);
}

}  // namespace
}  // namespace brisa::agents
