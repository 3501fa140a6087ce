// Actuator stage: rudder servo, sheet winch (paper Algorithm 1) and the
// propeller's discrete levels. Each moves its state toward the command once
// per physics step.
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

/// Rudder servo: +-max angle, constant slew rate, no overshoot (spec §6.2).
double rudder_servo(const BoatModel& m, double rudder_rad, double command_rad, double dt);

/// Sheet limit moving toward the command at the sheet rate, 0..boom max
/// (paper Algorithm 1, with the final partial step so the target is met).
double sheet_winch(const BoatModel& m, double limit_rad, double command_rad, double dt);

/// Propeller level: integer command clipped to +-max level (spec §6.4).
int propeller_level(const BoatModel& m, int command);

/// Applies the three to s for one step of dt, then keeps the boom inside
/// the (possibly shortened) sheet limit.
void apply_actuators(const BoatModel& m, const Actuation& a, double dt, BoatState& s);

/// The sheet as an inelastic stop: clamps the boom to +-sheet limit and
/// removes any rate that would carry it further out.
void hold_boom_in_sheet(BoatState& s);

}  // namespace brisa
