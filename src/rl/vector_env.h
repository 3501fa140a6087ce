// VectorEnv: N WaypointEnvs of one task stepped in blocks over a persistent
// thread pool, into caller-owned contiguous float32 buffers (Gymnasium's
// VectorEnv shapes; ARCHITECTURE.md §7). Autoreset mode NEXT_STEP: the step
// after an env's episode ends resets it (no seed: its RNG continues) and
// returns the first observation with reward 0, terminated = truncated =
// false, ignoring its action. reset(seed) seeds env i with seed + i.
// Every env owns its state and RNG, so results are bit-identical for any
// thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "rl/thread_pool.h"
#include "rl/waypoint_env.h"

namespace brisa::rl {

class VectorEnv {
 public:
  /// num_threads <= 0: one per hardware thread (at most num_envs).
  VectorEnv(std::shared_ptr<const TaskSpec> task, int num_envs, int num_threads = 1);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int num_threads() const { return pool_.threads(); }
  int obs_dim() const { return static_cast<int>(single_observation_space().dim()); }
  int act_dim() const { return static_cast<int>(single_action_space().dim()); }
  const Box& single_observation_space() const { return envs_.front().observation_space(); }
  const Box& single_action_space() const { return envs_.front().action_space(); }
  const TaskSpec& task() const { return envs_.front().task(); }
  const WaypointEnv& env(int i) const { return envs_[static_cast<std::size_t>(i)]; }
  /// For runtime changes (WaypointEnv::set_weather) between steps.
  WaypointEnv& mutable_env(int i) { return envs_[static_cast<std::size_t>(i)]; }
  /// Ends every episode (as a refused reset does): step() then needs a reset.
  void end_episodes() {
    for (WaypointEnv& e : envs_) e.end_episode();
    started_ = false;
  }

  /// Resets every env: obs [N x obs_dim], infos [N]. options apply to all.
  void reset(std::optional<std::uint64_t> seed, float* obs, EnvInfo* infos,
             const ResetOptions& options = {});
  /// actions [N x act_dim]; obs [N x obs_dim]; rewards, terminated, truncated
  /// [N]; infos [N]. Throws std::invalid_argument (non-finite action) before
  /// any env moves, std::logic_error before the first reset().
  void step(const float* actions, float* obs, float* rewards, std::uint8_t* terminated,
            std::uint8_t* truncated, EnvInfo* infos);

 private:
  static int resolve_threads(int requested, int num_envs);

  std::vector<WaypointEnv> envs_;
  std::vector<std::uint8_t> autoreset_;
  ThreadPool pool_;
  bool started_ = false;
};

}  // namespace brisa::rl
