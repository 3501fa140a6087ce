// brisa_step_timer [--rounds R] [--steps N]: the physics step's cost on the
// bench condition of `brisa bench` (src/sim/bench_condition.h), as the
// fastest of R repetitions of N steps, with 8 wave components and in calm
// water. The fastest repetition is the least disturbed by other processes;
// `brisa bench` reports the median (docs/performance.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "sim/bench_condition.h"
#include "sim/io/boat_yaml.h"

namespace {

double fastest_ns_per_step(const brisa::BoatModel& m, int waves, int rounds, long steps) {
  const brisa::BenchCondition c = brisa::make_bench_condition(m, waves);
  double best = 1e300;
  for (int r = 0; r < rounds; ++r) best = std::min(best, brisa::time_bench_steps(m, c, steps));
  return best * 1e9 / static_cast<double>(steps);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fastest-of-R physics step time [ns] on the bench condition, 8 waves and calm"};
  int rounds = 15;
  long steps = 20000;
  app.add_option("--rounds", rounds, "repetitions (default 15)")->check(CLI::Range(1, 100000));
  app.add_option("--steps", steps, "steps per repetition (default 20000)")->check(CLI::Range(1L, 100000000L));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const brisa::BoatModel m = brisa::load_boat(brisa::brisa_data_dir() + "/boats/eboat.yaml");
    const double waves = fastest_ns_per_step(m, 8, rounds, steps);
    const double calm = fastest_ns_per_step(m, 0, rounds, steps);
    std::printf("{\"waves8_ns_per_step\": %.1f, \"calm_ns_per_step\": %.1f, \"rounds\": %d, \"steps\": %ld}\n", waves,
                calm, rounds, steps);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brisa_step_timer: error: %s\n", e.what());
    return 1;
  }
}
