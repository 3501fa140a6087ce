// brisa bench [--json] [--steps N] [--env-seconds S]: physics throughput of
// the E-Boat on one thread (sim/bench_condition.h), calm water and
// 8-component waves, each the median of 5 timed repetitions from the same
// warmed-up state; then env steps per second of the RL task Eboat63-v0
// (rl/throughput.h): one env, VectorEnv of 16 on 1 and 2 threads, and the
// Python VectorEnv (python3 -m brisa.bench) when the module is built.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <stdexcept>
#include <vector>

#include "apps/cli/cli_common.h"
#include "apps/cli/machine_info.h"
#include "rl/throughput.h"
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
  double env_seconds = 1.0;  // per env figure; 0 = skip the env section
};

constexpr const char* kEnvTask = "Eboat63-v0";
constexpr int kVectorEnvs = 16;

struct EnvFigures {
  double single = 0.0, vector_t1 = 0.0, vector_t2 = 0.0;
  std::optional<double> python_t2;
  std::string python_note;
};

// Runs `python3 -m brisa.bench` on the built package; nullopt when it cannot.
std::optional<double> python_vector_rate(double seconds, std::string& note) {
  const std::string cmd = python_module_command(std::string("brisa.bench --task ") + kEnvTask + " --num-envs " +
                                                std::to_string(kVectorEnvs) + " --threads 2 --seconds " +
                                                std::to_string(seconds) + " 2>&1");
  if (cmd.empty()) {
    note = "the Python module was not built (pybind11 missing)";
    return std::nullopt;
  }
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    note = "could not start the Python interpreter";
    return std::nullopt;
  }
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  try {
    if (rc == 0) return nlohmann::json::parse(out).at("steps_per_s").get<double>();
  } catch (const std::exception&) {
  }
  note = "python3 -m brisa.bench failed: " + out.substr(0, 300);
  return std::nullopt;
}

EnvFigures measure_env_figures(double seconds) {
  EnvFigures f;
  f.single = rl::measure_env(kEnvTask, seconds).steps_per_s;
  f.vector_t1 = rl::measure_vector_env(kEnvTask, kVectorEnvs, 1, seconds).steps_per_s;
  f.vector_t2 = rl::measure_vector_env(kEnvTask, kVectorEnvs, 2, seconds).steps_per_s;
  f.python_t2 = python_vector_rate(seconds, f.python_note);
  return f;
}

struct Figure {
  int wave_components = 0;
  double dt_s = 0.0;
  long steps = 0;  // per repetition
  double ns_per_step = 0.0;
};

Figure measure(const BoatModel& m, const BenchCondition& c, int wave_components, long steps) {
  Figure f{wave_components, c.dt_s, steps, 0.0};
  if (f.steps <= 0) {  // calibrate: double until one repetition takes >= 1/8 of the target
    f.steps = 1000;
    for (double t = time_bench_steps(m, c, f.steps); t < kTargetRepetitionS / 8; t = time_bench_steps(m, c, f.steps))
      f.steps *= 2;
    f.steps = std::max(1000L, static_cast<long>(f.steps * kTargetRepetitionS / time_bench_steps(m, c, f.steps)));
  }
  std::vector<double> ns;
  for (int r = 0; r < kRepetitions; ++r) ns.push_back(time_bench_steps(m, c, f.steps) * 1e9 / f.steps);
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
  const Figure calm = measure(m, make_bench_condition(m, 0), 0, o.steps);
  const Figure waves = measure(m, make_bench_condition(m, kWaveComponents), kWaveComponents, o.steps);
  const Figure weather = measure(m, make_bench_weather_condition(m), kWaveComponents, o.steps);
  std::optional<EnvFigures> env;
  if (o.env_seconds > 0.0) env = measure_env_figures(o.env_seconds);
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
    j["physics_weather"] = figure_json(weather);
    j["physics_weather"]["weather"] =
        "gusty (intensity 0.15, 8 s; shifts 10 deg, 120 s) around the same mean; sea from the wind, fetch 10 km";
    j["physics_weather"]["vs_constant_wind_waves"] = weather.ns_per_step / waves.ns_per_step;
    if (env) {
      nlohmann::ordered_json e;
      e["steps_per_s_single"] = env->single;
      e["vector16_threads1_steps_per_s"] = env->vector_t1;
      e["vector16_threads2_steps_per_s"] = env->vector_t2;
      e["python_vector16_threads2_steps_per_s"] =
          env->python_t2 ? nlohmann::ordered_json(*env->python_t2) : nlohmann::ordered_json(nullptr);
      if (!env->python_t2) e["python_note"] = env->python_note;
      e["control_period_s"] = 2.0;
      e["seconds_per_figure"] = o.env_seconds;
      e["actions"] = "uniform random in [-1, 1]";
      j["env"] = {{kEnvTask, e}};
    }
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("brisa %s bench: physics throughput, %s\n", BRISA_VERSION, condition);
  std::printf("machine: %s, %u cores\n", machine.cpu.c_str(), machine.cores);
  for (const Figure* f : {&calm, &waves, &weather}) {
    char label[48];
    if (f == &weather)
      std::snprintf(label, sizeof label, "gusty + sea from wind");
    else if (f->wave_components > 0)
      std::snprintf(label, sizeof label, "waves (%d components)", f->wave_components);
    else
      std::snprintf(label, sizeof label, "calm water");
    std::printf("  %-22s %9.0f ns/step  %8.0f steps/s  real-time factor %6.0f  (median of %d x %ld steps)\n",
                label, f->ns_per_step, 1e9 / f->ns_per_step, f->dt_s * 1e9 / f->ns_per_step, kRepetitions,
                f->steps);
  }
  if (env) {
    std::printf("env steps/s, %s (one step = 2 s simulated, random actions):\n", kEnvTask);
    std::printf("  single env %9.0f   vector16 1 thread %9.0f   vector16 2 threads %9.0f   python vector16 2 threads %s\n",
                env->single, env->vector_t1, env->vector_t2,
                env->python_t2 ? std::to_string(static_cast<long>(*env->python_t2)).c_str()
                               : ("n/a (" + env->python_note + ")").c_str());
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
  sub->add_option("--env-seconds", o->env_seconds, "Seconds per env figure (0: skip the env section)")
      ->check(number_in(0.0, 600.0))
      ->type_name("S");
  return [o] { return run_bench(*o); };
}

}  // namespace brisa::cli
