// The training loop behind `brisa train` (docs/agents.md): builds the envs,
// the algorithm and the logs, iterates to the step budget with periodic
// atomic checkpoints, and writes checkpoint.pt and policy.pt at the end.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "agents/common/teacher_rollout.h"
#include "agents/config.h"

namespace brisa::agents {

struct TrainOptions {
  std::string env_id;
  std::string algo;          ///< "ppo" | "sac"
  long total_steps = 500000;
  std::uint64_t seed = 0;
  int num_envs = 0;          ///< 0: the config's
  int threads = 0;           ///< env threads; 0: min(num_envs, hardware threads)
  std::string overrides;     ///< task-file overrides
  std::string out_dir;
  bool resume = false;       ///< continue from out_dir/checkpoint.pt
  bool quiet = false;
  /// Called once the envs and the algorithm are built (and the checkpoint
  /// loaded), before anything is written to out_dir.
  std::function<void()> before_writing;
};

struct TrainResult {
  long timesteps = 0;        ///< the warm start's included
  long steps_this_run = 0;   ///< of this invocation (a resumed run's new steps), the warm start's included
  double wall_s = 0.0;       ///< of this invocation, the warm start's included
  WarmStartResult warm_start;  ///< teacher_steps 0: none (or resumed)
  int episodes = 0;
  double mean_return = 0.0;  ///< last 100 episodes
  double mean_length = 0.0;
  double success_rate = 0.0;
  int num_envs = 0, threads = 0;
};

/// Throws InputError (bad env id / config) or std::runtime_error.
TrainResult train(const TrainOptions& o, const AgentConfig& config);

}  // namespace brisa::agents
