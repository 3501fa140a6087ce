// The ray scanner's share of an RL env step (issue 5: "the scanner adds
// <= 20 % to Eboat93-v0 step time with 10 obstacles"; docs/performance.md,
// "World: collisions and ray scanner"):
//   brisa_bench --benchmark_filter=Eboat93
// One iteration = one env step of Eboat93-v0 (200 physics steps of 0.01 s
// with a hull-contact check after each, then the observation), uniform
// random actions, episodes reset as they end, 10 obstacles around the 100 m
// route given by the reset options: 8 buoys (r 0.6 m) lining both sides,
// the task's 1.5 m box on the line, a 6 x 2 m vessel crossing it.
// BM_Eboat93Step/1: the task as shipped (one 121-ray scan per env step for
// the 5 sector observations). BM_Eboat93Step/0: the same task with the 5
// sector terms dropped from the observation, so nothing scans; the same
// obstacles, contact checks, actions and episodes (the physics does not
// read the scanner's noise), so the difference is the scanner's cost.
// BM_Eboat93ScanShare steps the two envs alternately (in alternating order),
// each step timed on its own, so that the load of a shared machine falls on
// both alike:
// counters us_scan, us_no_scan (per env step) and ratio = us_scan /
// us_no_scan (the bar: <= 1.20).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "rl/registry.h"
#include "rl/waypoint_env.h"

namespace brisa::rl {
namespace {

std::vector<Obstacle> route_obstacles() {
  std::vector<Obstacle> obs;
  for (const double north : {15.0, 35.0, 55.0, 75.0})
    for (const double east : {-8.0, 8.0}) obs.push_back({Circle{0.6}, {north, east, 0.0}, Fixed{}, "buoy"});
  obs.push_back({brisa::Box{0.75, 0.75}, {50.0, 2.0, 0.0}, Fixed{}, "box"});  // spec §9.4 box2
  obs.push_back({brisa::Box{3.0, 1.0}, {80.0, -40.0, 1.5707963267948966}, ConstantVelocity{{0.0, 1.0}}, "vessel"});
  return obs;
}

// One Eboat93-v0 env with the route's obstacles, random actions, resets as episodes end.
class Runner {
 public:
  explicit Runner(bool scan) {
    auto spec = std::make_shared<TaskSpec>(*load_task_spec("Eboat93-v0"));
    if (!scan) spec->observations.resize(5);  // the 5 navigation terms only
    env_ = std::make_unique<WaypointEnv>(spec, task_boat(*spec));
    options_.obstacles = route_obstacles();
    obs_.resize(env_->observation_space().dim());
    act_.resize(env_->action_space().dim());
    env_->reset(0, options_, obs_.data(), info_);
  }
  void step() {
    for (auto& a : act_) a = static_cast<float>(rng_.uniform(-1.0, 1.0));
    env_->step(act_.data(), obs_.data(), r_);
    benchmark::DoNotOptimize(obs_.data());
    if (r_.terminated || r_.truncated) {
      collisions += r_.info.collided;
      env_->reset(std::nullopt, options_, obs_.data(), info_);
      ++episodes;
    }
  }
  long episodes = 1, collisions = 0;

 private:
  std::unique_ptr<WaypointEnv> env_;
  ResetOptions options_;
  std::vector<float> obs_, act_;
  EnvInfo info_;
  StepResult r_;
  Rng rng_{1};
};

void BM_Eboat93Step(benchmark::State& state) {
  Runner run(state.range(0) != 0);
  for (auto _ : state) run.step();
  state.counters["env_steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                         benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(run.episodes);
  state.counters["collisions"] = static_cast<double>(run.collisions);
}
BENCHMARK(BM_Eboat93Step)->ArgName("scan")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_Eboat93ScanShare(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  Runner with(true), without(false);
  double t_with = 0.0, t_without = 0.0;
  bool with_first = true;  // alternates, so that the order costs both alike
  for (auto _ : state) {
    Runner& a = with_first ? with : without;
    Runner& b = with_first ? without : with;
    const auto t0 = Clock::now();
    a.step();
    const auto t1 = Clock::now();
    b.step();
    const auto t2 = Clock::now();
    const double ta = std::chrono::duration<double>(t1 - t0).count();
    const double tb = std::chrono::duration<double>(t2 - t1).count();
    t_with += with_first ? ta : tb;
    t_without += with_first ? tb : ta;
    with_first = !with_first;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["us_scan"] = 1e6 * t_with / n;
  state.counters["us_no_scan"] = 1e6 * t_without / n;
  state.counters["ratio"] = t_with / t_without;
  state.counters["same_episodes"] = with.episodes == without.episodes && with.collisions == without.collisions;
}
BENCHMARK(BM_Eboat93ScanShare)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace brisa::rl
