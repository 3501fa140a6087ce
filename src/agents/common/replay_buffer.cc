#include "agents/common/replay_buffer.h"

#include <algorithm>
#include <stdexcept>

namespace brisa::agents {

ReplayBuffer::ReplayBuffer(int capacity, int obs_dim, int act_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim) {
  if (capacity < 1) throw std::invalid_argument("ReplayBuffer: capacity must be >= 1");
  const auto c = static_cast<std::size_t>(capacity);
  observations.resize(c * static_cast<std::size_t>(obs_dim));
  next_observations.resize(c * static_cast<std::size_t>(obs_dim));
  actions.resize(c * static_cast<std::size_t>(act_dim));
  rewards.resize(c);
  dones.resize(c);
}

void ReplayBuffer::add(const float* obs, const float* action, float reward, const float* next_obs,
                       bool terminated) {
  const auto p = static_cast<std::size_t>(pos_);
  const auto od = static_cast<std::size_t>(obs_dim_), ad = static_cast<std::size_t>(act_dim_);
  std::copy(obs, obs + od, observations.begin() + static_cast<std::ptrdiff_t>(p * od));
  std::copy(next_obs, next_obs + od, next_observations.begin() + static_cast<std::ptrdiff_t>(p * od));
  std::copy(action, action + ad, actions.begin() + static_cast<std::ptrdiff_t>(p * ad));
  rewards[p] = reward;
  dones[p] = terminated ? 1.0f : 0.0f;
  if (++pos_ == capacity_) pos_ = 0, full_ = true;
}

void ReplayBuffer::gather(const std::int64_t* index, int n, float* obs, float* action, float* reward,
                          float* next_obs, float* done) const {
  const auto od = static_cast<std::size_t>(obs_dim_), ad = static_cast<std::size_t>(act_dim_);
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(index[k]);
    if (index[k] < 0 || index[k] >= size()) throw std::out_of_range("ReplayBuffer::gather: index out of range");
    const auto kk = static_cast<std::size_t>(k);
    std::copy_n(observations.begin() + static_cast<std::ptrdiff_t>(i * od), od, obs + kk * od);
    std::copy_n(next_observations.begin() + static_cast<std::ptrdiff_t>(i * od), od, next_obs + kk * od);
    std::copy_n(actions.begin() + static_cast<std::ptrdiff_t>(i * ad), ad, action + kk * ad);
    reward[k] = rewards[i];
    done[k] = dones[i];
  }
}

}  // namespace brisa::agents
