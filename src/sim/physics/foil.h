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

}  // namespace brisa
