// brisa sim SCENARIO --out DIR [--duration S] [--seed N]; controller.type:
// pid runs the agents' sailing PID at the scenario's waypoints.
#include <CLI/CLI.hpp>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "agents/pid/pid_policy.h"
#include "agents/pid/sailing_pid.h"
#include "apps/cli/cli_common.h"
#include "apps/cli/output_dir.h"
#include "apps/cli/summary_json.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/number_text.h"
#include "sim/io/scan_csv.h"
#include "sim/io/scenario.h"
#include "sim/io/trajectory_csv.h"
#include "sim/scenario_runner.h"

namespace brisa::cli {

namespace {

struct SimOptions {
  std::string scenario, out;
  double duration_s = 0.0;
  std::string seed_text;
  CLI::Option* duration = nullptr;
  CLI::Option* seed_option = nullptr;
};

// controller.type: pid -> the sailing PID (agents/pid, docs/agents.md), one
// memory per leg (it forgets its tack when a waypoint is reached).
WaypointController waypoint_controller(const Scenario& s, const BoatModel& m) {
  if (s.controller.type != ControllerType::pid) return {};
  const agents::PidLimits lim = agents::boat_pid_limits(m.params, s.controller.period_s, s.controller.propeller);
  struct Leg {
    int waypoint = -1;
    agents::PidMemory memory;
  };
  auto pid = std::make_shared<const agents::SailingPid>(agents::PidParams{}, lim);
  auto leg = std::make_shared<Leg>();
  return [pid, leg](const ControllerInput& in) {
    if (in.waypoint != leg->waypoint) *leg = Leg{in.waypoint, {}};
    const agents::PidCommand c =
        pid->step({in.distance_m, in.bearing_rad, in.surge_mps, in.aws_mps, in.awa_rad, in.heading_rad}, leg->memory);
    return Actuation{c.rudder_rad, c.sheet_rad, c.propeller};
  };
}

int run_sim(const SimOptions& o) {
  // 1. Everything that can be wrong with the inputs, before touching the disk.
  Scenario s = load_scenario(o.scenario);
  if (o.duration->count() > 0) s.duration_s = o.duration_s;
  if (o.seed_option->count() > 0) {
    std::uint64_t seed = 0;
    parse_uint64(o.seed_text, seed);  // validated by the option's check
    s = with_seed(s, seed);
  }
  const BoatModel model = load_boat(s.boat_file);
  std::unique_ptr<ScenarioRunner> runner;
  try {
    runner = std::make_unique<ScenarioRunner>(s, model, waypoint_controller(s, model));
  } catch (const std::invalid_argument& e) {
    print_error(s.file + ": " + e.what());
    return kBadInput;
  }
  const std::filesystem::path out = output_dir_path(o.out);
  if (const std::string problem = output_dir_problem(out); !problem.empty()) {
    print_error(problem);
    return kUsage;
  }

  // 2. Run into a staged directory; it replaces --out only at the end.
  StagedOutputDir stage(out);
  TrajectoryCsvFile csv((stage.path() / "trajectory.csv").string(),
                        TrajectoryCsv(model.n_strips, s.output.forces));
  std::unique_ptr<ScanCsvFile> scan_csv;  // output.scan: every full scan
  ScenarioRunner::ScanSink scans;
  if (s.output.scan) {
    scan_csv = std::make_unique<ScanCsvFile>((stage.path() / "scan.csv").string(),
                                             runner->scanner_config().rays);
    scans = [&](const RayScanReading& r) { scan_csv->write(r); };
  }
  const RunStats& st =
      runner->run([&](const TrajectorySample& row, const StepData& d) { csv.write(row, d); }, scans);
  csv.close();
  if (scan_csv) scan_csv->close();
  const auto invalid_utf8 = nlohmann::json::error_handler_t::replace;  // e.g. a Latin-1 name
  write_text_file(stage.path() / "summary.json",
                  summary_json(s, st).dump(2, ' ', false, invalid_utf8) + "\n");
  write_text_file(stage.path() / "scenario.resolved.yaml", resolved_scenario_yaml(s));
  stage.commit();

  const double rtf = st.wall_s > 0.0 ? st.simulated_s / st.wall_s : 0.0;
  std::printf("brisa sim: %s: %.6g s simulated in %.3g s (%.0fx real time), %" PRId64
              " rows; outputs in %s/\n",
              s.file.c_str(), st.simulated_s, st.wall_s, rtf, st.rows, out.c_str());
  if (st.diverged) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "the state diverged at t = %.6g s; the run stopped there", st.diverged_at_s);
    print_warning(msg);
    print_warning("outputs up to that time are in " + out.string() + "/ (summary.json: \"diverged\": true)");
    return kRuntimeFailure;
  }
  return kOk;
}

}  // namespace

Action add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* sub = app.add_subcommand("sim", "Run a scenario file and write its outputs to DIR");
  sub->add_option("SCENARIO", o->scenario, "Scenario file (YAML, docs/scenarios.md)")
      ->required()
      ->type_name("FILE");
  sub->add_option("--out,-o", o->out, "Output directory (replaced only when the run finishes)")
      ->required()
      ->type_name("DIR");
  o->duration = sub->add_option("--duration", o->duration_s, "Override duration_s [s]")
                    ->check(number_in(0.0, kMaxDuration_s, true))
                    ->type_name("S");
  o->seed_option = sub->add_option("--seed", o->seed_text, "Override the seed (0 .. 2^64-1)")
                       ->check(seed_in_range())
                       ->type_name("N");
  return [o] { return run_sim(*o); };
}

}  // namespace brisa::cli
