// Hull hydrodynamics and rigid-body Coriolis terms of paper Eq. 1.
#pragma once

#include "core/types.h"
#include "sim/model/boat_model.h"

namespace brisa {

/// -D(nu_r) nu_r with D = diag(d_lin + d_quad |nu_r|) (VRX / Yara hull
/// model, spec §2.2), surge term scaled by the astern factor when u_r < 0.
[[gnu::always_inline]] inline Vec6 hull_damping(const BoatModel& m, const Vec6& nu_r) {
  Vec6 tau = -(m.d_lin + m.d_quad.cwiseProduct(nu_r.cwiseAbs())).cwiseProduct(nu_r);
  if (nu_r[0] < 0.0) tau[0] *= m.astern_surge_factor;
  return tau;
}

/// C_RB(nu) nu about a body origin offset from the CG, linear-velocity-
/// independent form (Fossen 2021, Ch. 3):
/// [m w x v + m w x (w x r_g);  m r_g x (w x v) + w x (I_o w)].
[[gnu::always_inline]] inline Vec6 rigid_body_coriolis(const BoatModel& m, const Vec6& nu) {
  const Vec3 v = nu.head<3>();
  const Vec3 w = nu.tail<3>();
  const Vec3 wv = w.cross(v);
  Vec6 c;
  c.head<3>() = m.mass_kg * (wv + w.cross(w.cross(m.r_g)));
  c.tail<3>() = m.mass_kg * m.r_g.cross(wv) + w.cross(m.inertia_o * w);
  return c;
}

/// C_A(nu_r) nu_r for a symmetric added-mass matrix (Fossen 2021, Ch. 6):
/// with [a; b] = M_A nu_r:  [w_r x a;  v_r x a + w_r x b]. M_A is diagonal
/// (BoatModel::m_a), so M_A nu_r is six products.
[[gnu::always_inline]] inline Vec6 added_mass_coriolis(const BoatModel& m, const Vec6& nu_r) {
  const Vec6 ab = m.m_a.diagonal().cwiseProduct(nu_r);
  const Vec3 a = ab.head<3>(), b = ab.tail<3>();
  const Vec3 v = nu_r.head<3>(), w = nu_r.tail<3>();
  Vec6 c;
  c.head<3>() = w.cross(a);
  c.tail<3>() = v.cross(a) + w.cross(b);
  return c;
}

}  // namespace brisa
