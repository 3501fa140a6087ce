// BoatModel: the immutable, compiled form of a boat file. Built once per
// process from BoatParams (SI units, precomputed mass matrix and its inverse,
// uniform foil tables, strip grid) and shared const& by every env and thread.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "core/types.h"
#include "sim/model/params.h"

namespace brisa {

/// Foil coefficients resampled to a uniform 1-degree grid over 0..180 deg.
struct FoilCoefficients {
  static constexpr int kN = 181;
  std::array<double, kN> cl{};
  std::array<double, kN> cd{};
  /// Linear interpolation at angle of attack alpha [rad], 0 <= alpha <= pi.
  void lookup(double alpha_rad, double& cl_out, double& cd_out) const {
    double x = alpha_rad * (180.0 / 3.14159265358979323846);
    x = x > 0.0 ? (x < 180.0 ? x : 180.0) : 0.0;  // NaN -> 0 (never index out of range)
    int i = static_cast<int>(x);
    if (i > kN - 2) i = kN - 2;
    const double f = x - i;
    const auto k = static_cast<std::size_t>(i);
    cl_out = cl[k] + f * (cl[k + 1] - cl[k]);
    cd_out = cd[k] + f * (cd[k + 1] - cd[k]);
  }
};

struct Foil {
  double half_rho_area = 0.0;  ///< 0.5 rho A [kg/m]
  FoilCoefficients coeffs;
};

struct BoatModel {
  BoatParams params;  ///< the source, kept for output and introspection

  // rigid body (Fossen 2021, §3.3): lumped mass elements about the body origin
  double mass_kg = 0.0;
  Vec3 r_g = Vec3::Zero();     ///< CG in the body frame [m]
  Mat3 inertia_o = Mat3::Zero();  ///< inertia about the body origin, body axes [kg m^2]
  Mat6 m_rb = Mat6::Zero();    ///< rigid-body mass matrix M_RB
  Mat6 m_a = Mat6::Zero();     ///< added mass M_A (diagonal: a boat file gives its six terms)
  Mat6 m_inv = Mat6::Zero();   ///< (M_RB + M_A)^-1

  // hull damping (positive coefficients)
  Vec6 d_lin = Vec6::Zero();
  Vec6 d_quad = Vec6::Zero();
  double astern_surge_factor = 1.0;
  bool added_mass_coriolis = true;

  // hydrostatics
  static constexpr int kMaxStrips = 32;
  int n_strips = 0;
  /// Strip axis points, body frame [m]: the centre of each half-cylinder's
  /// circle, R above its keel point. Buoyancy on a circular section acts
  /// through this point whatever the heel.
  std::array<Vec3, kMaxStrips> strip_pos{};
  double strip_length_m = 0.0;
  double strip_radius_m = 0.0;
  double rho_g_water = 0.0;  ///< rho_w g [N/m^3]
  double gravity = 9.81;
  double rho_water = 997.0;

  // foils
  Foil sail, rudder, keel;
  Vec3 boom_pivot = Vec3::Zero();
  double sail_ce_along = 0.0, sail_ce_above = 0.0;
  Vec3 rudder_cp = Vec3::Zero();
  Vec3 keel_cp = Vec3::Zero();
  // windage (WindageParams): 1/2 rho c A per body axis [kg/m], at windage_point
  double windage_x = 0.0, windage_y = 0.0;
  Vec3 windage_point = Vec3::Zero();

  // actuators
  double boom_inertia = 1.0, boom_damping = 0.0, boom_mass = 0.0, boom_cg_along = 0.0;
  double boom_max_rad = 0.0, sheet_rate_radps = 0.0;
  double rudder_max_rad = 0.0, rudder_rate_radps = 0.0;
  Vec3 propeller_pos = Vec3::Zero();
  int propeller_max_level = 0;
  std::array<double, 41> propeller_thrust{};  ///< index level + max_level

  /// Thrust [N] for an integer level, clamped to +-max_level.
  double thrust(int level) const;
};

/// Compiles parameters into a model; throws InputError (file "" ) on
/// inconsistent parameters (e.g. table lengths), listing every problem.
BoatModel compile_boat_model(const BoatParams& params, const std::string& source_file = "");

}  // namespace brisa
