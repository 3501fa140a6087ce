#include "agents/common/train_env.h"

#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>

#include "core/error.h"
#include "core/rng.h"
#include "rl/classic/cartpole.h"
#include "rl/classic/pendulum.h"
#include "rl/registry.h"
#include "rl/waypoint_env.h"
#include "sim/physics/batch_step.h"

namespace brisa::agents {

namespace {

class WaypointTrainEnv final : public TrainEnv {
 public:
  WaypointTrainEnv(std::shared_ptr<const rl::TaskSpec> t, std::shared_ptr<const BoatModel> m)
      : env_(std::move(t), std::move(m)) {}
  int obs_dim() const override { return static_cast<int>(env_.observation_space().dim()); }
  ActionSpace action_space() const override {
    return {false, 0, env_.action_space().low, env_.action_space().high};
  }
  void reset(std::uint64_t seed, float* obs) override {
    rl::EnvInfo info;
    env_.reset(seed, {}, obs, info);
  }
  EnvStepOut step(const float* action, float* obs) override {
    rl::StepResult r;
    env_.step(action, obs, r);
    return {static_cast<float>(r.reward), r.terminated, r.truncated, r.info.is_success};
  }
  rl::WaypointEnv* waypoint_env() override { return &env_; }

 private:
  rl::WaypointEnv env_;
};

class CartPoleTrainEnv final : public TrainEnv {
 public:
  int obs_dim() const override { return rl::CartPole::kObsDim; }
  ActionSpace action_space() const override { return {true, rl::CartPole::kActions, {}, {}}; }
  void reset(std::uint64_t seed, float* obs) override { env_.reset(seed, obs); }
  EnvStepOut step(const float* action, float* obs) override {
    EnvStepOut o;
    const int a = std::clamp(static_cast<int>(action[0]), 0, rl::CartPole::kActions - 1);
    env_.step(a, obs, o.reward, o.terminated, o.truncated);
    return o;
  }

 private:
  rl::CartPole env_;
};

class PendulumTrainEnv final : public TrainEnv {
 public:
  int obs_dim() const override { return rl::Pendulum::kObsDim; }
  ActionSpace action_space() const override {
    const float t = static_cast<float>(rl::Pendulum::kMaxTorque);
    return {false, 0, {-t}, {t}};
  }
  void reset(std::uint64_t seed, float* obs) override { env_.reset(seed, obs); }
  EnvStepOut step(const float* action, float* obs) override {
    EnvStepOut o;
    env_.step(action[0], obs, o.reward, o.terminated, o.truncated);
    return o;
  }

