#include "sim/physics/dynamics.h"

#include <cmath>

#include "core/rotation.h"
#include "sim/physics/foil.h"
#include "sim/physics/hull.h"
#include "sim/physics/hydrostatics.h"

namespace brisa {

namespace {

Vec6 wrench(const Vec3& point, const Vec3& force) {
  Vec6 t;
  t << force, point.cross(force);
  return t;
}

double surface_at(const SurfaceCache* c, const WaveField& waves, int i, const Vec2& p, double t) {
  if (waves.n == 0) return 0.0;
  if (c == nullptr) return elevation(waves, p.x(), p.y(), t);
  const SurfaceJet& j = c->jet[static_cast<std::size_t>(i)];
  const Vec2 dp = p - c->p0[static_cast<std::size_t>(i)];
  return j.zeta + j.dzeta_dn * dp.x() + j.dzeta_de * dp.y() + j.dzeta_dt * (t - c->t0);
}

Vec3 body_point_n(const BoatState& s, const Mat3& R, const Vec3& r) {
  return s.eta.head<3>() + R * r;
}

}  // namespace

void prepare_surface(const BoatModel& m, const World& w, const BoatState& s, SurfaceCache& c) {
  c.valid = w.waves.n > 0;
  if (!c.valid) return;
  const Mat3 R = rzyx(s.eta[3], s.eta[4], s.eta[5]);
  c.t0 = s.time_s;
  for (int i = 0; i < m.n_strips; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 p = body_point_n(s, R, m.strip_pos[k]);
    c.p0[k] = p.head<2>();
    c.jet[k] = surface_jet(w.waves, p.x(), p.y(), s.time_s);
  }
  c.origin_p0 = s.eta.head<2>();
  c.origin_jet = surface_jet(w.waves, s.eta[0], s.eta[1], s.time_s);
  const auto orbital_at = [&](const Vec3& r) {
    const Vec3 p = body_point_n(s, R, r);
    const double zeta = elevation(w.waves, p.x(), p.y(), s.time_s);
    return orbital_velocity(w.waves, p.x(), p.y(), std::max(0.0, p.z() + zeta), s.time_s);
  };
  c.orbital_rudder_n = orbital_at(m.rudder_cp);
  c.orbital_keel_n = orbital_at(m.keel_cp);
}

void forward(const BoatModel& m, const World& w, const BoatState& s, const SurfaceCache* cache,
             StepData& d) {
  const Vec3 v = s.nu.head<3>();
  const Vec3 omega = s.nu.tail<3>();
  const double t = s.time_s;
  const bool waves = w.waves.n > 0;

  // kinematics: eta_dot = J(eta) nu (Fossen 2021, Eq. 2.53)
  const Attitude att = attitude(s.eta[3], s.eta[4], s.eta[5]);
  d.R = att.R;
  d.T = att.T;
  const Mat3& R = d.R;
  const Vec3 down_b = R.row(2).transpose();  // NED z axis in body axes
  d.eta_dot << R * v, att.T * omega;

  // relative velocity nu_r = nu - nu_c (irrotational current, Fossen 2021 §10.3)
  const Vec3 v_c = R.transpose() * w.current.velocity_n;
  d.nu_r << v - v_c, omega;

  // gravity at the CG
  const Vec3 f_g = m.mass_kg * m.gravity * down_b;
  d.tau.gravity = wrench(m.r_g, f_g);

  // strip buoyancy over the surface (paper Fig. 9)
  d.tau.buoyancy.setZero();
  for (int i = 0; i < m.n_strips; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 p = body_point_n(s, R, m.strip_pos[k]);
    const double zeta = surface_at(cache, w.waves, i, p.head<2>(), t);
    const double depth = p.z() + zeta;  // strip axis below the local surface
    const double fb = strip_buoyancy(m, depth);
    d.strip_axis_depth_m[k] = depth;
    d.strip_force_n[k] = fb;
    d.tau.buoyancy += wrench(m.strip_pos[k], -fb * down_b);
  }
  if (!waves) {
    d.wave_elevation_m = 0.0;
  } else if (cache == nullptr) {
    d.wave_elevation_m = elevation(w.waves, s.eta[0], s.eta[1], t);
  } else {
    const SurfaceJet& j = cache->origin_jet;
    const Vec2 dp = s.eta.head<2>() - cache->origin_p0;
    d.wave_elevation_m = j.zeta + j.dzeta_dn * dp.x() + j.dzeta_de * dp.y() + j.dzeta_dt * (t - cache->t0);
  }

  // hull hydrodynamics: damping and Coriolis terms (paper Eq. 1)
  d.tau.hull_damping = hull_damping(m, d.nu_r);
  d.tau.rigid_body_coriolis = -rigid_body_coriolis(m, s.nu);
  d.tau.added_mass_coriolis = m.added_mass_coriolis ? Vec6(-added_mass_coriolis(m, d.nu_r)) : Vec6::Zero();
  // steady current seen from the rotating body: nu_c_dot = [-omega x v_c; 0]
  Vec6 nu_c_dot;
  nu_c_dot << -omega.cross(v_c), Vec3::Zero();
  d.tau.current_inertia = m.m_a * nu_c_dot;

  // sail: chord along the boom, span along the mast; wind at the CE height
  const double cb = std::cos(s.boom_rad), sb = std::sin(s.boom_rad);
  const Vec3 boom_dir(-cb, sb, 0.0);
  const Vec3 up_b(0.0, 0.0, -1.0);
  d.sail.point = m.boom_pivot + m.sail_ce_along * boom_dir + m.sail_ce_above * up_b;
  {
    const Vec3 ce_n = body_point_n(s, R, d.sail.point);
    const double height = -ce_n.z();  // above still water (waves << CE height)
    d.wind_at_ce_n = w.wind.at_height(height);
    const Vec3 flow = R.transpose() * d.wind_at_ce_n - (v + omega.cross(d.sail.point));
    foil_force(m.sail, boom_dir, up_b, flow, d.sail);
    d.tau.sail = wrench(d.sail.point, d.sail.force);
    d.boom_moment_aero = (d.sail.point - m.boom_pivot).cross(d.sail.force).dot(up_b);
  }

  // rudder and keel: apparent water flow at their CoP (current + orbital motion)
  const Vec3 water_rudder_n = w.current.velocity_n + (cache ? cache->orbital_rudder_n : Vec3::Zero());
  const Vec3 water_keel_n = w.current.velocity_n + (cache ? cache->orbital_keel_n : Vec3::Zero());
  const Vec3 span_down(0.0, 0.0, 1.0);
  {
    const Vec3 chord(-std::cos(s.rudder_rad), std::sin(s.rudder_rad), 0.0);
    d.rudder.point = m.rudder_cp;
    const Vec3 flow = R.transpose() * water_rudder_n - (v + omega.cross(m.rudder_cp));
    foil_force(m.rudder, chord, span_down, flow, d.rudder);
    d.tau.rudder = wrench(m.rudder_cp, d.rudder.force);
  }
  {
    d.keel.point = m.keel_cp;
    const Vec3 flow = R.transpose() * water_keel_n - (v + omega.cross(m.keel_cp));
    foil_force(m.keel, Vec3(-1.0, 0.0, 0.0), span_down, flow, d.keel);
    d.tau.keel = wrench(m.keel_cp, d.keel.force);
  }

  // propeller thrust along the shaft at the propeller
  d.tau.propeller = wrench(m.propeller_pos, Vec3(m.thrust(s.propeller_level), 0.0, 0.0));

  // (M_RB + M_A) nu_dot = sum of tau
  const ForceTerms& f = d.tau;
  d.tau.total = f.gravity + f.buoyancy + f.hull_damping + f.rigid_body_coriolis +
                f.added_mass_coriolis + f.current_inertia + f.sail + f.rudder + f.keel + f.propeller;
  d.nu_dot = m.m_inv * d.tau.total;

  // boom hinge: I_b boom_ddot = M_aero + M_gravity - c_b boom_dot
  d.boom_moment_gravity =
      (m.boom_cg_along * boom_dir).cross(m.boom_mass * m.gravity * down_b).dot(up_b);
  d.boom_accel = (d.boom_moment_aero + d.boom_moment_gravity - m.boom_damping * s.boom_rate_radps) /
                 m.boom_inertia;
}

}  // namespace brisa
