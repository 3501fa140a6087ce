// brisa mission [SCENARIO] --controllers pid,ppo,sac[,policy:PATH[@TASK]...]
// [--out DIR] [--seed S] [--leg-budget-s T]: sails the scenario's waypoints
// with each controller (src/agents/mission) and writes DIR/mission.json,
// DIR/<controller>.csv, the figures, report.md and report.html
// (python3 -m brisa.mission_report DIR; docs/mission.md).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "agents/mission/mission.h"
#include "agents/pid/pid_policy.h"
#include "agents/policy_file.h"
#include "apps/cli/cli_common.h"
#include "apps/cli/output_dir.h"
#include "rl/registry.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/number_text.h"
#include "sim/io/scenario.h"
#include "sim/scenario_runner.h"

namespace brisa::cli {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kDefaultTask = "Eboat63-v0";  // sail + rudder + propeller: what the shipped policies drive

struct MissionArgs {
  std::string scenario, controllers = "pid,ppo,sac", out = "out/mission";
  std::string seed_text;  ///< empty: the scenario's seed
  double leg_budget_s = 0.0;  ///< 0: the scenario's waypoints.leg_budget_s, else 600
  bool no_plots = false;
};

struct Controller {
  std::string name, source;
  std::shared_ptr<const rl::TaskSpec> task;
  std::unique_ptr<agents::Policy> policy;
};

std::string data_path(const std::string& rel) { return (std::filesystem::path(brisa_data_dir()) / rel).string(); }

Controller make_controller(const std::string& spec) {
  Controller c;
  std::string path = spec, task_id = kDefaultTask;
  if (spec == "pid") {
    c.name = c.source = "pid";
    c.task = rl::load_task_spec(task_id);
    c.policy = std::make_unique<agents::PidPolicy>(*c.task);
    return c;
  }
  std::string shown;  // the shipped policies are named relative to the repository
  if (spec == "ppo" || spec == "sac") {
    c.name = spec;
    shown = "data/policies/eboat63_" + spec + ".pt";
    path = data_path("policies/eboat63_" + spec + ".pt");
  } else if (spec.rfind("policy:", 0) == 0) {
    path = spec.substr(7);
    if (const auto at = path.rfind('@'); at != std::string::npos) task_id = path.substr(at + 1), path = path.substr(0, at);
    c.name = std::filesystem::path(path).stem().string();
  } else {
    throw InputError({{"command line", 0, "--controllers", spec, "each must be pid, ppo, sac or policy:PATH[@TASK]"}});
  }
  if (!std::filesystem::is_regular_file(path))
    throw InputError({{"command line", 0, "--controllers", spec, "policy file not found: " + path}});
  c.source = shown.empty() ? path : shown;
  c.task = rl::load_task_spec(task_id);
  c.policy = agents::load_policy_file(path, *c.task);
  return c;
}

Json result_json(const Controller& c, const agents::MissionResult& r) {
  Json j = {{"source", c.source}, {"task", c.task->id}, {"waypoints", r.waypoints},
            {"waypoints_reached", r.waypoints_reached}, {"stop_reason", r.stop_reason},
            {"total_time_s", r.total_time_s}, {"leg_times_s", r.leg_times_s}, {"distance_m", r.distance_m},
            {"propeller_energy_j", r.propeller_energy_j}, {"propeller_on_s", r.propeller_on_s}};
  Json time = Json::object(), surge = Json::object();
  for (int i = 0; i < agents::kPointsOfSail; ++i) {
    const std::string n(agents::kPointOfSailNames[static_cast<std::size_t>(i)]);
    time[n] = r.time_s[static_cast<std::size_t>(i)];
    surge[n] = r.mean_surge_mps[static_cast<std::size_t>(i)];
  }
  j["time_by_point_of_sail_s"] = time;
  j["mean_surge_by_point_of_sail_mps"] = surge;
  j["series"] = c.name + ".csv";
  return j;
}

std::string series_csv(const agents::MissionResult& r) {
  std::ostringstream s;
  s << "t_s,north_m,east_m,heading_deg,surge_mps,rudder_deg,boom_deg,sheet_deg,propeller,twa_deg,awa_deg,aws_mps,"
       "distance_m,waypoint,point_of_sail\n";
  char buf[320];
  for (const auto& x : r.samples) {
    std::snprintf(buf, sizeof buf, "%.2f,%.4f,%.4f,%.3f,%.4f,%.3f,%.3f,%.3f,%d,%.3f,%.3f,%.4f,%.3f,%d,%s\n", x.t_s,
                  x.north_m, x.east_m, x.heading_deg, x.surge_mps, x.rudder_deg, x.boom_deg, x.sheet_deg, x.propeller,
                  x.twa_deg, x.awa_deg, x.aws_mps, x.distance_m, x.waypoint,
                  std::string(agents::kPointOfSailNames[static_cast<std::size_t>(x.point)]).c_str());
    s << buf;
  }
  return s.str();
}

int run_mission_command(const MissionArgs& a) {
  const std::string file = a.scenario.empty() ? data_path("scenarios/seven_waypoints.yaml") : a.scenario;
  Scenario sc = load_scenario(file);
  if (!a.seed_text.empty()) {
    std::uint64_t seed = 0;
    parse_uint64(a.seed_text, seed);  // validated by the option's check
    sc = with_seed(sc, seed);
  }
  const BoatModel model = load_boat(sc.boat_file);
  std::vector<Controller> controllers;
  std::stringstream list(a.controllers);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) controllers.push_back(make_controller(item));
  if (controllers.empty()) {
    print_error("--controllers lists none");
    return kUsage;
  }
  for (std::size_t i = 0; i < controllers.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (controllers[i].name == controllers[k].name) {  // each names its entry in mission.json and its CSV
        print_error("--controllers names '" + controllers[i].name + "' twice (policy files are named by their stem)");
        return kUsage;
      }

  std::vector<Diagnostic> problems;  // before anything is written
  for (const Controller& c : controllers)
    for (const Diagnostic& d : agents::mission_problems(sc, *c.task))
      if (std::find_if(problems.begin(), problems.end(), [&](const Diagnostic& x) {
            return x.key == d.key && x.rule == d.rule;  // once, though several controllers share a task
          }) == problems.end())
        problems.push_back(d);
  if (!problems.empty()) throw InputError(problems);

  const std::filesystem::path dir = output_dir_path(a.out);
  if (const std::string problem = not_a_directory_problem(dir); !problem.empty()) {
    print_error(problem);
    return kUsage;
  }
  std::filesystem::create_directories(dir);
  agents::MissionOptions opt;
  opt.leg_budget_s = a.leg_budget_s > 0 ? a.leg_budget_s : sc.waypoints.leg_budget_s > 0 ? sc.waypoints.leg_budget_s : 600.0;
  Json j = {{"scenario", record_path(sc.file)}, {"seed", sc.seed}, {"leg_budget_s", opt.leg_budget_s},
            {"waypoints_ne", sc.waypoints.points}, {"tolerance_m", sc.waypoints.tolerance_m},
            {"wind", {{"speed_mps", sc.wind.speed_mps}, {"from_deg", sc.wind.from_rad * 180.0 / 3.141592653589793}}},
            {"start_ne", {sc.start.north_m, sc.start.east_m}}};
  j["controllers"] = Json::object();
  for (Controller& c : controllers) {
    const agents::MissionResult r = agents::run_mission(sc, model, *c.task, *c.policy, opt);
    j["controllers"][c.name] = result_json(c, r);
    write_text_file(dir / (c.name + ".csv"), series_csv(r));
    std::printf("%-8s %d/%d waypoints in %7.1f s, %6.1f m sailed, propeller %6.0f J over %5.1f s (%s)\n",
                c.name.c_str(), r.waypoints_reached, r.waypoints, r.total_time_s, r.distance_m, r.propeller_energy_j,
                r.propeller_on_s, r.stop_reason.c_str());
  }
  write_text_file(dir / "mission.json", j.dump(2) + "\n");
  if (!a.no_plots) {
    const std::string cmd = python_module_command("brisa.mission_report '" + dir.string() + "'");
    if (cmd.empty() || std::system(cmd.c_str()) != 0) print_warning("no figures / report: python3 -m brisa.mission_report failed");
    else std::printf("report: %s\n", (dir / "report.html").string().c_str());
  }
  std::printf("mission: %s\n", (dir / "mission.json").string().c_str());
  return kOk;
}

}  // namespace

Action add_mission_command(CLI::App& app) {
  auto a = std::make_shared<MissionArgs>();
  CLI::App* cmd = app.add_subcommand("mission", "Sail a waypoint mission with PID / PPO / SAC and compare (paper §5.2.3)");
  cmd->add_option("scenario", a->scenario, "Scenario file (default data/scenarios/seven_waypoints.yaml)");
  cmd->add_option("--controllers", a->controllers, "Comma list: pid, ppo, sac, policy:PATH[@TASK] (default pid,ppo,sac)");
  cmd->add_option("--out", a->out, "Output directory (default out/mission)");
  cmd->add_option("--seed", a->seed_text, "Scenario seed override (0 .. 2^64-1)")->check(seed_in_range())->type_name("N");
  cmd->add_option("--leg-budget-s", a->leg_budget_s, "Time allowed per waypoint [s] (default: the scenario's waypoints.leg_budget_s, else 600)")->check(number_in(0.0, kMaxDuration_s, true));
  cmd->add_flag("--no-plots", a->no_plots, "Skip the figures and report (mission.json and CSVs only)");
  return [a] { return run_mission_command(*a); };
}

}  // namespace brisa::cli
