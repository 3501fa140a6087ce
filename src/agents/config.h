// Trainer settings: Stable-Baselines3's defaults unless a preset
// (data/agents/*.yaml, docs/agents.md) says otherwise. Plain structs with
// one visit() each, read by agents/io/agent_yaml.cc.
#pragma once

#include <string>
#include <vector>

#include "sim/model/params.h"

namespace brisa::agents {

/// Actor and critic networks (SB3 MlpPolicy's net_arch + activation_fn).
struct NetConfig {
  std::vector<double> pi;        ///< actor hidden layers (empty: the algorithm's default)
  std::vector<double> critic;    ///< value / Q hidden layers (empty: the algorithm's default)
  std::string activation;        ///< "tanh" | "relu" ("": the algorithm's default)
};
template <class V> void visit(V& v, NetConfig& p) {
  v("pi", p.pi, Rule::integer_range(1, 4096));
  v("critic", p.critic, Rule::integer_range(1, 4096));
  v("activation", p.activation);
}

/// PPO (Schulman et al. 2017; SB3 PPO defaults).
struct PpoConfig {
  double learning_rate = 3e-4;
  bool linear_schedule = false;  ///< lr and clip range decay linearly to 0 (SB3 zoo "lin_")
  int n_steps = 2048;            ///< per env and rollout
  int batch_size = 64;
  int n_epochs = 10;
  double gamma = 0.99, gae_lambda = 0.95;
  double clip_range = 0.2;
  double ent_coef = 0.0, vf_coef = 0.5;
  double max_grad_norm = 0.5;
  bool normalize_advantage = true;
  double log_std_init = 0.0;
};
template <class V> void visit(V& v, PpoConfig& p) {
  v("learning_rate", p.learning_rate, Rule::positive());
  v("linear_schedule", p.linear_schedule);
  v("n_steps", p.n_steps, Rule::range(1, 1e7));
  v("batch_size", p.batch_size, Rule::range(1, 1e7));
  v("n_epochs", p.n_epochs, Rule::range(1, 1000));
  v("gamma", p.gamma, Rule::range(0, 1));
  v("gae_lambda", p.gae_lambda, Rule::range(0, 1));
  v("clip_range", p.clip_range, Rule::positive());
  v("ent_coef", p.ent_coef, Rule::nonnegative());
  v("vf_coef", p.vf_coef, Rule::nonnegative());
  v("max_grad_norm", p.max_grad_norm, Rule::positive());
  v("normalize_advantage", p.normalize_advantage);
  v("log_std_init", p.log_std_init);
}

/// SAC (Haarnoja et al. 2018; SB3 SAC defaults).
struct SacConfig {
  double learning_rate = 3e-4;
  int buffer_size = 1000000;
  int learning_starts = 100;  ///< uniform random actions before this many steps
  int batch_size = 256;
  double tau = 0.005, gamma = 0.99;
  int train_freq = 1;         ///< vector steps between updates
  int gradient_steps = 1;
  double ent_coef = 0.0;      ///< > 0: fixed; 0: learned ("auto", starting at ent_coef_init)
  double ent_coef_init = 1.0;
  int target_update_interval = 1;
};
template <class V> void visit(V& v, SacConfig& p) {
  v("learning_rate", p.learning_rate, Rule::positive());
  v("buffer_size", p.buffer_size, Rule::range(1, 1e8));
  v("learning_starts", p.learning_starts, Rule::nonnegative());
  v("batch_size", p.batch_size, Rule::range(1, 1e6));
  v("tau", p.tau, Rule::range(0, 1));
  v("gamma", p.gamma, Rule::range(0, 1));
  v("train_freq", p.train_freq, Rule::range(1, 1e6));
  v("gradient_steps", p.gradient_steps, Rule::range(1, 1e6));
  v("ent_coef", p.ent_coef, Rule::nonnegative());
  v("ent_coef_init", p.ent_coef_init, Rule::positive());
  v("target_update_interval", p.target_update_interval, Rule::range(1, 1e6));
}

/// Behaviour-cloning warm start of PPO (docs/training.md): `steps` env steps
/// labelled by a teacher, in `rounds` DAgger rounds (round 0 sails the
/// teacher, later rounds the student; the teacher labels every state), with
/// Gaussian noise of std `action_noise` on the executed action. After each
/// round the actor's mean is fitted to the teacher's actions (MSE, `epochs`
/// passes over all the data so far); after the last the critic is fitted to
/// the discounted returns that followed each state. The steps count in the
/// run's step budget.
struct WarmStartConfig {
  std::string teacher;         ///< "" (none) | "pid": the sailing PID (waypoint tasks)
  int steps = 0;
  int rounds = 1;
  double action_noise = 0.0;   ///< std, in the action space's units
  int epochs = 10;
  int batch_size = 256;
  double learning_rate = 1e-3;  ///< Adam, for both fits
  int line = 0;                 ///< of the block in AgentConfig::file (0: none), for errors
  bool enabled() const { return !teacher.empty(); }
};
template <class V> void visit(V& v, WarmStartConfig& p) {
  v("teacher", p.teacher);
  v("steps", p.steps, Rule::range(1, 1e9));
  v("rounds", p.rounds, Rule::range(1, 100));
  v("action_noise", p.action_noise, Rule::nonnegative());
  v("epochs", p.epochs, Rule::range(1, 10000));
  v("batch_size", p.batch_size, Rule::range(1, 1e7));
  v("learning_rate", p.learning_rate, Rule::positive());
}

struct AgentConfig {
  std::string file;  ///< the preset it came from ("" = defaults)
  std::string description;
  std::string algo;  ///< "ppo" | "sac" ("" = from the command line)
  int num_envs = 1;
  bool normalize_observations = false;
  int checkpoint_every = 0;  ///< env steps between checkpoints (0: 10% of the run)
  NetConfig net;
  PpoConfig ppo;
  SacConfig sac;
  WarmStartConfig warm_start;
};
template <class V> void visit(V& v, AgentConfig& p) {
  v("algo", p.algo);
  v("num_envs", p.num_envs, Rule::range(1, 4096));
  v("normalize_observations", p.normalize_observations);
  v("checkpoint_every", p.checkpoint_every, Rule::nonnegative());
  v("net", p.net);
  v("ppo", p.ppo);
  v("sac", p.sac);
  v("warm_start", p.warm_start);
}

}  // namespace brisa::agents
