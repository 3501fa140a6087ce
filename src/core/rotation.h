// Rotations for the 6-DOF model (Fossen 2021, Ch. 2): zyx Euler angles
// Theta = [phi theta psi], R_nb = Rz(psi) Ry(theta) Rx(phi) maps body (FRD)
// vectors to NED, and T(Theta) maps body rates to Euler-angle rates.
#pragma once

#include "core/types.h"

namespace brisa {

/// Skew-symmetric matrix S(a) with S(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  return s;
}

/// R_nb(Theta) = Rz(psi) Ry(theta) Rx(phi) (Fossen 2021, Ch. 2).
Mat3 rzyx(double phi, double theta, double psi);

/// T(Theta) with Theta_dot = T(Theta) omega_b (Fossen 2021, Ch. 2).
/// Singular at theta = +-90 deg; callers keep |theta| away from it.
Mat3 tzyx(double phi, double theta);

/// Rotation matrix and Euler-rate map together, from fast sines and cosines
/// (core/fast_trig.h, |error| < 1e-15): the physics hot path.
struct Attitude {
  Mat3 R;  ///< body -> NED
  Mat3 T;  ///< body rates -> Euler rates
};
Attitude attitude(double phi, double theta, double psi);

}  // namespace brisa
