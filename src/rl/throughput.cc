#include "rl/throughput.h"

#include <chrono>
#include <vector>

#include "core/rng.h"
#include "rl/registry.h"
#include "rl/vector_env.h"

namespace brisa::rl {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void random_actions(Rng& rng, std::vector<float>& a) {
  for (auto& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
}

}  // namespace

Throughput measure_env(const std::string& task_id, double min_seconds) {
  auto env = make_env(task_id);
  std::vector<float> obs(env->observation_space().dim()), act(env->action_space().dim());
  Rng rng(1);
  EnvInfo info;
  StepResult r;
  env->reset(0, {}, obs.data(), info);
  Throughput t;
  const auto t0 = Clock::now();
  do {
    for (int k = 0; k < 50; ++k, ++t.steps) {
      random_actions(rng, act);
      env->step(act.data(), obs.data(), r);
      if (r.terminated || r.truncated) env->reset(std::nullopt, {}, obs.data(), info);
    }
    t.seconds = since(t0);
  } while (t.seconds < min_seconds);
  t.steps_per_s = static_cast<double>(t.steps) / t.seconds;
  return t;
}

Throughput measure_vector_env(const std::string& task_id, int num_envs, int num_threads, double min_seconds) {
  VectorEnv v(load_task_spec(task_id), num_envs, num_threads);
  const std::size_t n = static_cast<std::size_t>(num_envs);
  std::vector<float> obs(n * v.obs_dim()), act(n * v.act_dim()), rew(n);
  std::vector<std::uint8_t> term(n), trunc(n);
  std::vector<EnvInfo> info(n);
  Rng rng(1);
  v.reset(0, obs.data(), info.data());
  Throughput t;
  const auto t0 = Clock::now();
  do {
    for (int k = 0; k < 10; ++k, t.steps += num_envs) {
      random_actions(rng, act);
      v.step(act.data(), obs.data(), rew.data(), term.data(), trunc.data(), info.data());
    }
    t.seconds = since(t0);
  } while (t.seconds < min_seconds);
  t.steps_per_s = static_cast<double>(t.steps) / t.seconds;
  return t;
}

}  // namespace brisa::rl
