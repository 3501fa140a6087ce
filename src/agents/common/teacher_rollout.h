// The data of PPO's behaviour-cloning warm start (docs/training.md): the
// envs are sailed by a teacher, or by the student (DAgger, Ross et al.
// 2011), with Gaussian noise on the executed action so that the student
// sees states off the teacher's path; every state is labelled with the
// teacher's action there and, once its episode has ended, the discounted
// return that followed it (the critic's target).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/common/train_env.h"
#include "agents/policy.h"
#include "core/rng.h"

namespace brisa::agents {

/// A teacher for `env_id`'s envs by name ("pid": the sailing PID, waypoint
/// tasks only), with a memory for each of `num_envs` envs. Throws
/// std::invalid_argument for an unknown name or an env it cannot drive.
std::unique_ptr<Policy> make_teacher(const std::string& name, const std::string& env_id,
                                     const std::string& overrides, int num_envs);

/// What a warm start did (train.json).
struct WarmStartResult {
  long teacher_steps = 0;      ///< env steps it took (part of the run's steps)
  int episodes = 0, successes = 0;  ///< episodes that ended during it
  double actor_mse = 0.0;      ///< mean squared error of the actor's mean to the teacher's actions, after the last fit
  double critic_mse = 0.0;     ///< of the critic to the returns
  double wall_s = 0.0;
};

/// A driver's actions for raw observations [n x obs_dim].
using ActFn = std::function<void(const float* obs, int n, float* actions)>;

class TeacherRollout {
 public:
  /// Starts a fresh memory of `teacher` for every env of `env` (whose
  /// episodes must be at their first step). Rewards are discounted by gamma.
  TeacherRollout(TrainVecEnv& env, Policy& teacher, double action_noise, std::uint64_t seed, double gamma,
                 std::function<void(const EpisodeEnd&)> sink);

  /// Steps the envs `steps` env steps (whole vector steps, at least one)
  /// from the raw observations `obs` [N x obs_dim] (updated in place);
  /// `starts` [N] is set where the new observation starts an episode. The
  /// executed action is the driver's (the teacher's when `driver` is empty)
  /// plus N(0, action_noise^2) per component, clipped to the box.
  void collect(long steps, float* obs, std::uint8_t* starts, const ActFn& driver = {});
  /// Gives the episodes still running their returns so far (the rest
  /// bootstrapped with 0); call after the last collect.
  void close_open_episodes();

  long steps() const { return steps_; }
  int rows() const { return static_cast<int>(rewards_.size()); }
  int episodes() const { return episodes_; }
  int successes() const { return successes_; }
  /// Row r: the raw observation, the teacher's action there, the discounted return from it.
  const std::vector<float>& observations() const { return obs_; }
  const std::vector<float>& teacher_actions() const { return labels_; }
  const std::vector<float>& returns() const { return returns_; }

 private:
  void end_episode(int env);

  TrainVecEnv& env_;
  Policy& teacher_;
  double noise_, gamma_;
  Rng rng_;
  std::function<void(const EpisodeEnd&)> sink_;
  int od_, ad_;
  long steps_ = 0;
  int episodes_ = 0, successes_ = 0;
  std::vector<float> obs_, labels_, rewards_, returns_;
  std::vector<std::vector<int>> open_;  ///< per env: rows of its running episode
  std::vector<float> label_, act_, rew_, final_obs_;
  std::vector<std::uint8_t> term_, trunc_;
};

}  // namespace brisa::agents
