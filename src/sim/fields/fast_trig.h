// Fast, branch-free sine/cosine and exponential for doubles, written so that
// GCC vectorises loops that call them (no branches, no tables, no globals
// beyond constexpr). Used by every loop over wave components.
//
// fast_sincos: Cody & Waite (1980) argument reduction by pi/2 with a
// three-part constant (33 + 33 + 53 bits: n*hi and n*mid are exact for
// |n| < 2^20), then polynomials on |r| <= pi/4 fitted by us (Chebyshev fit in
// 60-digit arithmetic, mpmath.chebyfit; fit error 2e-17 / 1e-18), evaluated
// with Estrin's scheme for a short dependency chain. Accuracy: |error| <
// 4e-16 for |x| <= 1.6e6 rad (tests/sim/fields/waves_test.cc, FastTrig*).
// Beyond that the reduction loses exactness gradually; NaN/inf give NaN.
//
// fast_rsqrt: Newton iteration, see below.
//
// fast_exp: same reduction by ln 2, Taylor polynomial of degree 13 on
// |r| <= ln2/2, scaling by 2^n through the exponent bits; relative error
// < 1e-15 on [-708, 709], argument clamped to that range.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace brisa {

struct SinCos {
  double sin;
  double cos;
};

namespace fast_trig_detail {

inline constexpr double kRoundMagic = 0x1.8p52;  // x + magic - magic = nearest integer (|x| < 2^51)

inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
inline constexpr double kPio2Hi = 0x1.921fb544p+0;       // pi/2, first 33 bits
inline constexpr double kPio2Mid = 0x1.0b4611a6p-34;     // next 33 bits
inline constexpr double kPio2Lo = 0x1.3198a2e037073p-69;  // remainder

// sin r = r + r z (S0 + S1 z + ... + S5 z^5), z = r^2, |r| <= 0.7854.
inline constexpr double kS0 = -0x1.5555555555555p-3;
inline constexpr double kS1 = 0x1.1111111110bb2p-7;
inline constexpr double kS2 = -0x1.a01a019e83a8fp-13;
inline constexpr double kS3 = 0x1.71de3796878b1p-19;
inline constexpr double kS4 = -0x1.ae600b00160cap-26;
inline constexpr double kS5 = 0x1.5e0b190695154p-33;
// cos r = 1 - z/2 + z^2 (C0 + C1 z + ... + C5 z^5).
inline constexpr double kC0 = 0x1.5555555555555p-5;
inline constexpr double kC1 = -0x1.6c16c16c16967p-10;
inline constexpr double kC2 = 0x1.a01a019f4eaf1p-16;
inline constexpr double kC3 = -0x1.27e4fa17d8c71p-22;
inline constexpr double kC4 = 0x1.1eeb68e7eb073p-29;
inline constexpr double kC5 = -0x1.907da2754caa9p-37;

inline constexpr double kLog2e = 0x1.71547652b82fep+0;
inline constexpr double kLn2Hi = 0x1.62e42fefa3800p-1;  // ln 2, first 42 bits
inline constexpr double kLn2Lo = 0x1.ef35793c76730p-45;  // remainder

}  // namespace fast_trig_detail

/// sin(x) and cos(x), |error| < 4e-16 for |x| <= 1.6e6.
inline SinCos fast_sincos(double x) {
  using namespace fast_trig_detail;
  const double n = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;  // nearest quadrant count
  const double r = ((x - n * kPio2Hi) - n * kPio2Mid) - n * kPio2Lo;
  const double z = r * r;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double ps = ((kS0 + kS1 * z) + z2 * (kS2 + kS3 * z)) + z4 * (kS4 + kS5 * z);
  const double pc = ((kC0 + kC1 * z) + z2 * (kC2 + kC3 * z)) + z4 * (kC4 + kC5 * z);
  const double sr = r + (r * z) * ps;
  const double cr = (1.0 - 0.5 * z) + z2 * pc;
  // Quadrant n mod 4 = 0,1,2,3: (sin, cos) = (sr,cr), (cr,-sr), (-sr,-cr), (-cr,sr).
  // m = n - 4 round(n/4) lies in {-2,...,2} (-1 = quadrant 3, +-2 = quadrant 2);
  // no floor(): GCC does not vectorise it without -fno-trapping-math.
  const double m = n - 4.0 * ((0.25 * n + kRoundMagic) - kRoundMagic);
  const bool odd = std::abs(m) == 1.0;
  const bool sin_neg = (m > 1.5) | (m < -0.5);
  const bool cos_neg = (m > 0.5) | (m < -1.5);
  const double s = odd ? cr : sr;
  const double c = odd ? sr : cr;
  return {sin_neg ? -s : s, cos_neg ? -c : c};
}

inline double fast_sin(double x) { return fast_sincos(x).sin; }
inline double fast_cos(double x) { return fast_sincos(x).cos; }

/// e^x, relative error < 1e-15 on [-708, 709]; x is clamped to that range
/// (the result saturates at 3.3e-308 / 8.2e307, NaN stays NaN).
inline double fast_exp(double x) {
  using namespace fast_trig_detail;
  // Clamp by arithmetic on 0/1 flags: a plain "x < lo ? lo : x" lets GCC thread
  // the constant through the polynomial, and the branches no longer vectorise.
  x = x + static_cast<double>(x < -708.0) * (-708.0 - x);
  x = x + static_cast<double>(x > 709.0) * (709.0 - x);
  const double nm = x * kLog2e + kRoundMagic;  // low mantissa bits hold n
  const double n = nm - kRoundMagic;
  const double r = (x - n * kLn2Hi) - n * kLn2Lo;  // |r| <= ln2/2
  // Taylor series of e^r to degree 13 (remainder < 2e-17), Estrin form.
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  const double p01 = 1.0 + r;
  const double p23 = 1.0 / 2 + r * (1.0 / 6);
  const double p45 = 1.0 / 24 + r * (1.0 / 120);
  const double p67 = 1.0 / 720 + r * (1.0 / 5040);
  const double p89 = 1.0 / 40320 + r * (1.0 / 362880);
  const double p1011 = 1.0 / 3628800 + r * (1.0 / 39916800);
  const double p1213 = 1.0 / 479001600 + r * (1.0 / 6227020800);
  const double lo = (p01 + r2 * p23) + r4 * (p45 + r2 * p67);
  const double hi = (p89 + r2 * p1011) + r4 * p1213;
  const double e = lo + r8 * hi;
  // 2^n: n sits in the low bits of nm (two's complement); add the bias, shift into the exponent.
  const std::uint64_t bits = (std::bit_cast<std::uint64_t>(nm) + 1023u) << 52;
  return e * std::bit_cast<double>(bits);
}

/// 1/sqrt(x) for normal x > 0 (x = 0 gives a large finite value, so 0 * result
/// = 0): bit-level first guess (Lomont 2003 style constant for doubles) and
/// three Newton steps, relative error < 1e-15. Branch-free and vectorisable,
/// unlike std::sqrt, which keeps an errno branch unless -fno-math-errno.
inline double fast_rsqrt(double x) {
  double y = std::bit_cast<double>(0x5fe6eb50c7b537a9ULL - (std::bit_cast<std::uint64_t>(x) >> 1));
  const double h = 0.5 * x;
  y = y * (1.5 - h * y * y);
  y = y * (1.5 - h * y * y);
  y = y * (1.5 - h * y * y);
  return y;
}

}  // namespace brisa
