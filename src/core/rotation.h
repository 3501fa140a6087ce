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

/// rzyx from the sines and cosines of the three angles.
inline Mat3 rzyx_from(double cphi, double sphi, double cth, double sth, double cpsi, double spsi) {
  Mat3 r;
  r << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,
       spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
       -sth, cth * sphi, cth * cphi;
  return r;
}

/// tzyx from the sines and cosines of roll and pitch.
inline Mat3 tzyx_from(double cphi, double sphi, double cth, double sth) {
  Mat3 t;
  t << 1.0, sphi * sth / cth, cphi * sth / cth,
       0.0, cphi, -sphi,
       0.0, sphi / cth, cphi / cth;
  return t;
}

/// Theta_dot = T(Theta) omega written out, one division (Fossen 2021, Ch. 2):
/// [p + (q sphi + r cphi) tan theta;  q cphi - r sphi;  (q sphi + r cphi) / cos theta].
inline Vec3 euler_rates(double cphi, double sphi, double cth, double sth, const Vec3& omega) {
  const double a = omega.y() * sphi + omega.z() * cphi;
  const double b = a / cth;
  return {omega.x() + b * sth, omega.y() * cphi - omega.z() * sphi, b};
}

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
