// The paper's sensor-array vector (§4.2.2; Yara's MissionControlPlugin,
// spec §6.5), in Brisa's conventions: distance to the waypoint, trajectory
// angle, surge, apparent wind speed and angle, boom, rudder, propeller,
// roll (layout: SensorArrayIndex in readings.h, docs/sensors.md).
// Trajectory angle = waypoint bearing - heading, wrapped to (-pi, pi],
// + = waypoint to starboard (Yara: + = to port, and its AWA origin is the
// stern; spec §6.5). Composed from other readings, so it draws no noise.
#pragma once

#include "core/types.h"
#include "sim/sensors/readings.h"
#include "sim/state.h"

namespace brisa {

/// The navigation inputs of the vector (measured or true, see SensorSuite).
struct ArrayInputs {
  double north_m = 0.0, east_m = 0.0;  ///< position used for the waypoint terms
  double heading_rad = 0.0;
  double roll_rad = 0.0;
  double surge_mps = 0.0;
  double aws_mps = 0.0, awa_rad = 0.0;
};

/// Fills the values of `out` (not the stamp). Actuator terms (boom, sheet,
/// rudder, propeller) come from the state: encoders, exact. waypoint_ne may
/// be null (then distance and trajectory angle are 0, has_waypoint false).
void compose_sensor_array(const ArrayInputs& in, const BoatState& s, const Vec2* waypoint_ne,
                          SensorArrayReading& out);

}  // namespace brisa
