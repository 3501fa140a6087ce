#include "sim/physics/dynamics.h"

#include <cmath>

#include "core/rotation.h"
#include "sim/fields/fast_trig.h"
#include "sim/physics/foil.h"
#include "sim/physics/hull.h"
#include "sim/physics/hydrostatics.h"

namespace brisa {

namespace {

inline Vec6 wrench(const Vec3& point, const Vec3& force) {
  Vec6 t;
  t.head<3>() = force;
  t.tail<3>() = point.cross(force);
  return t;
}

double surface_at(const StepCache* c, const WaveField& waves, int i, const Vec2& p, double t) {
  if (waves.n == 0) return 0.0;
  if (c == nullptr || !c->valid) return elevation(waves, p.x(), p.y(), t);
  const SurfaceJet& j = c->jet[static_cast<std::size_t>(i)];
  const Vec2 dp = p - c->p0[static_cast<std::size_t>(i)];
  return j.zeta + j.dzeta_dn * dp.x() + j.dzeta_de * dp.y() + j.dzeta_dt * (t - c->t0);
}

inline Vec3 body_point_n(const BoatState& s, const Mat3& R, const Vec3& r) {
  return s.eta.head<3>() + R * r;
}

inline Vec3 boom_direction(double boom_rad) {
  const SinCos b = fast_sincos(boom_rad);
  return {-b.cos, b.sin, 0.0};
}

// Rzyx and Tzyx (Fossen 2021, Ch. 2) from fast sines and cosines.
void fast_attitude(const Vec6& eta, Mat3& R, Mat3& T) {
  const SinCos a = fast_sincos(eta[3]), b = fast_sincos(eta[4]), c = fast_sincos(eta[5]);
  const double cphi = a.cos, sphi = a.sin, cth = b.cos, sth = b.sin, cpsi = c.cos, spsi = c.sin;
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,
       spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
       -sth, cth * sphi, cth * cphi;
  const double icth = 1.0 / cth;
  T << 1.0, sphi * sth * icth, cphi * sth * icth,
       0.0, cphi, -sphi,
       0.0, sphi * icth, cphi * icth;
}

double sail_ce_height(const BoatModel& m, const BoatState& s, const Mat3& R) {
  const Vec3 ce = m.boom_pivot + m.sail_ce_along * boom_direction(s.boom_rad) +
                  m.sail_ce_above * Vec3(0.0, 0.0, -1.0);
  return -body_point_n(s, R, ce).z();  // above still water (waves << CE height)
}

}  // namespace

void prepare_step_cache(const BoatModel& m, const World& w, const BoatState& s, StepCache& c) {
  const Mat3 R = rzyx(s.eta[3], s.eta[4], s.eta[5]);
  c.shear_h0 = std::max(sail_ce_height(m, s, R), WindField::kMinHeight);
  c.shear_f0 = w.wind.shear_factor(c.shear_h0);
  c.valid = w.waves.n > 0;
  if (!c.valid) return;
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

void forward(const BoatModel& m, const World& w, const BoatState& s, const StepCache* cache,
             StepData& d) {
  const Vec3 v = s.nu.head<3>();
  const Vec3 omega = s.nu.tail<3>();
  const double t = s.time_s;
  const bool waves = w.waves.n > 0;

  // kinematics: eta_dot = J(eta) nu (Fossen 2021, Ch. 2)
  fast_attitude(s.eta, d.R, d.T);
  const Mat3& R = d.R;
  const Vec3 down_b = R.row(2).transpose();  // NED z axis in body axes
  d.eta_dot.head<3>() = R * v;
  d.eta_dot.tail<3>() = d.T * omega;

  // relative velocity nu_r = nu - nu_c (irrotational current, Fossen 2021, Ch. 10)
  const Vec3 v_c = R.transpose() * w.current.velocity_n;
  d.nu_r.head<3>() = v - v_c;
  d.nu_r.tail<3>() = omega;

  // gravity at the CG
  const Vec3 f_g = m.mass_kg * m.gravity * down_b;
  d.tau.gravity = wrench(m.r_g, f_g);

  // strip buoyancy over the surface (paper Fig. 9): sum_i F_i up at r_i,
  // i.e. force -(sum F_i) down_b and moment -(sum F_i r_i) x down_b
  double f_sum = 0.0;
  Vec3 fr_sum = Vec3::Zero();
  for (int i = 0; i < m.n_strips; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3& r = m.strip_pos[k];
    double depth = s.eta[2] + R.row(2).dot(r);  // strip axis below still water
    if (waves) {
      const Vec2 p = s.eta.head<2>() + R.topRows<2>() * r;
      depth += surface_at(cache, w.waves, i, p, t);  // below the local surface
    }
    const double fb = strip_buoyancy(m, depth);
    d.strip_axis_depth_m[k] = depth;
    d.strip_force_n[k] = fb;
    f_sum += fb;
    fr_sum += fb * r;
  }
  d.tau.buoyancy.head<3>() = -f_sum * down_b;
  d.tau.buoyancy.tail<3>() = -fr_sum.cross(down_b);
  if (!waves) {
    d.wave_elevation_m = 0.0;
  } else if (cache == nullptr || !cache->valid) {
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
  d.tau.current_inertia.head<3>() = m.m_a.topLeftCorner<3, 3>() * -omega.cross(v_c);
  d.tau.current_inertia.tail<3>() = m.m_a.bottomLeftCorner<3, 3>() * -omega.cross(v_c);

  // sail: chord along the boom, span along the mast; wind at the CE height
  const Vec3 boom_dir = boom_direction(s.boom_rad);
  const Vec3 up_b(0.0, 0.0, -1.0);
  d.sail.point = m.boom_pivot + m.sail_ce_along * boom_dir + m.sail_ce_above * up_b;
  {
    const double height = -body_point_n(s, R, d.sail.point).z();
    double shear;
    if (cache == nullptr) {
      shear = w.wind.shear_factor(height);
    } else {
      shear = cache->shear_f0 * (1.0 + w.wind.shear_exponent * (height - cache->shear_h0) / cache->shear_h0);
    }
    d.wind_at_ce_n = shear * w.wind.velocity_ref_n;
    const Vec3 flow = R.transpose() * d.wind_at_ce_n - (v + omega.cross(d.sail.point));
    foil_force(m.sail, boom_dir, up_b, flow, d.sail);
    d.tau.sail = wrench(d.sail.point, d.sail.force);
    d.boom_moment_aero = (d.sail.point - m.boom_pivot).cross(d.sail.force).dot(up_b);
  }

  // rudder and keel: apparent water flow at their CoP (current + orbital motion)
  const bool orbital = cache != nullptr && cache->valid;
  const Vec3 water_rudder_n = w.current.velocity_n + (orbital ? cache->orbital_rudder_n : Vec3::Zero());
  const Vec3 water_keel_n = w.current.velocity_n + (orbital ? cache->orbital_keel_n : Vec3::Zero());
  const Vec3 span_down(0.0, 0.0, 1.0);
  {
    const Vec3 chord = boom_direction(s.rudder_rad);  // same geometry: + = trailing edge to starboard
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
