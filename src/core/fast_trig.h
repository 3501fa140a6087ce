// Fast, branch-free sine/cosine, exponential and 1/sqrt for doubles, written
// so that GCC vectorises the loops that call them (-O2/-O3 -mavx2: no
// branches, no tables, no globals beyond constexpr, no libm calls). Used by
// every loop over wave components (waves.cc).
//
// Sine/cosine: reduce to r in [-pi/4, pi/4] plus a quadrant, then
// polynomials fitted by us (Chebyshev fit in 50-digit arithmetic,
// mpmath.chebyfit; fit error 1e-17 for sin, 8e-16 for cos), evaluated with
// Estrin's scheme for a short dependency chain; the quadrant comes from the
// low mantissa bits of the rounding sum (integer ops, no floor()).
//  - fast_sincos(x), x in radians: Cody & Waite (1980) reduction with a
//    three-part pi/2 (33 + 33 + 53 bits: n*hi and n*mid are exact for
//    |n| < 2^20). |error| < 1e-15 for |x| <= 1.6e6; beyond that the
//    reduction loses exactness gradually (6.6e-10 at 1e7 without FMA), and
//    past about 7e15 the result is wrong (the quadrant count no longer
//    fits the rounding trick): a hard limit; callers wrap their angles.
//    NaN/inf give NaN.
//  - fast_sincos_quarter_turns(u) = sincos(pi/2 u): the reduction u - round(u)
//    is exact, so it is shorter; callers that build the phase from pre-scaled
//    coefficients (waves.cc) skip the Cody-Waite step.
// fast_exp: reduction by ln 2, Taylor polynomial of degree 13, scaling by 2^n
// through the exponent bits. fast_rsqrt: bit-level guess + Newton steps.
#pragma once

#include <bit>
#include <cstdint>
#include <type_traits>

// Double4 is internal to inline code of one build: without AVX, GCC's
// "AVX vector argument without AVX enabled changes the ABI" note is moot.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace brisa {

/// Four doubles in one AVX register (GCC/Clang vector extension; two SSE
/// registers without AVX). The sine/cosine kernels accept it as well as double.
using Double4 = double __attribute__((vector_size(4 * sizeof(double))));
/// Four int32 lanes: table indices of Double4 lanes (__builtin_convertvector truncates).
using Int4 = std::int32_t __attribute__((vector_size(4 * sizeof(std::int32_t))));

/// Lane access for code written once for double (one lane) and Double4.
inline double lane_get(double x, int) { return x; }
inline double lane_get(const Double4& x, int j) { return x[j]; }
inline void lane_set(double& x, int, double v) { x = v; }
inline void lane_set(Double4& x, int j, double v) { x[j] = v; }
/// Truncation to table indices (int, or Int4 lanes), and back.
inline int lane_index(double x) { return static_cast<int>(x); }
inline Int4 lane_index(const Double4& x) { return __builtin_convertvector(x, Int4); }
inline int lane_index_get(int i, int) { return i; }
inline int lane_index_get(const Int4& i, int j) { return i[j]; }
inline double lane_real(int i) { return static_cast<double>(i); }
inline Double4 lane_real(const Int4& i) { return __builtin_convertvector(i, Double4); }
/// x in every lane of T.
template <class T>
inline T lane_splat(double x) {
  if constexpr (std::is_same_v<T, double>)
    return x;
  else
    return T{x, x, x, x};
}
template <class T>
inline constexpr int kLanesOf = 1;
template <>
inline constexpr int kLanesOf<Double4> = 4;

template <class T>
struct SinCosOf {
  T sin;
  T cos;
};
using SinCos = SinCosOf<double>;

