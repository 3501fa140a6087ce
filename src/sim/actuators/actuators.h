// Actuator stage: rudder servo, sheet winch (paper Algorithm 1) and the
// propeller's discrete levels. The servo and the winch move toward their
// commands at constant rates; the physics step takes their positions at each
// integration stage's time (ActuatorMotion), the propeller level is fixed
// over a step.
#pragma once

#include "sim/model/boat_model.h"
#include "sim/state.h"

namespace brisa {

/// Moves x toward target by at most max_step, landing exactly on it.
inline double slew(double x, double target, double max_step) {
  const double e = target - x;
  if (e > max_step) return x + max_step;
  if (e < -max_step) return x - max_step;
  return target;
}

/// A rate-limited actuator over one step: from `start` toward `target` at
/// `rate` (>= 0) until it arrives, then still.
struct ActuatorMotion {
  double start = 0.0, target = 0.0, rate = 0.0;
  bool moving() const { return start != target; }
  /// Position tau seconds after the step start.
  double at(double tau) const { return slew(start, target, rate * tau); }
  /// Signed rate tau seconds after the step start (0 once arrived).
  double rate_at(double tau) const {
    const double e = target - at(tau);
    return e > 0.0 ? rate : e < 0.0 ? -rate : 0.0;
  }
};

/// Rudder servo: +-max angle, constant slew rate, no overshoot (spec §6.2).
/// A non-finite command (NaN, inf) holds the rudder where it is; so does
/// the winch's.
ActuatorMotion rudder_motion(const BoatModel& m, double rudder_rad, double command_rad);
double rudder_servo(const BoatModel& m, double rudder_rad, double command_rad, double dt);

/// Sheet limit moving toward the command at the sheet rate, 0..boom max
/// (paper Algorithm 1, with the final partial step so the target is met).
ActuatorMotion sheet_motion(const BoatModel& m, double limit_rad, double command_rad);
double sheet_winch(const BoatModel& m, double limit_rad, double command_rad, double dt);

/// Propeller level: integer command clipped to +-max level (spec §6.4).
int propeller_level(const BoatModel& m, int command);

/// The sheet as an inelastic stop: clamps the boom to +-sheet limit and
/// removes any rate that would carry it out faster than the limit moves
/// (limit_rate_radps: the winch's signed rate, + = easing).
void hold_boom_in_sheet(BoatState& s, double limit_rate_radps = 0.0);

}  // namespace brisa
