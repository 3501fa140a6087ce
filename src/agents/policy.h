// Policy: anything that turns a task's observations into actions — the
// sailing PID, a TorchScript policy, a trainer's actor. Batched: obs
// [n x obs_dim] -> actions [n x act_dim], both float32 in the task's
// scaled spaces (docs/tasks.md). Stateful controllers (the PID's tack
// side, derivative memory) keep one memory per env index.
#pragma once

#include <string>

namespace brisa::agents {

class Policy {
 public:
  virtual ~Policy() = default;
  /// Short name for reports ("pid", a file name).
  virtual std::string name() const = 0;
  /// Env `env_index` starts an episode: forget its memory.
  virtual void begin_episode(int env_index) { (void)env_index; }
  /// actions[i] for obs[i], i < n (n <= the number of envs it was made for).
  virtual void act(const float* obs, int n, float* actions) = 0;
};

}  // namespace brisa::agents
