// x^a for x > 0 on doubles or Double4 lanes, as exp(a ln x): the wind-shear
// profile (V(h) = V_ref (h / h_ref)^alpha) of four boats at once in the
// batched step. ln: x = 2^e m, m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s)
// with s = (m - 1)/(m + 1) (|s| <= 0.172, series to s^23); exp: y = n ln 2
// + r, |r| <= ln(2)/2, Taylor series to r^13, times 2^n; both series in
// Estrin's scheme (short dependency chains: the step waits on the shear
// factor), the leading terms added last. Relative error against a quad-
// precision pow of the same inputs (a review's sweep, 1e6 samples per band):
// 4.2e-16 for |a ln x| <= 1, 1.9e-15 to 5, 3.6e-15 to 10, 2.5e-13 to 700,
// dominated by the rounding of a ln x (the exp of the rounded product is
// within 1.6e-16); 3.5e-16 over the wind profile's range (h / h_ref
// 0.005-100, a 0.05-0.95; the Horner form gave 3.0e-16; tests/core/
// lane_pow_test.cc bounds it at 1e-15). The same bits per lane for
// double and Double4 (every FMA spelled out). The exp is fast_exp's method
// (core/fast_trig.h) on any lane type, with FMAs; fast_exp stays
// double-only, the wave field's bits.
#pragma once

#include <bit>
#include <cstdint>

#include "core/fast_trig.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

namespace fast_pow_detail {

inline constexpr double kLn2Hi = 0x1.62e42fefa3800p-1;  // ln 2, first 42 bits
inline constexpr double kLn2Lo = 0x1.ef35793c76730p-45;
inline constexpr double kSqrt2 = 1.41421356237309504880;

// 1/k!, k = 0..13
constexpr double inverse_factorial(int k) {
  double f = 1.0;
  for (int i = 2; i <= k; ++i) f *= i;
  return 1.0 / f;
}

}  // namespace fast_pow_detail

/// ln x for normal x > 0.
template <class T>
[[gnu::always_inline]] inline T lane_log(const T& x) {
  using namespace fast_pow_detail;
  using U = typename fast_trig_detail::BitsOf<T>::type;
  const U bits = std::bit_cast<U>(x);
  // m in [1, 2), then into [sqrt(1/2), sqrt(2)) with the exponent adjusted
  const T m1 = std::bit_cast<T>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  // the biased exponent as a double (it fits the mantissa of 2^52), unbiased
  T e = std::bit_cast<T>((bits >> 52) | 0x4330000000000000ULL) - (0x1p52 + 1023.0);
  const auto big = m1 > kSqrt2;
  const T m = big ? m1 * 0.5 : m1;
  e = big ? e + 1.0 : e;
  const T s = (m - 1.0) / (m + 1.0);
  const T z = s * s;
  // ln m = 2s (1 + z/3 + z^2/5 + ... + z^11/23) = 2s + 2s z P(z), P in Estrin's
  // scheme (a short dependency chain); 2s added last, so P's rounding is scaled by z
  const T z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const auto pair = [&z](int k) {  // z^k / (2k + 3) + z^(k+1) / (2k + 5), over z^k
    return fma_lanes(z, lane_splat<T>(1.0 / (2 * k + 5)), lane_splat<T>(1.0 / (2 * k + 3)));
  };
  const T q0 = fma_lanes(z2, pair(2), pair(0)), q1 = fma_lanes(z2, pair(6), pair(4));
  const T q2 = fma_lanes(z2, lane_splat<T>(1.0 / 23.0), pair(8));
  const T p = fma_lanes(z8, q2, fma_lanes(z4, q1, q0));
  const T two_s = s + s;
  return fma_lanes(e, lane_splat<T>(kLn2Hi), fma_lanes(e, lane_splat<T>(kLn2Lo), fma_lanes(two_s * z, p, two_s)));
}

/// exp y for |y| <= 700.
template <class T>
[[gnu::always_inline]] inline T lane_exp(const T& y) {
  using namespace fast_pow_detail;
  using U = typename fast_trig_detail::BitsOf<T>::type;
  const T rounded = fma_lanes(y, lane_splat<T>(fast_trig_detail::kLog2e), lane_splat<T>(fast_trig_detail::kRoundMagic));
  const T n = rounded - fast_trig_detail::kRoundMagic;  // nearest integer to y / ln 2
  const T r = fma_lanes(0.0 - n, lane_splat<T>(kLn2Lo), fma_lanes(0.0 - n, lane_splat<T>(kLn2Hi), y));
  // e^r = 1 + r + r^2 (1/2! + r/3! + ... + r^11/13!), the bracket in Estrin's scheme
  const T r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const auto pair = [&r](int k) {  // 1/k! + r/(k+1)!
    return fma_lanes(r, lane_splat<T>(inverse_factorial(k + 1)), lane_splat<T>(inverse_factorial(k)));
  };
  const T q0 = fma_lanes(r2, pair(4), pair(2)), q1 = fma_lanes(r2, pair(8), pair(6));
  const T q2 = fma_lanes(r2, pair(12), pair(10));
  const T p = fma_lanes(r2, fma_lanes(r8, q2, fma_lanes(r4, q1, q0)), r) + 1.0;
  // 2^n from the low bits of `rounded` (n in two's complement there)
  const U scale = (std::bit_cast<U>(rounded) + 1023u) << 52;
  return p * std::bit_cast<T>(scale);
}

/// x^a for x > 0 (normal), |a ln x| <= 700.
template <class T>
[[gnu::always_inline]] inline T lane_pow(const T& x, const T& a) {
  return lane_exp(a * lane_log(x));
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