namespace fast_trig_detail {

using Uint4 = std::uint64_t __attribute__((vector_size(4 * sizeof(std::uint64_t))));
template <class T>
struct BitsOf;
template <>
struct BitsOf<double> {
  using type = std::uint64_t;
};
template <>
struct BitsOf<Double4> {
  using type = Uint4;
};

inline constexpr double kRoundMagic = 0x1.8p52;  // (x + magic) - magic = nearest integer, |x| < 2^51

inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
inline constexpr double kPio2 = 0x1.921fb54442d18p+0;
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
// cos r = 1 - z/2 + z^2 (C0 + C1 z + ... + C4 z^4).
inline constexpr double kC0 = 0x1.5555555555437p-5;
inline constexpr double kC1 = -0x1.6c16c16b614eep-10;
inline constexpr double kC2 = 0x1.a019ff53a485cp-16;
inline constexpr double kC3 = -0x1.27e25f4a1c6f4p-22;
inline constexpr double kC4 = 0x1.1c81c295f2a13p-29;

// Quarter-turn kernel, f in [-1/2, 1/2]: sin(pi/2 f) = f (Q0 + Q1 z + ... + Q6 z^6),
// cos(pi/2 f) = 1 + z (P1 + P2 z + ... + P6 z^5), z = f^2 (fit errors 3e-18 / 2e-16).
inline constexpr double kQS0 = 0x1.921fb54442d18p+0;
inline constexpr double kQS1 = -0x1.4abbce625be41p-1;
inline constexpr double kQS2 = 0x1.466bc677587e6p-4;
inline constexpr double kQS3 = -0x1.32d2cce2e45acp-8;
inline constexpr double kQS4 = 0x1.50782fd8a398ep-13;
inline constexpr double kQS5 = -0x1.e3007048c4be0p-19;
inline constexpr double kQS6 = 0x1.e3f30116690b2p-25;
inline constexpr double kQC1 = -0x1.3bd3cc9be45dbp+0;
inline constexpr double kQC2 = 0x1.03c1f081b4b6cp-2;
inline constexpr double kQC3 = -0x1.55d3c7e1002f9p-6;
inline constexpr double kQC4 = 0x1.e1f500921129cp-11;
inline constexpr double kQC5 = -0x1.a6cc31a3f6d8cp-16;
inline constexpr double kQC6 = 0x1.f4b4b12c513a0p-22;

inline constexpr double kLog2e = 0x1.71547652b82fep+0;
inline constexpr double kLn2Hi = 0x1.62e42fefa3800p-1;  // ln 2, first 42 bits
inline constexpr double kLn2Lo = 0x1.ef35793c76730p-45;  // remainder

// Applies the quadrant q = n mod 4 to sin/cos (sr, cr) of the remainder:
// (sin, cos) = (sr,cr), (cr,-sr), (-sr,-cr), (-cr,sr) for q = 0..3. `rounded`
// is the rounding sum x + magic whose low mantissa bits hold n (two's complement).
template <class T>
inline SinCosOf<T> apply_quadrant(const T& sr, const T& cr, const T& rounded) {
  using U = typename BitsOf<T>::type;
  const U q = std::bit_cast<U>(rounded);
  const auto odd = (q & 1u) != 0u;  // bool, or a lane mask for Double4
  const T s = odd ? cr : sr;
  const T c = odd ? sr : cr;
  const U sin_sign = (q & 2u) << 62;
  const U cos_sign = ((q + 1u) & 2u) << 62;
  return {std::bit_cast<T>(std::bit_cast<U>(s) ^ sin_sign), std::bit_cast<T>(std::bit_cast<U>(c) ^ cos_sign)};
}

// sin/cos of r + n pi/2, |r| <= pi/4 [rad].
template <class T>
inline SinCosOf<T> sincos_reduced(const T& r, const T& rounded) {
  const T z = r * r;
  const T z2 = z * z;
  const T z4 = z2 * z2;
  const T ps = ((kS0 + kS1 * z) + z2 * (kS2 + kS3 * z)) + z4 * (kS4 + kS5 * z);
  const T pc = ((kC0 + kC1 * z) + z2 * (kC2 + kC3 * z)) + z4 * kC4;
  return apply_quadrant<T>(r + (r * z) * ps, (1.0 - 0.5 * z) + z2 * pc, rounded);
}

// sin/cos of (f + n) pi/2, |f| <= 1/2 [quarter turns]: no multiplication by
// pi/2 and a balanced Estrin tree (depth 6 after z) for the short critical path.
template <class T>
inline SinCosOf<T> sincos_reduced_quarter(const T& f, const T& rounded) {
  const T z = f * f;
  const T z2 = z * z;
  const T z4 = z2 * z2;
  const T ps = ((kQS0 + kQS1 * z) + z2 * (kQS2 + kQS3 * z)) + z4 * ((kQS4 + kQS5 * z) + z2 * kQS6);
  const T pc = ((1.0 + kQC1 * z) + z2 * (kQC2 + kQC3 * z)) + z4 * ((kQC4 + kQC5 * z) + z2 * kQC6);
  return apply_quadrant<T>(f * ps, pc, rounded);
}

}  // namespace fast_trig_detail

