#include "agents/common/teacher_rollout.h"

#include <algorithm>
#include <stdexcept>

#include "agents/pid/pid_policy.h"
#include "rl/registry.h"

namespace brisa::agents {

std::unique_ptr<Policy> make_teacher(const std::string& name, const std::string& env_id,
                                     const std::string& overrides, int num_envs) {
  if (name != "pid") throw std::invalid_argument("warm_start.teacher: unknown teacher '" + name + "' (pid)");
  if (is_classic_env(env_id))
    throw std::invalid_argument("warm_start.teacher pid sails waypoint tasks, not " + env_id);
  return std::make_unique<PidPolicy>(*rl::load_task_spec(env_id, overrides), PidParams{}, num_envs);
}

TeacherRollout::TeacherRollout(TrainVecEnv& env, Policy& teacher, double action_noise, std::uint64_t seed,
                               double gamma, std::function<void(const EpisodeEnd&)> sink)
    : env_(env),
      teacher_(teacher),
      noise_(action_noise),
      gamma_(gamma),
      rng_(seed),
      sink_(std::move(sink)),
      od_(env.obs_dim()),
      ad_(env.action_space().dim()),
      open_(static_cast<std::size_t>(env.num_envs())) {
  if (env.action_space().discrete) throw std::invalid_argument("warm start: continuous action spaces only");
  const auto n = static_cast<std::size_t>(env.num_envs());
  label_.resize(n * static_cast<std::size_t>(ad_));
  act_.resize(label_.size());
  rew_.resize(n);
  final_obs_.resize(n * static_cast<std::size_t>(od_));
  term_.resize(n);
  trunc_.resize(n);
  for (int i = 0; i < env.num_envs(); ++i) teacher_.begin_episode(i);
}

void TeacherRollout::collect(long steps, float* obs, std::uint8_t* starts, const ActFn& driver) {
  const int n = env_.num_envs();
  const ActionSpace& space = env_.action_space();
  for (long done = 0; done < std::max(steps, 1L); done += n) {
    teacher_.act(obs, n, label_.data());
    if (driver) driver(obs, n, act_.data());
    else act_ = label_;
    for (std::size_t k = 0; k < act_.size(); ++k) {
      const std::size_t j = k % static_cast<std::size_t>(ad_);
      const double a = act_[k] + (noise_ > 0.0 ? noise_ * rng_.normal() : 0.0);
      act_[k] = static_cast<float>(std::clamp(a, static_cast<double>(space.low[j]), static_cast<double>(space.high[j])));
    }
    for (int i = 0; i < n; ++i) open_[static_cast<std::size_t>(i)].push_back(rows() + i);
    obs_.insert(obs_.end(), obs, obs + static_cast<std::ptrdiff_t>(n) * od_);
    labels_.insert(labels_.end(), label_.begin(), label_.end());
    env_.step(act_.data(), obs, rew_.data(), term_.data(), trunc_.data(), final_obs_.data());
    rewards_.insert(rewards_.end(), rew_.begin(), rew_.end());
    steps_ += n;
    for (int i = 0; i < n; ++i) starts[i] = term_[static_cast<std::size_t>(i)] || trunc_[static_cast<std::size_t>(i)];
    for (const EpisodeEnd& e : env_.ended()) {
      ++episodes_;
      successes_ += e.success;
      end_episode(e.env);
      teacher_.begin_episode(e.env);
      if (sink_) sink_(e);
    }
  }
}

void TeacherRollout::end_episode(int env) {
  std::vector<int>& rows = open_[static_cast<std::size_t>(env)];
  returns_.resize(rewards_.size(), 0.0f);
  double g = 0.0;
  for (auto r = rows.rbegin(); r != rows.rend(); ++r) {
    g = rewards_[static_cast<std::size_t>(*r)] + gamma_ * g;
    returns_[static_cast<std::size_t>(*r)] = static_cast<float>(g);
  }
  rows.clear();
}

void TeacherRollout::close_open_episodes() {
  for (int i = 0; i < env_.num_envs(); ++i) end_episode(i);
}

}  // namespace brisa::agents
