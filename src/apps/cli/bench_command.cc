// brisa bench [--json] [--steps N]: physics throughput of the E-Boat on one
// thread (sim/bench_condition.h), calm water and 8-component waves. Each
// figure is the median of 5 timed repetitions from the same warmed-up state.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "apps/cli/cli_common.h"
#include "apps/cli/machine_info.h"
#include "sim/bench_condition.h"
#include "sim/io/boat_yaml.h"

namespace brisa::cli {

namespace {

constexpr int kRepetitions = 5;
constexpr double kTargetRepetitionS = 0.25;  // 5 x 0.25 s >= 1 s timed per figure
constexpr int kWaveComponents = 8;

struct BenchOptions {
  bool json = false;
  long steps = 0;  // per repetition; 0 = calibrate to kTargetRepetitionS
};

struct Figure {
  int wave_components = 0;
  double dt_s = 0.0;
  long steps = 0;  // per repetition
  double ns_per_step = 0.0;
};

double time_steps(const BoatModel& m, const BenchCondition& c, long n) {
  Simulator sim(m, c.world, c.dt_s);
  sim.reset(c.state);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) sim.step(c.command);
  const auto t1 = std::chrono::steady_clock::now();
  if (sim.state().diverged) throw std::runtime_error("bench: the reference condition diverged");
  return std::chrono::duration<double>(t1 - t0).count();
}

Figure measure(const BoatModel& m, int wave_components, long steps) {
  const BenchCondition c = make_bench_condition(m, wave_components);  // includes the warm-up
  Figure f{wave_components, c.dt_s, steps, 0.0};
  if (f.steps <= 0) {  // calibrate: double until one repetition takes >= 1/8 of the target
    f.steps = 1000;
    for (double t = time_steps(m, c, f.steps); t < kTargetRepetitionS / 8; t = time_steps(m, c, f.steps))
      f.steps *= 2;
    f.steps = std::max(1000L, static_cast<long>(f.steps * kTargetRepetitionS / time_steps(m, c, f.steps)));
  }
  std::vector<double> ns;
  for (int r = 0; r < kRepetitions; ++r) ns.push_back(time_steps(m, c, f.steps) * 1e9 / f.steps);
  std::sort(ns.begin(), ns.end());
  f.ns_per_step = ns[ns.size() / 2];
  return f;
}

nlohmann::ordered_json figure_json(const Figure& f) {
  nlohmann::ordered_json j;
  j["ns_per_step"] = f.ns_per_step;
  j["steps_per_s"] = 1e9 / f.ns_per_step;
  j["real_time_factor"] = f.dt_s * 1e9 / f.ns_per_step;
  j["dt_s"] = f.dt_s;
  j["wave_components"] = f.wave_components;
  j["repetitions"] = kRepetitions;
  j["steps_per_repetition"] = f.steps;
  j["statistic"] = "median";
  return j;
}

int run_bench(const BenchOptions& o) {
  const BoatModel m = load_boat(resolve_boat_path("eboat", ""));
  const Figure calm = measure(m, 0, o.steps);
  const Figure waves = measure(m, kWaveComponents, o.steps);
  const MachineInfo machine = machine_info();
  const char* condition =
      "E-Boat, 12 kn beam reach (wind from 270, heading 000), sheet 45 deg, rudder 2 deg, "
      "propeller 0, RK4 dt 0.01 s, one thread";
  if (o.json) {
    nlohmann::ordered_json j;
    j["brisa_version"] = BRISA_VERSION;
    j["machine"] = {{"cpu", machine.cpu}, {"cores", machine.cores}};
    j["condition"] = condition;
    j["waves"] = "JONSWAP H_s 0.3 m, T_p 3 s, from 270, spread 30 deg, steepness 0.5";
    j["physics"] = figure_json(waves);
    j["physics_calm"] = figure_json(calm);
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("brisa %s bench: physics throughput, %s\n", BRISA_VERSION, condition);
  std::printf("machine: %s, %u cores\n", machine.cpu.c_str(), machine.cores);
  for (const Figure* f : {&calm, &waves}) {
    char label[48];
    if (f->wave_components > 0)
      std::snprintf(label, sizeof label, "waves (%d components)", f->wave_components);
    else
      std::snprintf(label, sizeof label, "calm water");
    std::printf("  %-22s %9.0f ns/step  %8.0f steps/s  real-time factor %6.0f  (median of %d x %ld steps)\n",
                label, f->ns_per_step, 1e9 / f->ns_per_step, f->dt_s * 1e9 / f->ns_per_step, kRepetitions,
                f->steps);
  }
  return kOk;
}

}  // namespace

Action add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand("bench", "Measure the physics throughput (one thread)");
  sub->add_flag("--json", o->json, "Print one JSON object");
  sub->add_option("--steps", o->steps, "Timed steps per repetition (default: about 0.25 s worth)")
      ->check(CLI::Range(1L, 1000000000L))
      ->type_name("N");
  return [o] { return run_bench(*o); };
}

}  // namespace brisa::cli
