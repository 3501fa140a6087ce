// Four boats of one model stepped together, boat j in lane j of every
// vector (AVX2): the RL envs' physics (docs/performance.md, "Four boats per
// step"). The equations, stages and bookkeeping are step()'s; the force
// evaluation is written across boats instead of across strips and foils, so
// a lane agrees with step() to rounding, not bit for bit. A lane's result
// depends only on its own boat: the same boat gives the same bits in any
// lane, next to any other boats, and alone (one boat runs the same
// arithmetic on doubles, its lane-wise kernels four-wide over its own
// angles, strips and foils).
#pragma once

#include <span>

#include "sim/model/boat_model.h"
#include "sim/fields/waves.h"
#include "sim/state.h"
#include "sim/world.h"

namespace brisa {

/// One boat of a batch: its world (read-only), its commands, its state and
/// its wave-surface track (optional), as step() takes them.
struct BatchBoat {
  const World* world = nullptr;
  const Actuation* actuation = nullptr;
  BoatState* state = nullptr;
  SurfaceTrack* track = nullptr;
};

/// The largest batch step_batch() takes.
inline constexpr int kBatchLanes = 4;

/// Advances each boat by dt as step() does (servo and winch at each RK4
/// stage's time, the sheet's stop, divergence flagged and the last finite
/// state kept), in batches of kBatchLanes (a last batch of one runs on
/// doubles). No StepData is written.
void step_batch(const BoatModel& m, double dt, std::span<const BatchBoat> boats);

}  // namespace brisa
