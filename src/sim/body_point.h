// Kinematics of a point fixed on the hull (physics and sensors): position
// and velocity over ground (Fossen 2021, Ch. 2: p = eta_1 + R r, v_P = v + omega x r).
#pragma once

#include "core/types.h"
#include "sim/state.h"

namespace brisa {

/// Position of body point r (FRD) in NED [m]; R = body -> NED.
inline Vec3 point_position_n(const BoatState& s, const Mat3& R, const Vec3& r) {
  return s.eta.head<3>() + R * r;
}

/// Velocity over ground of body point r, body axes [m/s].
inline Vec3 point_velocity_b(const BoatState& s, const Vec3& r) {
  return s.nu.head<3>() + s.nu.tail<3>().cross(r);
}

/// Height of body point r above still water (z = 0) [m].
inline double point_height(const BoatState& s, const Mat3& R, const Vec3& r) {
  return -(s.eta[2] + R.row(2).dot(r));
}

}  // namespace brisa
