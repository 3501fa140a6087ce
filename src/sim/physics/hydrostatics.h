// Strip buoyancy on the 2 x N grid of half-cylinder hull strips (paper
// §4.1, Fig. 9; the VRX buoyancy model of Bingham et al. 2019). Each strip
// is a half-cylinder of radius R (flat deck through its axis); its immersed
// segment height is h = R + (depth of the axis below the local surface),
// and its buoyancy acts vertically through the axis, as the pressure on a
// circular section does at any heel (VRX applies it at the keel point). The
// segment is the half-cylinder's only while the deck edge is dry (the
// E-Boat's leeward strips: to about 22 deg of heel, docs/boat.md).
#pragma once

#include <cmath>

#include "core/fast_trig.h"
#include "core/types.h"
#include "sim/model/boat_model.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

/// Area of the circular segment of a circle of radius r immersed to depth
/// h (0 <= h <= r): A = r^2 acos((r - h)/r) - (r - h) sqrt(2 r h - h^2).
double segment_area(double r, double h);

/// Buoyancy [N] of one strip whose axis is `axis_depth_m` below the surface
/// (negative: above it): rho g (L/N) A(R, clamp(R + axis_depth, 0, R)).
inline double strip_buoyancy(const BoatModel& m, double axis_depth_m) {
  const double r = m.strip_radius_m;
  return m.rho_g_water * m.strip_length_m * r * r * m.segment.area_ratio((r + axis_depth_m) / r);
}

/// SegmentAreaTable::area_ratio on four lanes (T = Double4) or one,
/// branch-free: u is clamped to [0, 1] (NaN to 0), where the cubic Hermite
/// gives the table's end values.
template <class T>
inline T area_ratio(const SegmentAreaTable& tab, T u) {
  constexpr int kN = SegmentAreaTable::kN;
  u = u > 0.0 ? u : 0.0;
  u = u < 1.0 ? u : 1.0;
  const T x = sqrt4(u) * kN;
  auto i = lane_index(x);
  i = i < kN ? i : kN - 1;
  const T t = x - lane_real(i);
  T g0, d0, g1, d1;
  for (int j = 0; j < kLanesOf<T>; ++j) {
    const auto k = static_cast<std::size_t>(lane_index_get(i, j));
    lane_set(g0, j, tab.g[k]);
    lane_set(d0, j, tab.dg[k]);
    lane_set(g1, j, tab.g[k + 1]);
    lane_set(d1, j, tab.dg[k + 1]);
  }
  const T t2 = t * t, t3 = t2 * t;
  constexpr double w = 1.0 / kN;
  // cubic Hermite basis, as SegmentAreaTable::area_ratio
  return (2 * t3 - 3 * t2 + 1) * g0 + (t3 - 2 * t2 + t) * w * d0 + (-2 * t3 + 3 * t2) * g1 +
         (t3 - t2) * w * d1;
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

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
