// Generic lift/drag of a foil (paper Eqs. 4-5), shared by sail, rudder and
// keel. All three have a vertical span in the body frame (mast, rudder
// stock, keel fin), so the section plane is the body x-y plane: only the
// flow in that plane acts (the natural de-powering of a heeled sail), and
// the routine works in 2-D, with one square root and no division besides
// the angle's.
#pragma once

#include <cmath>

#include "core/fast_atan.h"
#include "core/types.h"
#include "sim/model/boat_model.h"
#include "sim/step_data.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

/// Lift and drag of `foil` in the apparent flow `flow` (fluid velocity
/// relative to the foil, where the fluid goes; body frame) at its centre of
/// pressure. (cx, cy): unit chord, leading -> trailing edge, in the body
/// x-y plane. alpha = angle(flow, chord) in 0..pi; drag along the flow; lift
/// perpendicular to it, rotated from the flow toward the side the flow pushes
/// the foil to, so C_L(alpha) > 0 pushes that way for alpha < 90 deg.
/// Writes flow (section plane), speed, alpha, C_L, C_D and force into out.
inline void foil_force(const Foil& foil, double cx, double cy, const Vec3& flow, FoilData& out) {
  const double vx = flow.x(), vy = flow.y();
  const double v2 = vx * vx + vy * vy;
  out.flow = Vec3(vx, vy, 0.0);
  if (v2 < 1e-12) {
    out.speed_mps = out.alpha_rad = out.cl = out.cd = 0.0;
    out.force.setZero();
    return;
  }
  const double cross = cx * vy - cy * vx;  // chord x flow (z): the side of the flow
  const double dot = cx * vx + cy * vy;
  const double alpha = fast_atan2(std::abs(cross), dot);
  double cl, cd;
  foil.coeffs.lookup(alpha, cl, cd);
  const double speed = std::sqrt(v2);
  // F = 0.5 rho A V^2 (C_L e_L + C_D e_D), e_D = V/|V|, e_L = +-rot90(e_D)
  const double k = foil.half_rho_area * speed;
  const double lift = cross < 0.0 ? -cl : cl;
  out.speed_mps = speed;
  out.alpha_rad = alpha;
  out.cl = cl;
  out.cd = cd;
  out.force = Vec3(k * (cd * vx - lift * vy), k * (cd * vy + lift * vx), 0.0);
}

/// Four foils at once (T = Double4), lane j = foil j, or one (T = double):
/// the same arithmetic as foil_force (an idle lane has k = 0 and any table).
/// (cx, cy): unit chords; (vx, vy): flows in the body x-y plane; k: 0.5 rho
/// A of each foil; coeffs: the foils' tables, one per lane.
template <class T>
struct FoilLanesOf {
  T fx, fy;  ///< force [N]
  T speed, alpha, cl, cd;
};
using FoilLanes = FoilLanesOf<Double4>;
template <class T>
inline FoilLanesOf<T> foil_forces(const FoilCoefficients* const coeffs[], const T& k, const T& cx, const T& cy,
                                  const T& vx, const T& vy) {
  FoilLanesOf<T> out;
  const T v2 = vx * vx + vy * vy;
  const auto moving = v2 >= 1e-12;
  const T cross = cx * vy - cy * vx;
  const T dot = cx * vx + cy * vy;
  out.alpha = moving ? fast_atan2_upper(cross < 0.0 ? -cross : cross, dot) : 0.0;
  // FoilCoefficients::lookup on each lane
  constexpr int kN = FoilCoefficients::kN;
  T x = out.alpha * (180.0 / 3.14159265358979323846);
  x = x > 0.0 ? (x < 180.0 ? x : 180.0) : 0.0;
  auto i = lane_index(x);
  i = i > kN - 2 ? kN - 2 : i;
  const T f = x - lane_real(i);
  T cl0, cl1, cd0, cd1;
  for (int j = 0; j < kLanesOf<T>; ++j) {
    const auto n = static_cast<std::size_t>(lane_index_get(i, j));
    lane_set(cl0, j, coeffs[j]->cl[n]);
    lane_set(cl1, j, coeffs[j]->cl[n + 1]);
    lane_set(cd0, j, coeffs[j]->cd[n]);
    lane_set(cd1, j, coeffs[j]->cd[n + 1]);
  }
  out.cl = moving ? cl0 + f * (cl1 - cl0) : 0.0;
  out.cd = moving ? cd0 + f * (cd1 - cd0) : 0.0;
  out.speed = moving ? sqrt4(v2) : 0.0;
  const T ks = k * out.speed;
  const T lift = cross < 0.0 ? -out.cl : out.cl;
  out.fx = ks * (out.cd * vx - lift * vy);
  out.fy = ks * (out.cd * vy + lift * vx);
  return out;
}

}  // namespace brisa

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
