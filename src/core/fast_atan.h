// Branch-free atan2 for the physics hot path. Reduction (Abramowitz &
// Stegun 4.4.8 / 4.4.34): t = min/max in [0, 1], then atan t = pi/4 +
// atan((t - 1)/(t + 1)) when t > tan(pi/8), leaving |x| <= tan(pi/8); there
// atan x = x + x z P(z), z = x^2, P of degree 7 fitted by us at Chebyshev
// nodes (scripts/fit_atan.py; error 4.1e-14 rad). The octant's offset and
// sign are folded into the last FMA: the foils' angle of attack sits on the
// force evaluation's critical path. |error| < 1e-13 rad against std::atan2
// (tests/core/fast_atan_test.cc).
#pragma once

#include <cmath>
#include <numbers>

#include "core/fast_trig.h"  // Double4

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

/// (atan x - x) / (x z) for z = x^2 <= tan^2(pi/8): the polynomial P(z) in
/// Estrin's scheme; T is double or Double4.
template <class T>
inline T atan_tail(const T& z) {
  constexpr double c0 = -0x1.5555555552617p-2, c1 = 0x1.999999885ec7fp-3, c2 = -0x1.249240dabc69ep-3,
                   c3 = 0x1.c71963926d8dep-4, c4 = -0x1.7415b658a5a9fp-4, c5 = 0x1.377e1bae7bed4p-4,
                   c6 = -0x1.edc1cc88dd692p-5, c7 = 0x1.0dfb68d0231a4p-5;
  const T z2 = z * z, z4 = z2 * z2;
  return ((c0 + c1 * z) + z2 * (c2 + c3 * z)) + z4 * ((c4 + c5 * z) + z2 * (c6 + c7 * z));
}

/// atan2(y, x) for y >= 0 (a foil's angle of attack, 0..pi) on four lanes
/// (T = Double4) or one; 0 where x = y = 0. With theta = atan(lo/hi) in
/// [0, pi/4] the result is B + S theta, S = +-1 and B a multiple of pi/4
/// from the octant (y > |x|: pi/2 - theta; x < 0: pi - that). For |x|, y up
/// to 2^1022 (lo + hi must stay finite; the foils' flows are far below).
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
  const T t = num / (hi == 0.0 ? 1.0 : den);  // theta = (big ? pi/4 : 0) + atan t
  // octant: steep = y > |x| gives pi/2 - theta, x < 0 then pi - (that)
  const auto steep = y > ax;
  const auto left = x < 0.0;
  const T s1 = steep ? -1.0 : 1.0;
  const T b1 = steep ? 0.5 * kPi : 0.0;
  const T s = left ? -s1 : s1;
  const T b = (left ? kPi - b1 : b1) + (big ? s * (0.25 * kPi) : 0.0);
  const T st = s * t;
  return fma_lanes(st * (t * t), atan_tail(t * t), st + b);  // b + s (t + t z P(z))
}

/// atan2(y, x) in (-pi, pi]; atan2(0, 0) = 0; the same bits as
/// fast_atan2_upper(|y|, x), negated for y < 0 (both scaled by 1/4 first
/// when either is above 2^1020).
inline double fast_atan2(double y, double x) {
  if (std::abs(x) > 0x1p1020 || std::abs(y) > 0x1p1020) {  // keep lo + hi finite: a quarter of each (exact)
    x *= 0x1p-2;
    y *= 0x1p-2;
  }
  const double a = fast_atan2_upper(std::abs(y), x);
  return y < 0.0 ? -a : a;
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
