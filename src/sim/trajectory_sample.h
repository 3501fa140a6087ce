// One row of the trajectory log: the state and what a user wants to see of
// it, in output units (degrees, compass angles). Computed from a Simulator
// whose StepData was refreshed for the current state. Column names and
// order: sim/io/trajectory_csv.h (SCENARIO_FORMAT.md).
#pragma once

#include "sim/sensors/readings.h"
#include "sim/sensors/wind_sensor.h"
#include "sim/simulator.h"

namespace brisa {

struct TrajectorySample {
  double t_s = 0.0;
  double north_m = 0.0, east_m = 0.0, down_m = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, heading_deg = 0.0;  ///< heading: compass [0, 360)
  double surge_mps = 0.0, sway_mps = 0.0, heave_mps = 0.0;
  double roll_rate_dps = 0.0, pitch_rate_dps = 0.0, yaw_rate_dps = 0.0;
  double sog_mps = 0.0, cog_deg = 0.0;  ///< over ground, horizontal; cog compass [0, 360)
  double rudder_deg = 0.0, sheet_deg = 0.0, boom_deg = 0.0;  ///< actual positions
  int propeller = 0;                                          ///< actual level
  double tws_mps = 0.0, twd_deg = 0.0;  ///< true wind at the reference height; twd = FROM, compass
  double aws_mps = 0.0, awa_deg = 0.0;  ///< apparent wind at the sail CE, deck plane; awa in (-180, 180]
  double wave_elevation_m = 0.0;        ///< at the body origin, + up
  // extras
  double rudder_cmd_deg = 0.0, sheet_cmd_deg = 0.0;
  int propeller_cmd = 0;
  int waypoints_reached = 0;
  int collided = 0;  ///< 1 on the row of the contact that ended the run
  SensorReadings sensors;  ///< latest sensor readings (held between samples)
};

/// From the true wind at the sail's centre of effort (StepData) minus the
/// velocity of that point, projected on the deck (body x-y) plane.
ApparentWind apparent_wind_at_ce(const BoatState& s, const StepData& d);

/// Compass degrees in [0, 360), rounded so that 9 significant digits never
/// print 360 (values within 5e-7 deg below 360 become 0).
double compass_out_deg(double rad);

/// The sample for the simulator's current state and StepData; t_s is given
/// by the caller (computed from the integer step counter). twd_fallback_rad
/// is reported as twd when the wind is calm (its direction is then undefined).
TrajectorySample make_sample(const Simulator& sim, double t_s, const Actuation& command,
                             double twd_fallback_rad, int waypoints_reached);

}  // namespace brisa