 private:
  rl::Pendulum env_;
};

}  // namespace

bool is_classic_env(const std::string& id) { return id == "CartPole-v1" || id == "Pendulum-v1"; }

TrainEnvFactory train_env_factory(const std::string& id, const std::string& overrides) {
  if (id == "CartPole-v1") return [] { return std::make_unique<CartPoleTrainEnv>(); };
  if (id == "Pendulum-v1") return [] { return std::make_unique<PendulumTrainEnv>(); };
  auto task = rl::load_task_spec(id, overrides);
  auto model = rl::task_boat(*task);
  return [task, model] { return std::make_unique<WaypointTrainEnv>(task, model); };
}

TrainVecEnv::TrainVecEnv(const TrainEnvFactory& make, int num_envs, int num_threads)
    : pool_(std::clamp(num_threads, 1, std::max(1, num_envs))) {
  if (num_envs < 1) throw std::invalid_argument("TrainVecEnv: num_envs must be >= 1");
  envs_.resize(static_cast<std::size_t>(num_envs));
  for (Slot& s : envs_) s.env = make();
  obs_dim_ = envs_.front().env->obs_dim();
  space_ = envs_.front().env->action_space();
  ended_flag_.assign(envs_.size(), 0);
  ended_slot_.resize(envs_.size());
}

void TrainVecEnv::start_episode(int i, float* obs) {
  Slot& s = envs_[static_cast<std::size_t>(i)];
  s.env->reset(derive_seed(seed_ + static_cast<std::uint64_t>(i), s.episode), obs);
  s.actions.clear();
  s.ret = 0.0;
  s.length = 0;
}

void TrainVecEnv::reset(std::uint64_t seed, float* obs) {
  seed_ = seed;
  for (int i = 0; i < num_envs(); ++i) {
    envs_[static_cast<std::size_t>(i)].episode = 0;
    start_episode(i, obs + static_cast<std::ptrdiff_t>(i) * obs_dim_);
  }
}

void TrainVecEnv::step(const float* actions, float* obs, float* rewards, std::uint8_t* terminated,
                       std::uint8_t* truncated, float* final_obs) {
  const int dim = space_.dim();
  pool_.parallel_for(num_envs(), [&](int begin, int end) {
    const auto finish = [&](int i, float* o, const EnvStepOut& r) {
      Slot& s = envs_[static_cast<std::size_t>(i)];
      s.ret += r.reward;
      ++s.length;
      rewards[i] = r.reward;
      terminated[i] = r.terminated;
      truncated[i] = r.truncated && !r.terminated;
      ended_flag_[static_cast<std::size_t>(i)] = r.terminated || r.truncated;
      if (!(r.terminated || r.truncated)) return;
      std::copy(o, o + obs_dim_, final_obs + static_cast<std::ptrdiff_t>(i) * obs_dim_);
      ended_slot_[static_cast<std::size_t>(i)] = {i, s.ret, s.length, r.success};
      ++s.episode;
      start_episode(i, o);
    };
    // waypoint envs step in groups whose physics is batched (the same bits
    // as one at a time: the grouping does not change a run)
    std::array<rl::WaypointEnv*, kBatchLanes> group;
    std::array<const float*, kBatchLanes> acts;
    std::array<float*, kBatchLanes> outs;
    std::array<int, kBatchLanes> index;
    std::array<rl::StepResult, kBatchLanes> results;
    std::size_t n = 0;
    const auto flush = [&] {
      rl::WaypointEnv::step_group(std::span<rl::WaypointEnv* const>(group.data(), n), acts.data(), outs.data(),
                                  results.data());
      for (std::size_t q = 0; q < n; ++q) {
        const rl::StepResult& r = results[q];
        finish(index[q], outs[q], {static_cast<float>(r.reward), r.terminated, r.truncated, r.info.is_success});
      }
      n = 0;
    };
    for (int i = begin; i < end; ++i) {
      Slot& s = envs_[static_cast<std::size_t>(i)];
      const float* a = actions + static_cast<std::ptrdiff_t>(i) * dim;
      float* o = obs + static_cast<std::ptrdiff_t>(i) * obs_dim_;
      s.actions.insert(s.actions.end(), a, a + dim);
      if (rl::WaypointEnv* w = s.env->waypoint_env()) {
        group[n] = w;
        acts[n] = a;
        outs[n] = o;
        index[n++] = i;
        if (n == group.size()) flush();
      } else {
        finish(i, o, s.env->step(a, o));
      }
    }
    if (n > 0) flush();
  });
  ended_.clear();
  for (int i = 0; i < num_envs(); ++i)
    if (ended_flag_[static_cast<std::size_t>(i)]) ended_.push_back(ended_slot_[static_cast<std::size_t>(i)]);
}

TrainVecEnv::Snapshot TrainVecEnv::snapshot() const {
  Snapshot s;
  s.seed = seed_;
  for (const Slot& e : envs_) {
    s.episode.push_back(e.episode);
    s.actions.push_back(e.actions);
  }
  return s;
}

void TrainVecEnv::restore(const Snapshot& snap, float* obs) {
  if (snap.episode.size() != envs_.size() || snap.actions.size() != envs_.size())
    throw std::invalid_argument("checkpoint has " + std::to_string(snap.episode.size()) + " envs, this run " +
                                std::to_string(envs_.size()));
  seed_ = snap.seed;
  const int dim = space_.dim();
  for (int i = 0; i < num_envs(); ++i) {
    Slot& s = envs_[static_cast<std::size_t>(i)];
    float* o = obs + static_cast<std::ptrdiff_t>(i) * obs_dim_;
    s.episode = snap.episode[static_cast<std::size_t>(i)];
    start_episode(i, o);
    const std::vector<float>& a = snap.actions[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k + static_cast<std::size_t>(dim) <= a.size(); k += static_cast<std::size_t>(dim)) {
      s.actions.insert(s.actions.end(), a.begin() + static_cast<std::ptrdiff_t>(k),
                       a.begin() + static_cast<std::ptrdiff_t>(k + static_cast<std::size_t>(dim)));
      s.ret += s.env->step(a.data() + k, o).reward;
      ++s.length;
    }
  }
}

}  // namespace brisa::agents
