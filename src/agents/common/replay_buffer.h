// SAC's replay buffer (Stable-Baselines3's ReplayBuffer layout): a ring of
// transitions (obs, action, reward, next obs, done) in float32. `done` is
// 1 only for a termination: after a time-limit truncation next_obs is the
// episode's final observation and the target bootstraps from it.
#pragma once

#include <cstdint>
#include <vector>

namespace brisa::agents {

class ReplayBuffer {
 public:
  ReplayBuffer(int capacity, int obs_dim, int act_dim);

  int capacity() const { return capacity_; }
  int size() const { return full_ ? capacity_ : pos_; }
  int pos() const { return pos_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

  void add(const float* obs, const float* action, float reward, const float* next_obs, bool terminated);
  /// Copies the rows `index[0..n)` into the batch arrays ([n x dim] each).
  void gather(const std::int64_t* index, int n, float* obs, float* action, float* reward, float* next_obs,
              float* done) const;

  // Storage, row-major; exposed for checkpoints.
  std::vector<float> observations, actions, rewards, next_observations, dones;
  void set_position(int pos, bool full) { pos_ = pos, full_ = full; }
  bool is_full() const { return full_; }

 private:
  int capacity_, obs_dim_, act_dim_;
  int pos_ = 0;
  bool full_ = false;
};

}  // namespace brisa::agents
