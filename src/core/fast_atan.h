// Branch-light atan2 for the physics hot path. Reduction (Abramowitz &
// Stegun 4.4.8 / 4.4.34): t = min/max in [0, 1], then atan t = pi/4 +
// atan((t - 1)/(t + 1)) when t > tan(pi/8), leaving |x| <= tan(pi/8) for
// the Taylor series of atan to degree 25 (truncation < 4e-12 rad).
// Accuracy: |error| < 1e-11 rad (tests/core/fast_atan_test.cc).
#pragma once

#include <cmath>
#include <numbers>

namespace brisa {

/// atan(x) for |x| <= tan(pi/8) = 0.41421 (Taylor series, Horner in x^2).
inline double atan_small(double x) {
  const double z = x * x;
  double p = 1.0 / 25.0;
  p = p * -z + 1.0 / 23.0;
  p = p * -z + 1.0 / 21.0;
  p = p * -z + 1.0 / 19.0;
  p = p * -z + 1.0 / 17.0;
  p = p * -z + 1.0 / 15.0;
  p = p * -z + 1.0 / 13.0;
  p = p * -z + 1.0 / 11.0;
  p = p * -z + 1.0 / 9.0;
  p = p * -z + 1.0 / 7.0;
  p = p * -z + 1.0 / 5.0;
  p = p * -z + 1.0 / 3.0;
  p = p * -z + 1.0;
  return x * p;
}

/// atan2(y, x) in (-pi, pi]; atan2(0, 0) = 0.
inline double fast_atan2(double y, double x) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTanPi8 = 0.41421356237309504880;
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = ax > ay ? ax : ay;
  const double lo = ax > ay ? ay : ax;
  if (hi == 0.0) return 0.0;
  const double t = lo / hi;  // [0, 1]
  double a;
  if (t > kTanPi8) {
    a = 0.25 * kPi + atan_small((t - 1.0) / (t + 1.0));
  } else {
    a = atan_small(t);
  }
  if (ay > ax) a = 0.5 * kPi - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

}  // namespace brisa
