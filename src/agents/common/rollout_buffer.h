// PPO's rollout storage and its advantage estimate (GAE, Schulman et al.
// 2016, Eq. 11-16), laid out like Stable-Baselines3's RolloutBuffer:
// n_steps x n_envs rows, float32. A time-limit truncation is handled by
// the caller by adding gamma * V(final obs) to that step's reward (the
// bootstrap), after which every episode end cuts the trace.
#pragma once

#include <cstdint>
#include <vector>

namespace brisa::agents {

/// The time-limit bootstrap (SB3 collect_rollouts): rewards[i] += gamma *
/// final_values[i] where truncated[i] (a termination gets nothing).
void bootstrap_truncated(float* rewards, const std::uint8_t* truncated, const float* final_values, int n,
                         double gamma);

class RolloutBuffer {
 public:
  RolloutBuffer(int n_steps, int n_envs, int obs_dim, int act_dim);

  int n_steps() const { return n_steps_; }
  int n_envs() const { return n_envs_; }
  int size() const { return n_steps_ * n_envs_; }
  bool full() const { return pos_ == n_steps_; }
  void clear() { pos_ = 0; }

  /// One vector step: obs [N x obs_dim], actions [N x act_dim], rewards,
  /// values, log_probs [N], episode_starts [N] (1 = obs is an episode's first).
  void add(const float* obs, const float* actions, const float* rewards, const std::uint8_t* episode_starts,
           const float* values, const float* log_probs);
  /// Reward of the latest step of env i (the truncation bootstrap adds to it).
  float& last_reward(int env) { return rewards_[static_cast<std::size_t>((pos_ - 1) * n_envs_ + env)]; }

  /// GAE(lambda) advantages and returns = advantages + values. last_values
  /// = V(obs after the last step); dones [N] = that obs starts an episode.
  void compute_returns_and_advantage(const float* last_values, const std::uint8_t* dones, double gamma,
                                     double gae_lambda);

  // Row r = step * n_envs + env.
  std::vector<float> observations, actions, rewards_, values, log_probs, advantages, returns;
  std::vector<std::uint8_t> episode_starts;

 private:
  int n_steps_, n_envs_, obs_dim_, act_dim_;
  int pos_ = 0;
};

}  // namespace brisa::agents
