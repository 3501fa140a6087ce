// Generic lift/drag of a foil (paper Eqs. 4-5), shared by sail, rudder, keel.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/fast_atan.h"
#include "core/types.h"
#include "sim/model/boat_model.h"
#include "sim/step_data.h"

namespace brisa {

/// Lift and drag of `foil` in the apparent flow `flow` (fluid velocity
/// relative to the foil, where the fluid goes) at its centre of pressure.
/// chord: unit vector leading -> trailing edge; span: unit vector along the
/// span. Only the flow in the section plane (perpendicular to the span)
/// acts. alpha = angle(flow, chord) in 0..pi; drag along the flow; lift
/// perpendicular to it, rotated from the flow toward the side the flow
/// pushes the foil to, so C_L(alpha) > 0 pushes that way for alpha < 90 deg.
/// Writes flow, speed, alpha, C_L, C_D and force into out (point untouched).
/// Inline: the three foils of a step are independent, and inlining lets the
/// CPU overlap their divide/sqrt latency chains.
inline void foil_force(const Foil& foil, const Vec3& chord, const Vec3& span, const Vec3& flow,
                FoilData& out) {
  // flow in the section plane
  const Vec3 v = flow - flow.dot(span) * span;
  const double v2 = v.squaredNorm();
  out.flow = v;
  if (v2 < 1e-12) {
    out.speed_mps = 0.0;
    out.alpha_rad = 0.0;
    out.cl = out.cd = 0.0;
    out.force.setZero();
    return;
  }
  const double speed = std::sqrt(v2);
  const Vec3 e_d = v * (1.0 / speed);  // drag direction
  const double cos_a = std::clamp(chord.dot(e_d), -1.0, 1.0);
  // normal pointing to the side the flow pushes toward
  Vec3 n = span.cross(chord);
  double sin_a = n.dot(e_d);
  if (sin_a < 0.0) {
    n = -n;
    sin_a = -sin_a;
  }
  // lift: e_d rotated by +90 deg in the chord -> n sense
  const Vec3 e_l = cos_a * n - sin_a * chord;
  const double alpha = fast_atan2(sin_a, cos_a);
  double cl, cd;
  foil.coeffs.lookup(alpha, cl, cd);
  const double q = foil.half_rho_area * v2;  // 0.5 rho A V^2 (Eqs. 4-5)
  out.speed_mps = speed;
  out.alpha_rad = alpha;
  out.cl = cl;
  out.cd = cd;
  out.force = q * (cl * e_l + cd * e_d);
}


}  // namespace brisa
