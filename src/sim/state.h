// BoatState: the small plain struct that is integrated, copied, saved and
// reset (ARCHITECTURE.md §2). Actuation: the commands the controller sets.
#pragma once

#include "core/rng.h"
#include "core/types.h"

namespace brisa {

struct BoatState {
  Vec6 eta = Vec6::Zero();  ///< [north east down] [m], [roll pitch yaw] [rad] (NED, zyx Euler)
  Vec6 nu = Vec6::Zero();   ///< [u v w] [m/s], [p q r] [rad/s] in the body frame (FRD)
  double boom_rad = 0.0;          ///< boom angle about the mast, + = boom to starboard
  double boom_rate_radps = 0.0;
  double sheet_limit_rad = 0.0;   ///< |boom| <= sheet limit (the cable length)
  double rudder_rad = 0.0;        ///< + = trailing edge to starboard (turns to starboard)
  int propeller_level = 0;
  double time_s = 0.0;
  bool diverged = false;          ///< set when the state went non-finite or out of bounds
  Rng rng;                        ///< sensor-noise stream of this boat
};

/// Initial pose and speed of a boat (scenario `start:`).
struct StartPose {
  double north_m = 0.0, east_m = 0.0;
  double heading_rad = 0.0;
  double surge_mps = 0.0;
};

/// Actuator targets (the servo / winch move toward them at their rates).
struct Actuation {
  double rudder_rad = 0.0;  ///< clipped to +-rudder max
  double sheet_rad = 0.0;   ///< clipped to [0, boom max]
  int propeller = 0;        ///< clipped to +-max level
};

}  // namespace brisa
