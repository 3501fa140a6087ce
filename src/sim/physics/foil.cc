#include "sim/physics/foil.h"

#include <algorithm>
#include <cmath>

namespace brisa {

void foil_force(const Foil& foil, const Vec3& chord, const Vec3& span, const Vec3& flow,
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
  const Vec3 e_d = v / speed;  // drag direction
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
  const double alpha = std::atan2(sin_a, cos_a);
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
