// Branch-light atan2 for the physics hot path. Reduction (Abramowitz &
// Stegun 4.4.8 / 4.4.34): t = min/max in [0, 1], then atan t = pi/4 +
// atan((t - 1)/(t + 1)) when t > tan(pi/8), leaving |x| <= tan(pi/8) for
// the Taylor series of atan to degree 25 (truncation < 4e-12 rad).
// Accuracy: |error| < 1e-11 rad (tests/core/fast_atan_test.cc).
#pragma once

#include <cmath>
#include <numbers>

#include "core/fast_trig.h"  // Double4

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

/// atan(x) for |x| <= tan(pi/8) = 0.41421: Taylor series
/// x sum_k (-z)^k / (2k + 1), z = x^2, k = 0..12, in Estrin's form (a short
/// dependency chain); T is double or Double4.
template <class T>
inline T atan_small(const T& x) {
  const T y = -(x * x);  // -z
  const T y2 = y * y, y4 = y2 * y2, y8 = y4 * y4;
  const T p01 = 1.0 + y * (1.0 / 3.0), p23 = 1.0 / 5.0 + y * (1.0 / 7.0);
  const T p45 = 1.0 / 9.0 + y * (1.0 / 11.0), p67 = 1.0 / 13.0 + y * (1.0 / 15.0);
  const T p89 = 1.0 / 17.0 + y * (1.0 / 19.0), p1011 = 1.0 / 21.0 + y * (1.0 / 23.0);
  const T lo = (p01 + y2 * p23) + y4 * (p45 + y2 * p67);
  const T hi = (p89 + y2 * p1011) + y4 * (1.0 / 25.0);
  return x * (lo + y8 * hi);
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

/// fast_atan2 on four lanes (T = Double4) or one, y >= 0 (a foil's angle of
/// attack in 0..pi): the same reduction and series without branches; 0 where
/// x = y = 0.
template <class T>
inline T fast_atan2_upper(const T& y, const T& x) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTanPi8 = 0.41421356237309504880;
  const T ax = x < 0.0 ? -x : x;
  const T hi = ax > y ? ax : y;
  const T lo = ax > y ? y : ax;
  const auto big = lo > kTanPi8 * hi;  // t = lo/hi > tan(pi/8): (t - 1)/(t + 1) = (lo - hi)/(lo + hi)
  const T num = big ? lo - hi : lo;
  const T den = big ? lo + hi : hi;
  const T t = num / (hi == 0.0 ? 1.0 : den);
  T a = atan_small(t) + (big ? 0.25 * kPi : 0.0);
  a = y > ax ? 0.5 * kPi - a : a;
  return x < 0.0 ? kPi - a : a;
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