/// sin(x) and cos(x), x in radians; |error| < 1e-15 for |x| <= 1.6e6. T is
/// double or Double4 (four angles at once).
template <class T>
inline SinCosOf<T> fast_sincos(const T& x) {
  using namespace fast_trig_detail;
  const T rounded = x * kTwoOverPi + kRoundMagic;
  const T n = rounded - kRoundMagic;  // nearest quadrant count
  const T r = ((x - n * kPio2Hi) - n * kPio2Mid) - n * kPio2Lo;
  return sincos_reduced<T>(r, rounded);
}

/// sin(pi/2 u) and cos(pi/2 u): the angle in quarter turns (|u| < 2^51);
/// |error| < 1e-15 relative to the exact value for the double u. T is
/// double or Double4 (four angles at once, the same bits per lane).
template <class T>
inline SinCosOf<T> fast_sincos_quarter_turns(const T& u) {
  using namespace fast_trig_detail;
  const T rounded = u + kRoundMagic;
  const T n = rounded - kRoundMagic;
  return sincos_reduced_quarter<T>(u - n, rounded);  // u - n is exact (Sterbenz)
}

/// Square roots of four lanes (IEEE, as std::sqrt per lane).
inline Double4 sqrt4(const Double4& x) {
#if defined(__AVX__) && !defined(__clang__)
  return __builtin_ia32_sqrtpd256(x);
#else
  Double4 r;
  for (int j = 0; j < 4; ++j) r[j] = __builtin_sqrt(x[j]);
  return r;
#endif
}
/// sqrt4's one-lane form.
inline double sqrt4(double x) { return __builtin_sqrt(x); }
/// a b + c rounded once, per lane (FMA).
inline double fma_lanes(double a, double b, double c) { return __builtin_fma(a, b, c); }
inline Double4 fma_lanes(const Double4& a, const Double4& b, const Double4& c) {
#if defined(__FMA__) && !defined(__clang__)
  return __builtin_ia32_vfmaddpd256(a, b, c);
#else
  Double4 r;
  for (int j = 0; j < 4; ++j) r[j] = __builtin_fma(a[j], b[j], c[j]);
  return r;
#endif
}

inline double fast_sin(double x) { return fast_sincos(x).sin; }
inline double fast_cos(double x) { return fast_sincos(x).cos; }

/// e^x, relative error < 1e-15 on [-708, 709]; a finite x is clamped to that
/// range (the result saturates at 3.3e-308 / 8.2e307); NaN and +-inf give NaN.
inline double fast_exp(double x) {
  using namespace fast_trig_detail;
  // Clamp by arithmetic on 0/1 flags: a plain "x < lo ? lo : x" lets GCC thread
  // the constant through the polynomial, and the branches no longer vectorise.
  x = x + static_cast<double>(x < -708.0) * (-708.0 - x);
  x = x + static_cast<double>(x > 709.0) * (709.0 - x);
  const double rounded = x * kLog2e + kRoundMagic;  // low mantissa bits hold n
  const double n = rounded - kRoundMagic;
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
  // 2^n: add the exponent bias to n (low bits of `rounded`) and shift it into place.
  const std::uint64_t bits = (std::bit_cast<std::uint64_t>(rounded) + 1023u) << 52;
  return e * std::bit_cast<double>(bits);
}

/// 1/sqrt(x) for normal x > 0 (x = 0 gives a large finite value, so 0 * result
/// = 0): bit-level first guess (Lomont 2003 style constant for doubles) and
/// four Newton steps, relative error < 1e-15. Branch-free and vectorisable,
/// unlike std::sqrt, which keeps an errno branch unless -fno-math-errno.
inline double fast_rsqrt(double x) {
  double y = std::bit_cast<double>(0x5fe6eb50c7b537a9ULL - (std::bit_cast<std::uint64_t>(x) >> 1));
  const double h = 0.5 * x;
  // Relative error 3.4e-2 -> 2e-3, 5e-6, 3e-11, 1e-16 (written out: no inner loop for the vectoriser).
  y = y * (1.5 - h * y * y);
  y = y * (1.5 - h * y * y);
  y = y * (1.5 - h * y * y);
  return y * (1.5 - h * y * y);
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
