// The reference condition of `brisa bench` and bench/physics_bench.cc: the
// E-Boat on a 12 kn beam reach (wind from 270, heading 000, port tack),
// sheet 45 deg, rudder 2 deg, propeller 0, dt 0.01 s, optionally with
// JONSWAP waves (H_s 0.3 m, T_p 3 s, from 270, spread 30 deg, Q 0.5), or
// in weather: gusty wind around the same mean (intensity 0.15, 8 s; shifts
// 10 deg, 120 s) and a sea raised by it (fetch 10 km, 8 components).
#pragma once

#include "sim/simulator.h"

namespace brisa {

struct BenchCondition {
  World world;
  Weather weather;   ///< inactive unless the weather condition
  BoatState state;   ///< after the warm-up (sailing at speed)
  Actuation command;
  double dt_s = 0.01;
};

/// wave_components = 0: calm water. Runs warmup_steps from rest at 1.5 m/s
/// so that the timed steps see a boat under way with the boom out.
BenchCondition make_bench_condition(const BoatModel& m, int wave_components, int warmup_steps = 2000);

/// The weather condition (gusty wind + wind-coupled 8-component sea).
BenchCondition make_bench_weather_condition(const BoatModel& m, int warmup_steps = 2000);

/// A simulator at the condition's state (and weather), ready to step.
Simulator bench_simulator(const BoatModel& m, const BenchCondition& c);

/// Wall-clock seconds of `steps` physics steps from the condition (a fresh
/// simulator each call). Throws std::runtime_error if the run diverged.
double time_bench_steps(const BoatModel& m, const BenchCondition& c, long steps);

}  // namespace brisa
