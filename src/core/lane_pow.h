// x^a for x > 0 on doubles or Double4 lanes, as exp(a ln x): the wind-shear
// profile (V(h) = V_ref (h / h_ref)^alpha) of four boats at once in the
// batched step. ln: x = 2^e m, m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s)
// with s = (m - 1)/(m + 1) (|s| <= 0.172, series to s^23); exp: y = n ln 2
// + r, |r| <= ln(2)/2, Taylor series to r^13, times 2^n. Relative error
// about 4e-16 + 1.1e-16 |a ln x| (a ln x is rounded before the exp): below
// 1e-15 for |a ln x| <= 5 (the wind profile's is < 1; tests/core/
// lane_pow_test.cc), 4e-15 at 10, 3e-13 at 700 (review sweep); the same
// bits per lane for double and Double4 (with the FMAs spelled out). The exp
// is fast_exp's method (core/fast_trig.h) in Horner form on any lane type;
// fast_exp stays double-only and Estrin-shaped, the wave field's bits.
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
  T p = lane_splat<T>(1.0 / 23.0);
  for (int k = 10; k >= 0; --k) p = fma_lanes(p, z, lane_splat<T>(1.0 / (2 * k + 1)));
  const T two_s = s + s;
  return fma_lanes(e, lane_splat<T>(kLn2Hi), fma_lanes(two_s, p, e * kLn2Lo));
}

/// exp y for |y| <= 700.
template <class T>
[[gnu::always_inline]] inline T lane_exp(const T& y) {
  using namespace fast_pow_detail;
  using U = typename fast_trig_detail::BitsOf<T>::type;
  const T rounded = fma_lanes(y, lane_splat<T>(fast_trig_detail::kLog2e), lane_splat<T>(fast_trig_detail::kRoundMagic));
  const T n = rounded - fast_trig_detail::kRoundMagic;  // nearest integer to y / ln 2
  const T r = fma_lanes(0.0 - n, lane_splat<T>(kLn2Lo), fma_lanes(0.0 - n, lane_splat<T>(kLn2Hi), y));
  T p = lane_splat<T>(inverse_factorial(13));
  for (int k = 12; k >= 0; --k) p = fma_lanes(p, r, lane_splat<T>(inverse_factorial(k)));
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
