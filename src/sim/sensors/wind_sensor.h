// Masthead wind sensor (anemometer + vane): apparent wind speed and angle
// measured in the deck plane, since the sensor heels with the boat.
// Apparent wind = true wind at the sensor's height above still water
// (WindField shear) minus the sensor's velocity v + omega x r (body frame),
// projected on body x-y. AWA: where the wind comes FROM relative to the bow,
// 0 = head to wind, +pi/2 = from starboard, +-pi = dead run (ARCHITECTURE §3).
#pragma once

#include "core/rng.h"
#include "core/types.h"
#include "sim/model/params.h"
#include "sim/sensors/readings.h"
#include "sim/state.h"
#include "sim/world.h"

namespace brisa {

struct ApparentWind {
  double speed_mps = 0.0;  ///< in the deck plane, >= 0
  double angle_rad = 0.0;  ///< (-pi, pi], 0 when the speed is 0
};

/// Speed and from-angle of an apparent flow given in body axes (where the
/// air goes), projected on the deck plane.
ApparentWind deck_plane_wind(const Vec3& flow_b);

/// Noise-free apparent wind at body point r_b (R = body -> NED).
ApparentWind apparent_wind_at(const World& w, const BoatState& s, const Mat3& R, const Vec3& r_b);

/// Samples the sensor at p.wind_sensor_m: two normal draws (speed, angle),
/// always in that order, even when the noise is 0. Speed clipped at 0, angle
/// wrapped to (-pi, pi]. Fills the values only (not the stamp).
void sample_wind_sensor(const SensorParams& p, const World& w, const BoatState& s, const Mat3& R,
                        Rng& rng, WindSensorReading& out);

}  // namespace brisa
