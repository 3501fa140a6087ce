// Immersed area of a hull strip's half-disc (paper §4.1, Fig. 9) as a
// polynomial: A/R^2 at immersion ratio u = h/R is acos(1 - u) - (1 - u)
// sqrt(2u - u^2) = sqrt(u) u Q(u), Q of degree 15 fitted by us at the
// Chebyshev nodes of [0, 1] (scripts/fit_segment_area.py; error < 1.3e-15
// against the exact area, with or without FMA contraction). Branch-free, on
// doubles or Double4 lanes (four strips at once in the physics step), the
// same operations per lane.
#pragma once

#include "core/fast_trig.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

/// A/R^2 of the circular segment immersed to h = u R; u is clamped to
/// [0, 1] (NaN to 0): 0 when dry, the half disc's pi/2 (2 ulp above it) from
/// u = 1 on.
template <class T>
inline T segment_area_ratio(T u) {
  u = u > 0.0 ? u : 0.0;
  u = u < 1.0 ? u : 1.0;
  // Q(u) = c0 + c1 u + ... + c15 u^15 in Estrin's scheme (a short dependency chain)
  const T u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const T p0 = 0x1.e2b7dddfefa68p+0 + -0x1.21a1851ff70dep-2 * u;
  const T p1 = -0x1.9dc22bdff2159p-6 + -0x1.41cfeba16235bp-8 * u;
  const T p2 = -0x1.491f9fd2fff39p-10 + -0x1.85fe7e8194cb4p-12 * u;
  const T p3 = -0x1.f7f0c100c7bf4p-14 + -0x1.7acd399f911cap-15 * u;
  const T p4 = -0x1.2355795dec531p-18 + -0x1.0b476b45447edp-15 * u;
  const T p5 = 0x1.6a45576387ba2p-15 + -0x1.e417d30e49af1p-15 * u;
  const T p6 = 0x1.a0fee8ba49fb6p-15 + -0x1.f40d16f579930p-16 * u;
  const T p7 = 0x1.657411cecaa4dp-17 + -0x1.f2cd0fa300e8bp-20 * u;
  const T q = ((p0 + u2 * p1) + u4 * (p2 + u2 * p3)) + u8 * ((p4 + u2 * p5) + u4 * (p6 + u2 * p7));
  return (sqrt4(u) * u) * q;
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
