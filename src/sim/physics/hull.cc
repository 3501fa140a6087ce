#include "sim/physics/hull.h"

#include <cmath>

namespace brisa {

Vec6 hull_damping(const BoatModel& m, const Vec6& nu_r) {
  Vec6 tau;
  for (int i = 0; i < 6; ++i) tau[i] = -(m.d_lin[i] + m.d_quad[i] * std::abs(nu_r[i])) * nu_r[i];
  if (nu_r[0] < 0.0) tau[0] *= m.astern_surge_factor;
  return tau;
}

Vec6 rigid_body_coriolis(const BoatModel& m, const Vec6& nu) {
  const Vec3 v = nu.head<3>();
  const Vec3 w = nu.tail<3>();
  Vec6 c;
  c << m.mass_kg * (w.cross(v) + w.cross(w.cross(m.r_g))),
      m.mass_kg * m.r_g.cross(w.cross(v)) + w.cross(m.inertia_o * w);
  return c;
}

Vec6 added_mass_coriolis(const BoatModel& m, const Vec6& nu_r) {
  const Vec6 ab = m.m_a * nu_r;
  const Vec3 a = ab.head<3>(), b = ab.tail<3>();
  const Vec3 v = nu_r.head<3>(), w = nu_r.tail<3>();
  Vec6 c;
  c << w.cross(a), v.cross(a) + w.cross(b);
  return c;
}

}  // namespace brisa
