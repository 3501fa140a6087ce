#include "sim/physics/dynamics.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/rotation.h"
#include "core/fast_trig.h"
#include "sim/body_point.h"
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

inline Vec3 boom_direction(double boom_rad) {
  const SinCos b = fast_sincos(boom_rad);
  return {-b.cos, b.sin, 0.0};
}

// Sail centre of effort: along the boom from the gooseneck, above the boom
// (up = -z_b); it rotates with the boom and heels with the boat.
inline Vec3 sail_ce(const BoatModel& m, const Vec3& boom_dir) {
  return m.boom_pivot + m.sail_ce_along * boom_dir - m.sail_ce_above * Vec3::UnitZ();
}

double sail_ce_height(const BoatModel& m, const BoatState& s, const Mat3& R) {
  const Vec3 ce = sail_ce(m, boom_direction(s.boom_rad));
  return -point_position_n(s, R, ce).z();  // above still water (waves << CE height)
}

}  // namespace

void prepare_step_cache(const BoatModel& m, const World& w, const BoatState& s, StepCache& c) {
  const Mat3 R = attitude(s.eta[3], s.eta[4], s.eta[5]).R;
  c.t0 = s.time_s;
  c.shear_h0 = std::max(sail_ce_height(m, s, R), WindField::kMinHeight);
  c.shear_f0 = w.wind.shear_factor(c.shear_h0);
  const SinCos r = fast_sincos(s.rudder_rad);  // + = trailing edge to starboard
  c.rudder_cx = -r.cos;
  c.rudder_cy = r.sin;
  c.propeller = wrench(m.propeller_pos, Vec3(m.thrust(s.propeller_level), 0.0, 0.0));
  c.water_rudder_n = c.water_keel_n = w.current.velocity_n;
  c.surface = w.waves.n > 0;
  if (!c.surface) return;
  for (int i = 0; i < m.n_strips; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.p0[k] = point_position_n(s, R, m.strip_pos[k]).head<2>();
  }
  const auto n = static_cast<std::size_t>(m.n_strips);
  surface_jets(w.waves, std::span<const Vec2>(c.p0.data(), n), s.time_s,
               std::span<SurfaceJet>(c.jet.data(), n));
  // linear (Airy) kinematics at the foil: orbital velocity decays with depth below still water
  const auto orbital_at = [&](const Vec3& r_b) {
    const Vec3 p = point_position_n(s, R, r_b);
    return orbital_velocity_linear(w.waves, p.x(), p.y(), std::max(0.0, p.z()), s.time_s);
  };
  c.water_rudder_n += orbital_at(m.rudder_cp);
  c.water_keel_n += orbital_at(m.keel_cp);
}

void forward(const BoatModel& m, const World& w, const BoatState& s, StepData& d) {
  StepCache c;
  prepare_step_cache(m, w, s, c);
  forward(m, w, s, c, d);
}

