// The reference condition of `brisa bench` and bench/physics_bench.cc: the
// E-Boat on a 12 kn beam reach (wind from 270, heading 000, port tack),
// sheet 45 deg, rudder 2 deg, propeller 0, dt 0.01 s, optionally with
// JONSWAP waves (H_s 0.3 m, T_p 3 s, from 270, spread 30 deg, Q 0.5).
#pragma once

#include "sim/simulator.h"

namespace brisa {

struct BenchCondition {
  World world;
  BoatState state;   ///< after the warm-up (sailing at speed)
  Actuation command;
  double dt_s = 0.01;
};

/// wave_components = 0: calm water. Runs warmup_steps from rest at 1.5 m/s
/// so that the timed steps see a boat under way with the boom out.
BenchCondition make_bench_condition(const BoatModel& m, int wave_components, int warmup_steps = 2000);

}  // namespace brisa
