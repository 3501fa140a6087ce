// Strip buoyancy on the 2 x N grid of half-cylinder hull strips (paper
// §4.1, Fig. 9; the VRX buoyancy model of Bingham et al. 2019). Each strip
// is a half-cylinder of radius R (flat deck through its axis); its immersed
// segment height is h = R + (depth of the axis below the local surface),
// and its buoyancy acts vertically through the axis, as the pressure on a
// circular section does at any heel (VRX applies it at the keel point). The
// segment is the half-cylinder's only while the deck edge is dry (the
// E-Boat's leeward strips: to about 22 deg of heel, docs/boat.md).
#pragma once

#include "core/types.h"
#include "sim/model/boat_model.h"
#include "sim/physics/segment_area.h"

namespace brisa {

/// Area of the circular segment of a circle of radius r immersed to depth
/// h (0 <= h <= r): A = r^2 acos((r - h)/r) - (r - h) sqrt(2 r h - h^2).
double segment_area(double r, double h);

/// Buoyancy [N] of one strip whose axis is `axis_depth_m` below the surface
/// (negative: above it): rho g (L/N) A(R, clamp(R + axis_depth, 0, R)).
inline double strip_buoyancy(const BoatModel& m, double axis_depth_m) {
  const double r = m.strip_radius_m;
  return m.rho_g_water * m.strip_length_m * r * r * segment_area_ratio((r + axis_depth_m) / r);
}

/// Calm-water equilibrium of the free-floating boat at rest: the body-origin
/// depth z [m] and roll, pitch [rad] where buoyancy balances weight in
/// heave, roll and pitch (damped Newton iterations from z = R/2, upright).
struct HydrostaticSolution {
  Vec3 z_phi_theta = Vec3::Zero();
  double residual = 0.0;   ///< |(Z, K, M)| at z_phi_theta [N, N m]
  bool converged = false;  ///< residual under 1e-9 of the weight
};
inline constexpr int kHydrostaticIterations = 50;
HydrostaticSolution solve_hydrostatic_equilibrium(const BoatModel& m);

/// solve_hydrostatic_equilibrium's (z, phi, theta); boat files are refused
/// when it does not converge (load_boat).
Vec3 hydrostatic_equilibrium(const BoatModel& m);

/// Heave, roll and pitch generalised force (Z, K, M) of gravity + buoyancy
/// in calm water at depth z and attitude (phi, theta), at rest.
Vec3 hydrostatic_residual(const BoatModel& m, double z, double phi, double theta);

}  // namespace brisa
