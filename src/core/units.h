// Unit conversions and physical constants. SI and radians inside Brisa;
// degrees and knots appear only at the boundaries (files, CLI, CSV).
#pragma once

#include <cmath>
#include <numbers>

namespace brisa {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kKnotToMps = 1852.0 / 3600.0;  // 1 kn = 1852 m/h (exact)

constexpr double deg2rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad2deg(double rad) { return rad * (180.0 / kPi); }
constexpr double kn2mps(double kn) { return kn * kKnotToMps; }
constexpr double mps2kn(double mps) { return mps / kKnotToMps; }

/// Wraps an angle to (-pi, pi] [rad].
inline double wrap_pi(double a) {
  if (std::abs(a) < kPi) return a;  // what remainder() returns there
  a = std::remainder(a, kTwoPi);  // in [-pi, pi]
  return a <= -kPi ? a + kTwoPi : a;
}

/// Wraps an angle to [0, 2 pi) [rad]; -0 gives +0, and a tiny negative angle
/// (whose 2 pi + a rounds to 2 pi) gives 0. NaN and +-inf give NaN.
inline double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a + 0.0;
}

/// Compass degrees [0, 360) from a heading in radians (NaN stays NaN).
inline double compass_deg(double rad) {
  const double d = rad2deg(wrap_2pi(rad));
  return d >= 360.0 ? 0.0 : d;
}

}  // namespace brisa
