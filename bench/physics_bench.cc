// Physics step cost: the E-Boat reference condition of `brisa bench`
// (sim/bench_condition.h), calm water, Gerstner waves, and gusty wind with
// a sea raised by it.
//   brisa_bench --benchmark_filter=BM_Step
// Argument: number of wave components (0 = calm water).
#include <benchmark/benchmark.h>

#include <vector>

#include "sim/bench_condition.h"
#include "sim/io/boat_yaml.h"

namespace brisa {
namespace {

const BoatModel& eboat() {
  static const BoatModel m = load_boat(resolve_boat_path("eboat", ""));
  return m;
}

void BM_Step(benchmark::State& state) {
  const BoatModel& m = eboat();
  const BenchCondition c = make_bench_condition(m, static_cast<int>(state.range(0)));
  Simulator sim(m, c.world, c.dt_s);
  sim.reset(c.state);
  long n = 0;
  for (auto _ : state) {
    sim.step(c.command);
    benchmark::DoNotOptimize(sim.state().eta);
    if (++n == 100000) {  // stay in the reference condition
      sim.reset(c.state);
      n = 0;
    }
  }
  if (sim.state().diverged) state.SkipWithError("diverged");
  state.counters["real_time_factor"] =
      benchmark::Counter(c.dt_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)->Arg(0)->Arg(8)->Arg(16)->ArgName("waves");

// Simulator::step_batch: boats stepped together in the lanes of one batched
// step (the RL envs' physics); items = boat-steps; boats = 1 runs on doubles.
void BM_StepBatch(benchmark::State& state) {
  const BoatModel& m = eboat();
  const BenchCondition c = make_bench_condition(m, static_cast<int>(state.range(0)));
  const auto boats = static_cast<std::size_t>(state.range(1));
  std::vector<Simulator> sims(boats, Simulator(m, c.world, c.dt_s));
  std::vector<Simulator*> ptrs;
  std::vector<const Actuation*> commands(boats, &c.command);
  for (Simulator& s : sims) {
    s.reset(c.state);
    ptrs.push_back(&s);
  }
  long n = 0;
  for (auto _ : state) {
    Simulator::step_batch(ptrs, commands);
    benchmark::DoNotOptimize(sims[0].state().eta);
    if (++n == 100000) {
      for (Simulator& s : sims) s.reset(c.state);
      n = 0;
    }
  }
  if (sims[0].state().diverged) state.SkipWithError("diverged");
  state.SetItemsProcessed(state.iterations() * static_cast<long>(boats));  // boat-steps per second
}
BENCHMARK(BM_StepBatch)->Args({0, 1})->Args({0, 4})->Args({8, 1})->Args({8, 4})->ArgNames({"waves", "boats"});

// Gusty wind + an 8-component sea raised by it (bench_condition.h).
void BM_StepWeather(benchmark::State& state) {
  const BoatModel& m = eboat();
  const BenchCondition c = make_bench_weather_condition(m);
  Simulator sim = bench_simulator(m, c);
  long n = 0;
  for (auto _ : state) {
    sim.step(c.command);
    benchmark::DoNotOptimize(sim.state().eta);
    if (++n == 100000) {
      sim = bench_simulator(m, c);
      n = 0;
    }
  }
  if (sim.state().diverged) state.SkipWithError("diverged");
}
BENCHMARK(BM_StepWeather);

void BM_RefreshData(benchmark::State& state) {
  const BoatModel& m = eboat();
  const BenchCondition c = make_bench_condition(m, static_cast<int>(state.range(0)));
  Simulator sim(m, c.world, c.dt_s);
  sim.reset(c.state);
  for (auto _ : state) {
    sim.refresh_data();
    benchmark::DoNotOptimize(sim.data().tau.total);
  }
}
BENCHMARK(BM_RefreshData)->Arg(0)->Arg(8)->ArgName("waves");

}  // namespace
}  // namespace brisa
