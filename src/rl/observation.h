// Observations of the waypoint task: true (noise-free) values read from the
// state, each scaled linearly to [-1, 1] and clipped (docs/tasks.md).
#pragma once

#include <array>
#include <span>

#include "core/types.h"
#include "rl/task.h"
#include "sim/model/boat_model.h"
#include "sim/state.h"
#include "sim/world.h"

namespace brisa::rl {

/// The raw navigation values an observation is drawn from (SI, radians).
struct NavValues {
  double distance_m = 0.0;
  double trajectory_angle_rad = 0.0;  ///< + = waypoint to starboard
  double surge_mps = 0.0;
  double aws_mps = 0.0;
  double awa_rad = 0.0;               ///< 0 = head to wind, + = from starboard
  std::array<double, 5> sectors_m{60.0, 60.0, 60.0, 60.0, 60.0};  ///< ray-scanner sector minima
};

NavValues nav_values(const BoatModel& m, const World& w, const BoatState& s, const Vec2& waypoint_ne);

/// Raw value of one observation kind [SI / rad].
double raw_observation(ObsKind k, const NavValues& nav, const BoatState& s);

/// Scales a raw value to clip(2 (x - low) / (high - low) - 1, -1, 1).
float scale_observation(double x, double low, double high);

/// Default raw range [low, high] of a kind (distance: [0, D_max]).
void default_range(ObsKind k, double d_max_m, double& low, double& high);

/// Fills out[i] for each term (size of terms).
void write_observation(std::span<const ObsTerm> terms, const NavValues& nav, const BoatState& s,
                       double d_max_m, float* out);

}  // namespace brisa::rl
