// brisa eval --env ID --policy PATH|pid [--episodes N] [--seed S] [--json]
// [--threads K] [--overrides YAML]: runs a policy for N episodes of a task
// (episode j reset with seed S + j; the task file's keys changed by the
// overrides) and reports success, return, length, propeller usage and
// success by wind sector (src/agents/eval, docs/agents.md, docs/cli.md).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "agents/eval/evaluate.h"
#include "agents/pid/pid_policy.h"
#include "agents/policy_file.h"
#include "apps/cli/cli_common.h"
#include "rl/registry.h"
#include "sim/io/number_text.h"

namespace brisa::cli {

namespace {

struct EvalCommandOptions {
  std::string env, policy, seed_text = "1000000", overrides;
  int episodes = 200;
  int threads = 0;
  bool json = false;
};

void print_table(const agents::EvalResult& r, double period_s, const std::string& overrides) {
  std::printf("brisa eval: %s, policy %s, %d episodes from seed %llu (%d thread%s, %.1f s)\n", r.env.c_str(),
              r.policy.c_str(), r.episodes, static_cast<unsigned long long>(r.seed), r.num_threads,
              r.num_threads == 1 ? "" : "s", r.wall_s);
  if (!overrides.empty()) std::printf("  task overrides   %s\n", overrides.c_str());
  std::printf("  success rate     %.3f\n", r.success_rate);
  std::printf("  mean return      %.3f\n", r.mean_return);
  std::printf("  mean length      %.1f steps (%.0f s)\n", r.mean_length, r.mean_length * period_s);
  std::printf("  median length    %.1f steps\n", r.median_length);
  std::printf("  propeller usage  %.3f of the steps (|level| > 0)\n", r.propeller_usage);
  std::printf("  %-9s %-22s %8s %8s\n", "sector", "wind from, off the wpt", "episodes", "success");
  const char* ranges[agents::kWindSectors] = {"[0, 45) deg", "[45, 80) deg", "[80, 110) deg", "[110, 150) deg",
                                              "[150, 180] deg"};
  for (int s = 0; s < agents::kWindSectors; ++s) {
    const agents::SectorStats& st = r.sectors[static_cast<std::size_t>(s)];
    std::printf("  %-9s %-22s %8d ", agents::sector_name(static_cast<agents::WindSector>(s)), ranges[s], st.episodes);
    if (st.episodes > 0)
      std::printf("%8.3f\n", st.success_rate());
    else
      std::printf("%8s\n", "-");
  }
}

void print_json(const agents::EvalResult& r, const std::string& overrides) {
  nlohmann::ordered_json j;
  j["env"] = r.env;
  if (!overrides.empty()) j["overrides"] = overrides;
  j["policy"] = r.policy;
  j["episodes"] = r.episodes;
  j["seed"] = r.seed;
  j["success_rate"] = r.success_rate;
  j["mean_return"] = r.mean_return;
  j["mean_length"] = r.mean_length;
  j["median_length"] = r.median_length;
  j["propeller_usage"] = r.propeller_usage;
  nlohmann::ordered_json rate, count;
  for (int s = 0; s < agents::kWindSectors; ++s) {
    const agents::SectorStats& st = r.sectors[static_cast<std::size_t>(s)];
    const char* name = agents::sector_name(static_cast<agents::WindSector>(s));
    rate[name] = st.episodes > 0 ? nlohmann::ordered_json(st.success_rate()) : nlohmann::ordered_json(nullptr);
    count[name] = st.episodes;
  }
  j["success_by_sector"] = rate;
  j["episodes_by_sector"] = count;
  j["threads"] = r.num_threads;
  j["wall_s"] = r.wall_s;
  j["brisa_version"] = BRISA_VERSION;
  std::printf("%s\n", j.dump().c_str());
}

int run_eval(const EvalCommandOptions& o) {
  std::uint64_t seed = 0;
  parse_uint64(o.seed_text, seed);  // validated by the option's check
  const auto task = rl::load_task_spec(o.env, o.overrides);  // InputError: exit 3
  std::unique_ptr<agents::Policy> policy;
  if (o.policy == "pid") {
    try {
      policy = std::make_unique<agents::PidPolicy>(*task);
    } catch (const std::invalid_argument& e) {
      print_error(e.what());
      return kUsage;
    }
  } else {
    if (!std::filesystem::is_regular_file(o.policy)) {
      print_error("--policy " + o.policy + ": file not found (a policy file, or 'pid')");
      return kBadInput;
    }
    policy = agents::load_policy_file(o.policy, *task);
  }
  const agents::EvalResult r = agents::evaluate(task, *policy, agents::EvalOptions{o.episodes, seed, o.threads, 0});
  if (o.json)
    print_json(r, o.overrides);
  else
    print_table(r, task->control_period_s, o.overrides);
  return kOk;
}

}  // namespace

Action add_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalCommandOptions>();
  CLI::App* sub = app.add_subcommand("eval", "Evaluate a policy (the PID or a policy file) on an RL task");
  sub->add_option("--env", o->env, "Task id (data/tasks/ID.yaml), e.g. Eboat62-v0")->required()->type_name("ID");
  sub->add_option("--policy", o->policy, "'pid' (the sailing PID) or a policy file")->required()->type_name("PATH|pid");
  sub->add_option("--episodes", o->episodes, "Episodes (default 200)")
      ->check(CLI::Range(1, 100000000))
      ->type_name("N");
  sub->add_option("--seed", o->seed_text, "Episode j is reset with seed S + j (default 1000000)")
      ->check(CLI::Validator(
          [](std::string& v) {
            std::uint64_t x = 0;
            return parse_uint64(v, x) == NumberText::ok ? "" : "must be an integer in 0 .. 18446744073709551615";
          },
          ""))
      ->type_name("S");
  sub->add_flag("--json", o->json, "Print one JSON object instead of the table");
  sub->add_option("--threads", o->threads, "Threads (default: one per core); results do not depend on it")
      ->check(CLI::Range(1, 1024))
      ->type_name("K");
  sub->add_option("--overrides", o->overrides, "Task-file keys to change (YAML/JSON map), e.g. '{physics_dt_s: 0.02}'")
      ->type_name("YAML");
  return [o] { return run_eval(*o); };
}

}  // namespace brisa::cli
