#include "agents/train.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "agents/algorithm.h"
#include "agents/common/logger.h"
#include "agents/common/train_env.h"

namespace brisa::agents {

TrainResult train(const TrainOptions& o, const AgentConfig& config) {
  if (o.algo != "ppo" && o.algo != "sac") throw std::invalid_argument("algo must be ppo or sac, not '" + o.algo + "'");
  const int num_envs = o.num_envs > 0 ? o.num_envs : config.num_envs;
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = o.threads > 0 ? o.threads : std::min(num_envs, hw);
  TrainVecEnv env(train_env_factory(o.env_id, o.overrides), num_envs, threads);
  const std::string checkpoint = o.out_dir + "/checkpoint.pt";

  // The envs, the algorithm and the checkpoint first: an error there leaves
  // the run directory as it was.
  std::unique_ptr<TrainLogger> log;
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const auto run_wall = [&] { return log->wall_offset_s() + elapsed(); };  // the run's, over its resumes
  EpisodeSink sink = [&](const EpisodeEnd& e) {
    if (log) log->episode(e, run_wall());
  };
  auto algo = o.algo == "ppo" ? make_ppo(config, env, o.seed, sink) : make_sac(config, env, o.seed, sink);
  if (o.resume) {
    if (!std::filesystem::exists(checkpoint)) throw std::runtime_error("nothing to resume: no " + checkpoint);
    algo->load_checkpoint(checkpoint);
    if (algo->timesteps() >= o.total_steps)
      throw std::runtime_error("nothing to train: the run in " + o.out_dir + " is at step " +
                               std::to_string(algo->timesteps()) + " and --steps " + std::to_string(o.total_steps) +
                               " is the total; give a larger one");
  }
  if (o.before_writing) o.before_writing();
  std::filesystem::create_directories(o.out_dir);
  log = std::make_unique<TrainLogger>(o.out_dir, o.env_id, o.resume, o.quiet, algo->timesteps());
  const long start_steps = algo->timesteps();
  TrainResult r;
  if (config.warm_start.enabled() && !o.resume) {
    if (config.warm_start.steps > o.total_steps)
      throw std::invalid_argument("warm_start.steps " + std::to_string(config.warm_start.steps) + " > the run's " +
                                  std::to_string(o.total_steps) + " steps, which count them");
    const auto teacher = make_teacher(config.warm_start.teacher, o.env_id, o.overrides, num_envs);
    r.warm_start = algo->warm_start(*teacher, config.warm_start);
    const WarmStartResult& w = r.warm_start;
    if (!o.quiet)
      std::fprintf(stderr, "warm start: %ld %s-labelled steps, %d episodes (%d reached), actor MSE %.4g, critic MSE %.4g, %.1f s\n",
                   w.teacher_steps, config.warm_start.teacher.c_str(), w.episodes, w.successes, w.actor_mse,
                   w.critic_mse, w.wall_s);
  }
  const long every = config.checkpoint_every > 0 ? config.checkpoint_every : std::max(1L, o.total_steps / 10);
  long next_checkpoint = (algo->timesteps() / every + 1) * every;
  const auto save_checkpoint = [&] {  // the algorithm's state and the logs' (checkpoint.log)
    algo->save_checkpoint(checkpoint);
    log->save_state(o.out_dir + "/checkpoint.log", algo->timesteps(), run_wall());
  };
  while (algo->timesteps() < o.total_steps) {
    const Stats stats = algo->iterate(o.total_steps);
    const double wall = elapsed();
    log->progress(algo->timesteps(), o.total_steps, log->wall_offset_s() + wall,
                 static_cast<double>(algo->timesteps() - start_steps) / std::max(wall, 1e-9), stats);
    if (algo->timesteps() >= next_checkpoint && algo->timesteps() < o.total_steps) {
      save_checkpoint();
      next_checkpoint = (algo->timesteps() / every + 1) * every;
    }
  }
  log->finish();
  save_checkpoint();
  algo->export_policy(o.out_dir + "/policy.pt", o.env_id);

  r.timesteps = algo->timesteps();
  r.steps_this_run = algo->timesteps() - start_steps;
  r.wall_s = elapsed();
  r.episodes = log->window().episodes();
  r.mean_return = log->window().mean_return();
  r.mean_length = log->window().mean_length();
  r.success_rate = log->window().success_rate();
  r.num_envs = num_envs;
  r.threads = threads;
  return r;
}

}  // namespace brisa::agents
