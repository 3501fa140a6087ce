// Inertial measurement unit at p.imu_m: attitude (roll, pitch, compass
// heading; as from the unit's own attitude filter), body rates (gyro) and
// the specific force f = a_imu - g in body axes (accelerometer), with
//   a_imu = v_dot + omega x v + omega_dot x r + omega x (omega x r)
// (acceleration of a body point in a rotating frame, Fossen 2021 §3.1),
// v_dot, omega_dot from StepData.nu_dot. At rest on a level boat f = (0, 0, -g).
#pragma once

#include "core/rng.h"
#include "core/types.h"
#include "sim/model/boat_model.h"
#include "sim/sensors/readings.h"
#include "sim/state.h"

namespace brisa {

/// Noise-free specific force at body point r [m/s^2], body axes (FRD).
Vec3 specific_force_at(const BoatState& s, const Vec6& nu_dot, const Mat3& R, double gravity,
                       const Vec3& r);

/// Samples the IMU: nine normal draws, always in the order roll, pitch,
/// heading, p, q, r, f_x, f_y, f_z. Fills the values only (not the stamp).
void sample_imu(const BoatModel& m, const BoatState& s, const Vec6& nu_dot, const Mat3& R, Rng& rng,
                ImuReading& out);

}  // namespace brisa