namespace {

// All forces and the derivative into d (see forward()). Inlined into both
// callers: derivative() passes a local StepData whose unread stores the
// compiler drops, so the inner RK4 stages pay only for what they use.
inline __attribute__((always_inline)) void evaluate_forces(const BoatModel& m, const World& w,
                                                           const BoatState& s, const StepCache& c,
                                                           StepData& d) {
  const Vec3 v = s.nu.head<3>();
  const Vec3 omega = s.nu.tail<3>();

  // kinematics: eta_dot = J(eta) nu (Fossen 2021, Ch. 2)
  const Attitude att = attitude(s.eta[3], s.eta[4], s.eta[5]);
  d.R = att.R;
  d.T = att.T;
  const Mat3& R = d.R;
  const Vec3 down_b = R.row(2).transpose();  // NED z axis in body axes
  d.eta_dot.head<3>() = R * v;
  d.eta_dot.tail<3>() = d.T * omega;

  // relative velocity nu_r = nu - nu_c (irrotational current, Fossen 2021, Ch. 10)
  const Vec3 v_c = R.transpose() * w.current.velocity_n;
  Vec6 nu_r;  // a local: only values, never d's members, go to out-of-line calls
  nu_r.head<3>() = v - v_c;
  nu_r.tail<3>() = omega;
  d.nu_r = nu_r;

  // gravity at the CG
  d.tau.gravity = wrench(m.r_g, m.mass_kg * m.gravity * down_b);

  // strip buoyancy over the surface (paper Fig. 9): sum_i F_i up at r_i,
  // i.e. force -(sum F_i) down_b and moment -(sum F_i r_i) x down_b
  double f_sum = 0.0, zeta_sum = 0.0;
  Vec3 fr_sum = Vec3::Zero();
  const double dt = s.time_s - c.t0;
  for (int i = 0; i < m.n_strips; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3& r = m.strip_pos[k];
    double depth = s.eta[2] + R.row(2).dot(r);  // strip axis below still water
    if (c.surface) {
      const SurfaceJet& j = c.jet[k];
      const Vec2 dp = s.eta.head<2>() + R.topRows<2>() * r - c.p0[k];
      const double zeta = j.zeta + j.dzeta_dn * dp.x() + j.dzeta_de * dp.y() + j.dzeta_dt * dt;
      depth += zeta;  // below the local surface
      zeta_sum += zeta;
    }
    const double fb = strip_buoyancy(m, depth);
    d.strip_axis_depth_m[k] = depth;
    d.strip_force_n[k] = fb;
    f_sum += fb;
    fr_sum += fb * r;
  }
  d.tau.buoyancy.head<3>() = -f_sum * down_b;
  d.tau.buoyancy.tail<3>() = -fr_sum.cross(down_b);
  d.wave_elevation_m = zeta_sum / m.n_strips;

  // hull hydrodynamics: damping and Coriolis terms (paper Eq. 1)
  d.tau.hull_damping = hull_damping(m, nu_r);
  d.tau.rigid_body_coriolis = -rigid_body_coriolis(m, s.nu);
  if (m.added_mass_coriolis) {
    d.tau.added_mass_coriolis = -added_mass_coriolis(m, nu_r);
  } else {
    d.tau.added_mass_coriolis.setZero();
  }
  // steady current seen from the rotating body: nu_c_dot = [-omega x v_c; 0]
  const Vec3 vc_dot = -omega.cross(v_c);
  d.tau.current_inertia = m.m_a.leftCols<3>() * vc_dot;

  // sail: chord along the boom, span along the mast; wind at the CE height
  const Vec3 boom_dir = boom_direction(s.boom_rad);
  d.sail.point = sail_ce(m, boom_dir);
  {
    // height above still water, held at the profile floor (as WindField::shear_factor)
    const double height = std::max(-(s.eta[2] + R.row(2).dot(d.sail.point)), WindField::kMinHeight);
    const double shear = c.shear_f0 * (1.0 + w.wind.shear_exponent * (height - c.shear_h0) / c.shear_h0);
    d.wind_at_ce_n = shear * w.wind.velocity_ref_n;
    const Vec3 flow = R.transpose() * d.wind_at_ce_n - (v + omega.cross(d.sail.point));
    foil_force(m.sail, boom_dir.x(), boom_dir.y(), flow, d.sail);
    d.tau.sail = wrench(d.sail.point, d.sail.force);
    // moment about the mast axis (pointing up, -z_b): + swings the boom to starboard
    const Vec3 arm = d.sail.point - m.boom_pivot;
    d.boom_moment_aero = -(arm.x() * d.sail.force.y() - arm.y() * d.sail.force.x());
  }

  // rudder and keel: apparent water flow at their CoP (current + orbital motion)
  d.rudder.point = m.rudder_cp;
  foil_force(m.rudder, c.rudder_cx, c.rudder_cy,
             R.transpose() * c.water_rudder_n - (v + omega.cross(m.rudder_cp)), d.rudder);
  d.tau.rudder = wrench(m.rudder_cp, d.rudder.force);
  d.keel.point = m.keel_cp;
  foil_force(m.keel, -1.0, 0.0, R.transpose() * c.water_keel_n - (v + omega.cross(m.keel_cp)), d.keel);
  d.tau.keel = wrench(m.keel_cp, d.keel.force);

  // propeller thrust along the shaft at the propeller
  d.tau.propeller = c.propeller;

  // (M_RB + M_A) nu_dot = sum of tau
  const ForceTerms& f = d.tau;
  d.tau.total = f.gravity + f.buoyancy + f.hull_damping + f.rigid_body_coriolis +
                f.added_mass_coriolis + f.current_inertia + f.sail + f.rudder + f.keel + f.propeller;
  d.nu_dot = m.m_inv * d.tau.total;

  // boom hinge: I_b boom_ddot = M_aero + M_gravity - c_b boom_dot, gravity
  // moment of the boom's weight about the mast axis
  const Vec3 w_b = m.boom_mass * m.gravity * down_b;
  d.boom_moment_gravity = -m.boom_cg_along * (boom_dir.x() * w_b.y() - boom_dir.y() * w_b.x());
  d.boom_accel = (d.boom_moment_aero + d.boom_moment_gravity - m.boom_damping * s.boom_rate_radps) /
                 m.boom_inertia;
}

}  // namespace

void forward(const BoatModel& m, const World& w, const BoatState& s, const StepCache& c,
             StepData& d) {
  evaluate_forces(m, w, s, c, d);
}

void derivative(const BoatModel& m, const World& w, const BoatState& s, const StepCache& c,
                StateDerivative& out) {
  StepData d;
  evaluate_forces(m, w, s, c, d);
  out.eta_dot = d.eta_dot;
  out.nu_dot = d.nu_dot;
  out.boom_accel = d.boom_accel;
}

}  // namespace brisa
