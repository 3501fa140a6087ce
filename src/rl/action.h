// Actions of the waypoint task: each component in [-1, 1] mapped to an
// actuator target (docs/tasks.md). Out-of-range components are clipped;
// non-finite ones are rejected by the env before they get here.
#pragma once

#include <span>

#include "rl/task.h"
#include "sim/model/boat_model.h"
#include "sim/state.h"

namespace brisa::rl {

/// Actuation from an action vector (one component per kind). Components the
/// task does not have keep the value in `base` (e.g. propeller 0).
Actuation map_action(std::span<const ActionKind> kinds, PropellerMapping mapping, const BoatModel& m,
                     const float* action, Actuation base = {});

}  // namespace brisa::rl
