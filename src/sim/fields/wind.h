// True wind field: a uniform velocity (where the air goes, NED) at a
// reference height, with a power-law shear over height above the surface:
// V(h) = V_ref (h / h_ref)^alpha (Hsu, Meindl & Gilhousen 1994: alpha ~ 0.11
// over the open sea).
#pragma once

#include <array>
#include <cmath>

#include "core/lane_pow.h"
#include "core/types.h"

namespace brisa {

struct WindField {
  Vec3 velocity_ref_n = Vec3::Zero();  ///< at reference height [m/s], horizontal
  /// Rate of change of velocity_ref_n over the coming physics step [m/s^2]:
  /// set by a Weather whose wind moves (linear between its ticks), else 0.
  Vec3 rate_n = Vec3::Zero();
  double reference_height_m = 10.0;
  double shear_exponent = 0.11;
  static constexpr double kMinHeight = 0.1;  ///< below this the profile is held constant [m]

  /// The velocity (NED) of a wind of this speed from this compass direction [m/s, rad].
  static Vec3 velocity_from(double speed_mps, double from_rad) {
    return Vec3(-speed_mps * std::cos(from_rad), -speed_mps * std::sin(from_rad), 0.0);
  }
  /// Set from meteorological speed / from-direction (compass) [m/s, rad].
  void set_from(double speed_mps, double from_rad) {
    velocity_ref_n = velocity_from(speed_mps, from_rad);
    rate_n.setZero();
  }
  double speed_ref() const { return velocity_ref_n.norm(); }

  /// Profile factor (h / h_ref)^alpha at a height above the surface [m].
  double shear_factor(double height_m) const {
    if (shear_exponent == 0.0) return 1.0;
    const double h = height_m > kMinHeight ? height_m : kMinHeight;
    return std::pow(h / reference_height_m, shear_exponent);
  }

  /// shear_factor at two heights at once, as the physics step takes it
  /// (lane_pow: within 1e-15 of std::pow, the same bits in every step).
  std::array<double, 2> shear_factors(double h1_m, double h2_m) const {
    if (shear_exponent == 0.0) return {1.0, 1.0};
    const double inv_ref = 1.0 / reference_height_m;
    const double a = h1_m > kMinHeight ? h1_m : kMinHeight, b = h2_m > kMinHeight ? h2_m : kMinHeight;
    const Double4 f = lane_pow(Double4{a * inv_ref, b * inv_ref, 1.0, 1.0}, lane_splat<Double4>(shear_exponent));
    return {f[0], f[1]};
  }

  /// True wind at a height above the surface (NED) [m/s].
  Vec3 at_height(double height_m) const { return shear_factor(height_m) * velocity_ref_n; }
};

/// Uniform current (where the water goes, NED) [m/s].
struct CurrentField {
  Vec3 velocity_n = Vec3::Zero();
  void set_to(double speed_mps, double to_rad) {
    velocity_n = Vec3(speed_mps * std::cos(to_rad), speed_mps * std::sin(to_rad), 0.0);
  }
};

}  // namespace brisa
