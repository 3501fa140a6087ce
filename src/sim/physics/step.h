// One physics step: actuators -> forward (all forces) -> integrate (RK4)
// -> constraints -> divergence check. Never allocates, never throws,
// deterministic (same inputs, same bits).
#pragma once

#include "sim/model/boat_model.h"
#include "sim/physics/dynamics.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/world.h"

namespace brisa {

/// Bounds beyond which the state counts as diverged (flagged, not crashed).
struct DivergenceLimits {
  double max_speed_mps = 50.0;
  double max_rate_radps = 50.0;
  double max_abs_pitch_rad = 1.5;  ///< Euler singularity at 90 deg
  double max_depth_m = 50.0;       ///< sunk / flew away
};

/// Advances s by dt. d holds the forces of the first RK4 stage (the state at
/// the start of the step). A diverged state is restored to its last finite
/// value, flagged with s.diverged, and no longer advances. track (optional)
/// carries the wave-surface solution at the strips from step to step: the
/// same trajectory to the inversion's tolerance, one pass over the wave
/// components per step instead of four (docs/waves.md, Eq. 12b).
void step(const BoatModel& m, const World& w, const Actuation& a, double dt, BoatState& s,
          StepData& d, SurfaceTrack* track = nullptr);

/// True when the state is finite and inside the limits.
bool state_ok(const BoatState& s, const DivergenceLimits& lim = {});

/// The end of a step: if s left the limits, restores start (the RNG keeps
/// its draws), flags s.diverged and clears the surface track.
void keep_or_flag(BoatState& s, const BoatState& start, SurfaceTrack* track);

}  // namespace brisa
