#include "agents/common/rollout_buffer.h"

#include <algorithm>
#include <stdexcept>

namespace brisa::agents {

void bootstrap_truncated(float* rewards, const std::uint8_t* truncated, const float* final_values, int n,
                         double gamma) {
  for (int i = 0; i < n; ++i)
    if (truncated[i]) rewards[i] += static_cast<float>(gamma * final_values[i]);
}

RolloutBuffer::RolloutBuffer(int n_steps, int n_envs, int obs_dim, int act_dim)
    : n_steps_(n_steps), n_envs_(n_envs), obs_dim_(obs_dim), act_dim_(act_dim) {
  if (n_steps < 1 || n_envs < 1) throw std::invalid_argument("RolloutBuffer: n_steps and n_envs must be >= 1");
  const auto rows = static_cast<std::size_t>(n_steps) * static_cast<std::size_t>(n_envs);
  observations.resize(rows * static_cast<std::size_t>(obs_dim));
  actions.resize(rows * static_cast<std::size_t>(act_dim));
  for (auto* v : {&rewards_, &values, &log_probs, &advantages, &returns}) v->resize(rows);
  episode_starts.resize(rows);
}

void RolloutBuffer::add(const float* obs, const float* act, const float* rew, const std::uint8_t* starts,
                        const float* val, const float* logp) {
  if (full()) throw std::logic_error("RolloutBuffer::add: buffer is full");
  const auto row = static_cast<std::size_t>(pos_) * static_cast<std::size_t>(n_envs_);
  const auto n = static_cast<std::size_t>(n_envs_);
  std::copy(obs, obs + n * static_cast<std::size_t>(obs_dim_), observations.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(obs_dim_)));
  std::copy(act, act + n * static_cast<std::size_t>(act_dim_), actions.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(act_dim_)));
  std::copy(rew, rew + n, rewards_.begin() + static_cast<std::ptrdiff_t>(row));
  std::copy(starts, starts + n, episode_starts.begin() + static_cast<std::ptrdiff_t>(row));
  std::copy(val, val + n, values.begin() + static_cast<std::ptrdiff_t>(row));
  std::copy(logp, logp + n, log_probs.begin() + static_cast<std::ptrdiff_t>(row));
  ++pos_;
}

void RolloutBuffer::compute_returns_and_advantage(const float* last_values, const std::uint8_t* dones,
                                                  double gamma, double gae_lambda) {
  // delta_t = r_t + gamma V(s_{t+1}) (1 - done_{t+1}) - V(s_t);
  // A_t = delta_t + gamma lambda (1 - done_{t+1}) A_{t+1}  (Schulman et al. 2016, Eq. 16)
  for (int e = 0; e < n_envs_; ++e) {
    double last_gae = 0.0;
    for (int t = pos_ - 1; t >= 0; --t) {
      const auto r = static_cast<std::size_t>(t * n_envs_ + e);
      double next_value, next_non_terminal;
      if (t == pos_ - 1) {
        next_value = last_values[e];
        next_non_terminal = dones[e] ? 0.0 : 1.0;
      } else {
        const auto next = r + static_cast<std::size_t>(n_envs_);
        next_value = values[next];
        next_non_terminal = episode_starts[next] ? 0.0 : 1.0;
      }
      const double delta = rewards_[r] + gamma * next_value * next_non_terminal - values[r];
      last_gae = delta + gamma * gae_lambda * next_non_terminal * last_gae;
      advantages[r] = static_cast<float>(last_gae);
      returns[r] = static_cast<float>(last_gae + values[r]);
    }
  }
}

}  // namespace brisa::agents
