// The ray scanner's share of an RL env step (issue 5: "the scanner adds
// <= 20 % to Eboat93-v0 step time with 10 obstacles"; docs/performance.md,
// "World: collisions and ray scanner"):
//   brisa_bench --benchmark_filter=Eboat93Step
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
#include <benchmark/benchmark.h>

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

void BM_Eboat93Step(benchmark::State& state) {
  const bool scan = state.range(0) != 0;
  auto spec = std::make_shared<TaskSpec>(*load_task_spec("Eboat93-v0"));
  if (!scan) spec->observations.resize(5);  // the 5 navigation terms only
  WaypointEnv env(spec, task_boat(*spec));
  ResetOptions o;
  o.obstacles = route_obstacles();
  std::vector<float> obs(env.observation_space().dim()), act(env.action_space().dim());
  EnvInfo info;
  StepResult r;
  Rng rng(1);
  env.reset(0, o, obs.data(), info);
  long episodes = 1, collisions = 0;
  for (auto _ : state) {
    for (auto& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    env.step(act.data(), obs.data(), r);
    benchmark::DoNotOptimize(obs.data());
    if (r.terminated || r.truncated) {
      collisions += r.info.collided;
      env.reset(std::nullopt, o, obs.data(), info);
      ++episodes;
    }
  }
  state.counters["env_steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                         benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(episodes);
  state.counters["collisions"] = static_cast<double>(collisions);
}
BENCHMARK(BM_Eboat93Step)->ArgName("scan")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace brisa::rl
