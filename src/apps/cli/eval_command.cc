// brisa eval --env ID --policy PATH|pid [--episodes N] [--seed S] [--json]
// [--threads K] [--overrides YAML] [--episodes-csv FILE]: runs a policy for
// N episodes of a task (episode j reset with seed S + j; the task file's keys
// changed by the overrides) and reports success, return, length, propeller
// usage and success by wind sector, and optionally each episode as a CSV row
// (src/agents/eval, docs/agents.md, docs/cli.md).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "agents/eval/evaluate.h"
#include "agents/pid/pid_policy.h"
#include "agents/policy_file.h"
#include "apps/cli/cli_common.h"
#include "apps/cli/output_dir.h"
#include "core/units.h"
#include "rl/registry.h"
#include "sim/io/number_text.h"

namespace brisa::cli {

namespace {

struct EvalCommandOptions {
  std::string env, policy, seed_text = "1000000", overrides, episodes_csv;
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

// One row per episode, in episode order (angles in degrees, compass).
std::string episodes_csv_text(const agents::EvalResult& r) {
  std::string out =
      "episode,seed,success,out_of_range,diverged,return,length,propeller_steps,final_distance_m,"
      "wind_speed_mps,wind_from_deg,heading0_deg,wind_off_waypoint_deg,sector\n";
  char row[320];
  for (std::size_t j = 0; j < r.per_episode.size(); ++j) {
    const agents::EpisodeResult& e = r.per_episode[j];
    std::snprintf(row, sizeof row, "%zu,%llu,%d,%d,%d,%.6f,%d,%d,%.3f,%.4f,%.2f,%.2f,%.2f,%s\n", j,
                  static_cast<unsigned long long>(e.seed), e.success, e.out_of_range, e.diverged, e.episode_return,
                  e.length, e.propeller_steps, e.final_distance_m, e.wind_speed_mps, compass_deg(e.wind_from_rad),
                  compass_deg(e.heading0_rad), rad2deg(e.wind_off_waypoint_rad), agents::sector_name(e.sector));
    out += row;
  }
  return out;
}

int run_eval(const EvalCommandOptions& o) {
  std::uint64_t seed = 0;
  parse_uint64(o.seed_text, seed);  // validated by the option's check
  if (seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(o.episodes - 1)) {
    print_error("--seed " + o.seed_text + ": the episodes' seeds S + j run past 18446744073709551615 (they would wrap to 0)");
    return kUsage;
  }
  const auto task = rl::load_task_spec(o.env, o.overrides);  // InputError: exit 3
  const std::filesystem::path csv_path(o.episodes_csv);
  if (!o.episodes_csv.empty() && !csv_path.parent_path().empty() &&
      !std::filesystem::is_directory(csv_path.parent_path())) {  // fail before a long evaluation
    print_error("--episodes-csv " + o.episodes_csv + ": cannot write: no directory " + csv_path.parent_path().string());
    return kRuntimeFailure;
  }
  if (!o.episodes_csv.empty() && std::filesystem::is_directory(csv_path)) {
    print_error("--episodes-csv " + o.episodes_csv + ": cannot write: it is a directory");
    return kRuntimeFailure;
  }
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
  if (!o.episodes_csv.empty()) {  // complete or absent: written next to it, then renamed
    const std::filesystem::path part = csv_path.string() + ".part";
    try {
      write_text_file(part, episodes_csv_text(r));
      std::filesystem::rename(part, csv_path);
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(part, ec);
      throw;  // exit 1, naming the file
    }
  }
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
      ->check(seed_in_range())
      ->type_name("S");
  sub->add_flag("--json", o->json, "Print one JSON object instead of the table");
  sub->add_option("--threads", o->threads, "Threads (default: one per core); results do not depend on it")
      ->check(CLI::Range(1, 1024))
      ->type_name("K");
  sub->add_option("--overrides", o->overrides, "Task-file keys to change (YAML/JSON map), e.g. '{physics_dt_s: 0.02}'")
      ->type_name("YAML");
  sub->add_option("--episodes-csv", o->episodes_csv, "Also write one CSV row per episode to FILE")->type_name("FILE");
  return [o] { return run_eval(*o); };
}

}  // namespace brisa::cli
