// brisa train --env ID --algo ppo|sac [--steps N] [--seed S] [--num-envs K]
// [--config FILE|PRESET] [--out DIR] [--resume DIR]: trains PPO or SAC
// (src/agents) and writes DIR/{monitor.csv, progress.csv, checkpoint.pt,
// policy.pt, run.json, train.json, learning_curve.png} (docs/agents.md).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "agents/common/train_env.h"
#include "agents/io/agent_yaml.h"
#include "agents/train.h"
#include "apps/cli/cli_common.h"
#include "apps/cli/machine_info.h"
#include "apps/cli/output_dir.h"
#include "core/error.h"
#include "rl/registry.h"

namespace brisa::cli {

namespace {

using Json = nlohmann::ordered_json;

struct TrainArgs {
  std::string env, algo, config, out, resume, overrides;
  long steps = 500000;
  std::uint64_t seed = 0;
  int num_envs = 0, threads = 0;
  bool quiet = false;
  std::string command;  ///< as typed, for the records
};

constexpr long kMaxTrainSteps = 1000000000000L;  // --steps, also from run.json
constexpr long kMaxTrainEnvs = 4096;              // --num-envs

// Fills what --resume DIR did not repeat from DIR/run.json.
void merge_run_file(TrainArgs& a, const CLI::App& cmd) {
  const std::string path = a.resume + "/run.json";
  std::ifstream f(path);
  if (!f) throw InputError({{path, 0, "", "", "missing: --resume needs a directory written by brisa train"}});
  const Json r = Json::parse(f, nullptr, false);
  if (r.is_discarded()) throw InputError({{path, 0, "", "", "not valid JSON"}});
  if (!r.is_object()) throw InputError({{path, 0, "", "", "must be a JSON object (as brisa train writes it)"}});
  std::vector<Diagnostic> problems;
  // a value of the option's type and range, as the option itself would take it
  auto take = [&](const char* opt, const char* key, auto& field, std::int64_t min = 1, std::int64_t max = 0) {
    using T = std::decay_t<decltype(field)>;
    if (cmd.count(opt) != 0 || !r.contains(key)) return;
    const Json& v = r[key];
    if constexpr (std::is_same_v<T, std::string>) {
      if (v.is_string()) return void(field = v.get<std::string>());
      problems.push_back({path, 0, key, v.dump(), "must be a string"});
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      if (v.is_number_unsigned()) return void(field = v.get<T>());
      problems.push_back({path, 0, key, v.dump(), "must be an integer in 0 .. 18446744073709551615"});
    } else {
      if (v.is_number_integer() && v.get<std::int64_t>() >= min && v.get<std::int64_t>() <= max)
        return void(field = v.get<T>());
      problems.push_back(
          {path, 0, key, v.dump(), "must be an integer in " + std::to_string(min) + " .. " + std::to_string(max)});
    }
  };
  take("--env", "env", a.env);
  take("--algo", "algo", a.algo);
  take("--config", "config", a.config);
  take("--steps", "steps", a.steps, 1, kMaxTrainSteps);
  take("--seed", "seed", a.seed);
  take("--num-envs", "num_envs", a.num_envs, 0, kMaxTrainEnvs);  // 0: the config's
  take("--overrides", "overrides", a.overrides);
  if (!problems.empty()) throw InputError(problems);
}

// Appends this invocation to run.json's "resumes" (its command and --steps);
// the first run's keys stay as they were.
void record_resume(const std::string& path, const TrainArgs& a) {
  std::ifstream f(path);
  Json r = Json::parse(f, nullptr, false);  // merge_run_file() has read it
  if (!r.is_object()) r = Json::object();
  if (!r.contains("resumes") || !r["resumes"].is_array()) r["resumes"] = Json::array();
  r["resumes"].push_back({{"command", a.command}, {"steps", a.steps}});
  write_text_file(path, r.dump(2) + "\n");
}

std::string plot_learning_curve(const std::string& dir) {
  const std::string cmd = python_module_command("brisa.learning_curve '" + dir + "'");
  if (cmd.empty()) return "the Python module was not built";
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? "" : "python3 -m brisa.learning_curve failed (exit " + std::to_string(rc) + ")";
}

// The warm_start record of DIR/train.json (null when there is none).
Json recorded_warm_start(const std::string& dir) {
  std::ifstream f(dir + "/train.json");
  const Json t = f ? Json::parse(f, nullptr, false) : Json();
  return t.is_object() && t.contains("warm_start") ? t["warm_start"] : Json();
}

// Why the preset's warm start cannot run as asked, as "file:line: key =
// value: rule"; "" when it can (or there is none).
std::string warm_start_problem(const agents::AgentConfig& c, const TrainArgs& a) {
  const agents::WarmStartConfig& w = c.warm_start;
  const auto at = [&](const std::string& key, const std::string& value, const std::string& rule) {
    return Diagnostic{c.file, w.line, key, value, rule}.to_string();
  };
  if (!w.enabled()) return "";
  if (a.algo != "ppo") return at("warm_start", w.teacher, "only PPO has a warm start, not --algo " + a.algo);
  if (agents::is_classic_env(a.env)) return at("warm_start.teacher", w.teacher, "sails waypoint tasks, not " + a.env);
  if (a.resume.empty() && w.steps > a.steps)
    return at("warm_start.steps", std::to_string(w.steps), "more than --steps " + std::to_string(a.steps) + ", which count them");
  return "";
}

int run_train(TrainArgs a, const CLI::App& cmd) {
  if (!a.resume.empty()) {
    merge_run_file(a, cmd);
    a.out = a.resume;
  }
  if (a.env.empty()) {
    print_error("--env is required");
    return kUsage;
  }
  agents::AgentConfig config;
  if (!a.config.empty()) config = agents::load_agent_config(a.config);
  if (a.algo.empty()) a.algo = config.algo;
  if (a.algo.empty()) {
    print_error("--algo is required (ppo or sac) when the config does not name one");
    return kUsage;
  }
  if (!config.algo.empty() && config.algo != a.algo) {
    print_error("--algo " + a.algo + " but " + config.file + " is a " + config.algo + " config");
    return kUsage;
  }
  if (const std::string problem = warm_start_problem(config, a); !problem.empty()) {
    print_error(problem);
    return kUsage;
  }
  if (a.out.empty()) a.out = "out/train/" + a.env + "_" + a.algo;
  const std::string out = output_dir_path(a.out).string();
  // a fresh run replaces an earlier run's files, and only those
  const std::string problem = a.resume.empty() ? output_dir_problem(out, kTrainOutputFiles, "brisa train")
                                               : not_a_directory_problem(out);
  if (!problem.empty()) {
    print_error(problem);
    return kUsage;
  }
  if (!agents::is_classic_env(a.env)) rl::load_task_spec(a.env, a.overrides);  // a bad id or override: exit 3, nothing written

  agents::TrainOptions o;
  o.env_id = a.env;
  o.algo = a.algo;
  o.total_steps = a.steps;
  o.seed = a.seed;
  o.num_envs = a.num_envs;
  o.threads = a.threads;
  o.overrides = a.overrides;
  o.out_dir = out;
  o.resume = !a.resume.empty();
  o.quiet = a.quiet;
  o.before_writing = [&] {  // nothing is touched until the envs and the algorithm stand
    if (o.resume) return;
    remove_files(out, kTrainOutputFiles);  // no stale checkpoint or policy survives
    std::filesystem::create_directories(out);
    Json run = {{"env", a.env}, {"algo", a.algo}, {"config", a.config}, {"steps", a.steps}, {"seed", a.seed},
                {"num_envs", a.num_envs}, {"overrides", a.overrides}, {"command", a.command}};
    write_text_file(out + "/run.json", run.dump(2) + "\n");
  };
  std::fprintf(stderr, "train: %s on %s, %ld steps, seed %llu -> %s\n", a.algo.c_str(), a.env.c_str(), a.steps,
               static_cast<unsigned long long>(a.seed), out.c_str());
  const agents::TrainResult r = agents::train(o, config);
  if (o.resume) record_resume(out + "/run.json", a);  // once it has run

  const MachineInfo m = machine_info();
  Json j = {{"command", a.command}, {"env", a.env}, {"algo", a.algo}, {"config", a.config}, {"seed", a.seed},
            {"steps", r.timesteps}, {"wall_s", r.wall_s}, {"resumed", o.resume}, {"num_envs", r.num_envs},
            {"threads", r.threads}, {"machine", {{"cpu", m.cpu}, {"cores", m.cores}}}, {"brisa", BRISA_VERSION},
            {"train_episodes", r.episodes}, {"train_mean_return_last100", r.mean_return},
            {"train_mean_length_last100", r.mean_length}, {"train_success_rate_last100", r.success_rate}};
  Json warm = o.resume ? recorded_warm_start(out) : Json();  // --resume does not repeat it
  if (r.warm_start.teacher_steps > 0) {
    const agents::WarmStartResult& w = r.warm_start;
    warm = {{"teacher", config.warm_start.teacher}, {"teacher_steps", w.teacher_steps}, {"ppo_steps", 0},
            {"wall_s", w.wall_s}, {"episodes", w.episodes}, {"successes", w.successes}, {"actor_mse", w.actor_mse},
            {"critic_mse", w.critic_mse}};
  }
  if (warm.is_object()) {
    warm["ppo_steps"] = r.timesteps - warm.value("teacher_steps", 0L);
    j["warm_start"] = warm;
  }
  write_text_file(out + "/train.json", j.dump(2) + "\n");
  const std::string plot = plot_learning_curve(out);
  if (!plot.empty()) print_warning("no learning_curve.png: " + plot);
  std::printf("trained %s on %s: %ld steps, %ld of them in %.1f s (%.0f steps/s); last 100 episodes: return %.3f, "
              "success %.1f %%\n",
              a.algo.c_str(), a.env.c_str(), r.timesteps, r.steps_this_run, r.wall_s,
              static_cast<double>(r.steps_this_run) / std::max(r.wall_s, 1e-9), r.mean_return, 100.0 * r.success_rate);
  std::printf("policy: %s/policy.pt\n", out.c_str());
  return kOk;
}

}  // namespace

Action add_train_command(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a PPO or SAC policy on a task (or CartPole-v1 / Pendulum-v1)");
  cmd->add_option("--env", a->env, "Task id (data/tasks) or CartPole-v1 / Pendulum-v1");
  cmd->add_option("--algo", a->algo, "ppo or sac")->check(CLI::IsMember({"ppo", "sac"}));
  cmd->add_option("--steps", a->steps, "Env steps to train for (total, also when resuming)")
      ->check(CLI::Range(1L, kMaxTrainSteps));
  cmd->add_option("--seed", a->seed, "Seed of the envs, the weights and the sampling (0 .. 2^64-1)")
      ->check(seed_in_range())
      ->type_name("N");
  cmd->add_option("--num-envs", a->num_envs, "Parallel envs (default: the config's, else 1)")
      ->check(CLI::Range(1, static_cast<int>(kMaxTrainEnvs)));
  cmd->add_option("--threads", a->threads, "Env threads (default: min(num envs, cores))")->check(CLI::Range(1, 1024));
  cmd->add_option("--config", a->config, "Agent preset: a file or a name in data/agents (e.g. ppo_paper)");
  cmd->add_option("--overrides", a->overrides, "Task-file overrides (YAML/JSON map)");
  cmd->add_option("--out", a->out, "Output directory (default out/train/ENV_ALGO)");
  cmd->add_option("--resume", a->resume, "Continue the run in DIR from its checkpoint.pt");
  cmd->add_flag("--quiet", a->quiet, "No progress output");
  return [a, cmd] {
    a->command = command_line();
    return run_train(*a, *cmd);
  };
}

}  // namespace brisa::cli
