// Horizontal sums of Double4, four at a time. One sum of a vector's lanes
// costs about four instructions (extract, add, shuffle, add); four of them
// transposed cost five (two pairwise adds, two lane swaps, one add). Each
// result lane holds the same additions in the same grouping as lane_sum.
#pragma once

#include "core/fast_trig.h"

#if defined(__AVX__)
#include <immintrin.h>
#endif

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

/// (v0 + v1) + (v2 + v3).
inline double lane_sum(const Double4& v) { return (v[0] + v[1]) + (v[2] + v[3]); }

/// lane_sum of a, b, c and d in lanes 0..3.
inline Double4 lane_sums(const Double4& a, const Double4& b, const Double4& c, const Double4& d) {
#if defined(__AVX__)
  const __m256d ab = _mm256_hadd_pd(a, b);  // a0+a1, b0+b1, a2+a3, b2+b3
  const __m256d cd = _mm256_hadd_pd(c, d);
  return Double4(_mm256_permute2f128_pd(ab, cd, 0x20)) + Double4(_mm256_permute2f128_pd(ab, cd, 0x31));
#else
  return Double4{lane_sum(a), lane_sum(b), lane_sum(c), lane_sum(d)};
#endif
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
