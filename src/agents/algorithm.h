// The trainers' common face (torch-free, so that the CLI and the training
// loop compile without <torch/torch.h>): an Algorithm collects experience
// from a TrainVecEnv and updates its networks one round at a time, saves and
// loads checkpoints, and exports its deterministic actor as TorchScript.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "agents/common/logger.h"
#include "agents/common/teacher_rollout.h"
#include "agents/common/train_env.h"
#include "agents/config.h"

namespace brisa::agents {

using EpisodeSink = std::function<void(const EpisodeEnd&)>;

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  /// Env steps taken so far (summed over envs, as in SB3's num_timesteps).
  virtual long timesteps() const = 0;
  /// One round (PPO: a rollout and its update; SAC: a block of steps with
  /// their updates). SAC stops at total_steps; PPO completes its last rollout,
  /// as SB3 does (5 x 10^5 steps of 2048 become 501,760). Stats go to progress.csv.
  virtual Stats iterate(long total_steps) = 0;
  /// Before the first iterate: behaviour cloning of `teacher` (PPO only;
  /// docs/training.md). Its env steps count in timesteps().
  virtual WarmStartResult warm_start(Policy& teacher, const WarmStartConfig& w) {
    (void)teacher, (void)w;
    throw std::invalid_argument("this algorithm has no warm start");
  }
  /// Atomic write (temp file + rename) of everything a resume needs.
  virtual void save_checkpoint(const std::string& path) const = 0;
  virtual void load_checkpoint(const std::string& path) = 0;
  /// policy.pt: TorchScript of the deterministic actor, raw observations
  /// [B x obs_dim] -> actions [B x act_dim] in the env's action space.
  virtual void export_policy(const std::string& path, const std::string& env_id) const = 0;
  /// The deterministic actor's actions (as policy.pt computes them) for raw obs [n x obs_dim].
  virtual void deterministic_actions(const float* obs, int n, float* actions) = 0;
  /// Hash-like fingerprint of the parameters (tests: same update?).
  virtual double parameter_checksum() const = 0;
};

/// The algorithm resets `env` with `seed` and steps it; episodes that end go to `sink`.
std::unique_ptr<Algorithm> make_ppo(const AgentConfig& c, TrainVecEnv& env, std::uint64_t seed, EpisodeSink sink);
std::unique_ptr<Algorithm> make_sac(const AgentConfig& c, TrainVecEnv& env, std::uint64_t seed, EpisodeSink sink);

}  // namespace brisa::agents
