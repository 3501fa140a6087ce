// What a trainer steps: TrainEnv (one env, reset with a seed, step with an
// action) over the waypoint tasks and the classic-control envs, and
// TrainVecEnv, N of them over a thread pool with Stable-Baselines3's
// autoreset (an ended episode's final observation is handed out and the
// env is reset in the same step). Episode k of env i is reset with
// derive_seed(seed + i, k), so an env's state is its episode index plus
// the actions of its current episode: checkpoints store those and replay
// them on resume (bit-identical, the physics being deterministic).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rl/thread_pool.h"

namespace brisa::rl {
class WaypointEnv;
}

namespace brisa::agents {

/// A Box (continuous, bounds per component) or Discrete(n) action space.
struct ActionSpace {
  bool discrete = false;
  int n = 0;                     ///< discrete: number of actions
  std::vector<float> low, high;  ///< box bounds
  /// Floats per action: 1 for discrete (the index), else the box dimension.
  int dim() const { return discrete ? 1 : static_cast<int>(low.size()); }
};

struct EnvStepOut {
  float reward = 0.0f;
  bool terminated = false, truncated = false;
  bool success = false;  ///< the task's `is_success` (false for envs without one)
};

class TrainEnv {
 public:
  virtual ~TrainEnv() = default;
  virtual int obs_dim() const = 0;
  virtual ActionSpace action_space() const = 0;
  virtual void reset(std::uint64_t seed, float* obs) = 0;
  /// action: dim() floats (a discrete index as a float).
  virtual EnvStepOut step(const float* action, float* obs) = 0;
  /// The waypoint env behind a task's TrainEnv (stepped in groups by
  /// TrainVecEnv: rl::WaypointEnv::step_group), else nullptr.
  virtual rl::WaypointEnv* waypoint_env() { return nullptr; }
};

using TrainEnvFactory = std::function<std::unique_ptr<TrainEnv>()>;

/// Makes envs of "CartPole-v1", "Pendulum-v1" or a task id of data/tasks
/// (task-file overrides apply to tasks only; the task is loaded once).
/// Throws InputError for an unknown id or bad overrides.
TrainEnvFactory train_env_factory(const std::string& id, const std::string& overrides = "");

/// True for the classic-control ids.
bool is_classic_env(const std::string& id);

struct EpisodeEnd {
  int env = 0;
  double episode_return = 0.0;
  int length = 0;
  bool success = false;
};

class TrainVecEnv {
 public:
  TrainVecEnv(const TrainEnvFactory& make, int num_envs, int num_threads);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int obs_dim() const { return obs_dim_; }
  const ActionSpace& action_space() const { return space_; }

  /// Every env starts episode 0: obs [N x obs_dim].
  void reset(std::uint64_t seed, float* obs);
  /// actions [N x dim]; obs, final_obs [N x obs_dim] (final_obs row i is
  /// written only where the episode ended: terminated[i] || truncated[i]);
  /// rewards, terminated, truncated [N]. Ended episodes: ended().
  void step(const float* actions, float* obs, float* rewards, std::uint8_t* terminated,
            std::uint8_t* truncated, float* final_obs);
  const std::vector<EpisodeEnd>& ended() const { return ended_; }

  /// Everything needed to rebuild the envs' states (checkpoints).
  struct Snapshot {
    std::uint64_t seed = 0;
    std::vector<std::uint64_t> episode;      ///< per env: index of the running episode
    std::vector<std::vector<float>> actions; ///< per env: actions of the running episode
  };
  Snapshot snapshot() const;
  /// Resets and replays every env to the snapshot's state; writes obs.
  void restore(const Snapshot& s, float* obs);

 private:
  struct Slot {
    std::unique_ptr<TrainEnv> env;
    std::uint64_t episode = 0;
    std::vector<float> actions;
    double ret = 0.0;
    int length = 0;
  };
  void start_episode(int i, float* obs);

  std::vector<Slot> envs_;
  int obs_dim_ = 0;
  ActionSpace space_;
  std::uint64_t seed_ = 0;
  rl::ThreadPool pool_;
  std::vector<EpisodeEnd> ended_;
  std::vector<std::uint8_t> ended_flag_;
  std::vector<EpisodeEnd> ended_slot_;
};

}  // namespace brisa::agents
