#include "rl/vector_env.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "rl/registry.h"
#include "sim/physics/batch_step.h"

namespace brisa::rl {

int VectorEnv::resolve_threads(int requested, int num_envs) {
  if (num_envs < 1) throw std::invalid_argument("VectorEnv: num_envs must be >= 1");
  int t = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(t, num_envs);
}

VectorEnv::VectorEnv(std::shared_ptr<const TaskSpec> task, int num_envs, int num_threads)
    : autoreset_(static_cast<std::size_t>(std::max(num_envs, 0)), 0),
      pool_(resolve_threads(num_threads, num_envs)) {
  const auto model = task_boat(*task);
  envs_.reserve(static_cast<std::size_t>(num_envs));
  for (int i = 0; i < num_envs; ++i) envs_.emplace_back(task, model);
}

void VectorEnv::reset(std::optional<std::uint64_t> seed, float* obs, EnvInfo* infos,
                      const ResetOptions& options) {
  if (const std::string p = reset_options_problem(options); !p.empty()) {  // before any env changes
    end_episodes();  // refused: a reset is needed, as for one env
    throw std::invalid_argument(p);
  }
  const std::size_t od = single_observation_space().dim();
  pool_.parallel_for(num_envs(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      std::optional<std::uint64_t> s;
      if (seed) s = *seed + static_cast<std::uint64_t>(i);
      envs_[i].reset(s, options, obs + od * i, infos[i]);
      autoreset_[i] = 0;
    }
  });
  started_ = true;
}

void VectorEnv::step(const float* actions, float* obs, float* rewards, std::uint8_t* terminated,
                     std::uint8_t* truncated, EnvInfo* infos) {
  if (!started_) throw std::logic_error("VectorEnv::step() before reset()");
  const std::size_t od = single_observation_space().dim(), ad = single_action_space().dim();
  for (std::size_t k = 0; k < ad * envs_.size(); ++k)
    if (!autoreset_[k / ad] && !std::isfinite(actions[k]))  // a resetting env's action is ignored
      throw std::invalid_argument("actions[" + std::to_string(k / ad) + "][" + std::to_string(k % ad) +
                                  "] = " + std::to_string(actions[k]) + ": must be finite, in [-1, 1]");
  pool_.parallel_for(num_envs(), [&](int begin, int end) {
    // the envs that step go in groups whose physics is batched (the same
    // bits as one at a time, so the grouping does not matter)
    std::array<WaypointEnv*, kBatchLanes> group;
    std::array<const float*, kBatchLanes> acts;
    std::array<float*, kBatchLanes> outs;
    std::array<int, kBatchLanes> index;
    std::array<StepResult, kBatchLanes> results;
    std::size_t n = 0;
    const auto flush = [&] {
      WaypointEnv::step_group(std::span<WaypointEnv* const>(group.data(), n), acts.data(), outs.data(),
                              results.data());
      for (std::size_t q = 0; q < n; ++q) {
        const int i = index[q];
        const StepResult& r = results[q];
        rewards[i] = static_cast<float>(r.reward);
        terminated[i] = r.terminated;
        truncated[i] = r.truncated;
        infos[i] = r.info;
        autoreset_[i] = r.terminated || r.truncated;
      }
      n = 0;
    };
    for (int i = begin; i < end; ++i) {
      float* o = obs + od * i;
      if (autoreset_[i]) {
        envs_[i].reset(std::nullopt, ResetOptions{}, o, infos[i]);
        rewards[i] = 0.0f;
        terminated[i] = truncated[i] = 0;
        autoreset_[i] = 0;
        continue;
      }
      group[n] = &envs_[i];
      acts[n] = actions + ad * i;
      outs[n] = o;
      index[n++] = i;
      if (n == group.size()) flush();
    }
    if (n > 0) flush();
  });
}

}  // namespace brisa::rl
