#include "sim/physics/dynamics.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/rotation.h"
#include "core/fast_trig.h"
#include "core/lane_sums.h"
#include "sim/body_point.h"
#include "sim/physics/foil.h"
#include "sim/physics/hull.h"
#include "sim/physics/hydrostatics.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in internal functions (see fast_trig.h)
#endif

namespace brisa {

namespace {

inline Vec6 wrench(const Vec3& point, const Vec3& force) {
  Vec6 t;
  t.head<3>() = force;
  t.tail<3>() = point.cross(force);
  return t;
}

// Foil lanes: sail, rudder, keel; the fourth carries the current.
constexpr int kSail = 0, kCurrent = 3;  // lanes 1, 2: rudder, keel

// Sail centre of effort: along the boom from the gooseneck, above the boom
// (up = -z_b); it rotates with the boom and heels with the boat.
inline Vec3 sail_ce(const BoatModel& m, double boom_cos, double boom_sin) {
  const Vec3 boom_dir(-boom_cos, boom_sin, 0.0);
  return m.boom_pivot + m.sail_ce_along * boom_dir - m.sail_ce_above * Vec3::UnitZ();
}

// Sines and cosines of roll, pitch, yaw and the boom angle, in one pass.
struct Angles {
  double cphi, sphi, cth, sth, cpsi, spsi, cboom, sboom;
};
inline Angles angles(const BoatState& s) {
  const SinCosOf<Double4> t = fast_sincos(Double4{s.eta[3], s.eta[4], s.eta[5], s.boom_rad});
  return {t.cos[0], t.sin[0], t.cos[1], t.sin[1], t.cos[2], t.sin[2], t.cos[3], t.sin[3]};
}

// The same at a stage of the step: sin/cos(a0 + d) = sin a0 cos d + cos a0
// sin d, ... from the step start's (StepCache::sin0, cos0), with Taylor
// polynomials of d to |d| <= 0.1 rad (truncation < 3e-19 for sin, 3e-17 for
// cos); a larger change takes fast_sincos.
inline Angles near_angles(const BoatState& s, const StepCache& c) {
  const Double4 d = Double4{s.eta[3], s.eta[4], s.eta[5], s.boom_rad} - c.angle0;
  const Double4 ad = d < 0.0 ? -d : d;
  if (ad[0] > 0.1 || ad[1] > 0.1 || ad[2] > 0.1 || ad[3] > 0.1) return angles(s);
  const Double4 z = d * d;
  const Double4 z2 = z * z;
  // sin d = d - d^3/3! + ... + d^9/9!, cos d = 1 - d^2/2! + ... + d^8/8!
  constexpr double s1 = -1.0 / 6, s2 = 1.0 / 120, s3 = -1.0 / 5040, s4 = 1.0 / 362880;
  constexpr double c2 = 1.0 / 24, c3 = -1.0 / 720, c4 = 1.0 / 40320;
  const Double4 sd = d + (d * z) * ((s1 + s2 * z) + z2 * (s3 + s4 * z));
  const Double4 cd = (1.0 - 0.5 * z) + z2 * ((c2 + c3 * z) + c4 * z2);
  const Double4 sn = c.sin0 * cd + c.cos0 * sd;
  const Double4 cs = c.cos0 * cd - c.sin0 * sd;
  return {cs[0], sn[0], cs[1], sn[1], cs[2], sn[2], cs[3], sn[3]};
}

inline Mat3 rotation(const Angles& a) { return rzyx_from(a.cphi, a.sphi, a.cth, a.sth, a.cpsi, a.spsi); }

}  // namespace

void prepare_step_cache(const BoatModel& m, const World& w, const BoatState& s, StepCache& c,
                        SurfaceTrack* track) {
  const Angles an = angles(s);
  const Mat3 R = rotation(an);
  c.t0 = s.time_s;
  c.angle0 = Double4{s.eta[3], s.eta[4], s.eta[5], s.boom_rad};
  c.sin0 = Double4{an.sphi, an.sth, an.spsi, an.sboom};
  c.cos0 = Double4{an.cphi, an.cth, an.cpsi, an.cboom};
  // the wind profile at the sail's centre and at the windage point
  c.shear_h0 = std::max(point_height(s, R, sail_ce(m, an.cboom, an.sboom)), WindField::kMinHeight);
  const auto shear = w.wind.shear_factors(c.shear_h0, point_height(s, R, m.windage_point));
  c.shear_f0 = shear[0];
  c.shear_slope = c.shear_f0 * w.wind.shear_exponent / c.shear_h0;
  c.windage_shear = shear[1];
  const SinCos r = fast_sincos(s.rudder_rad);  // + = trailing edge to starboard
  c.foil_k = Double4{m.sail.half_rho_area, m.rudder.half_rho_area, m.keel.half_rho_area, 0.0};
  c.chord_x = Double4{0.0, 0.0, -1.0, 1.0};
  c.chord_y = Double4{0.0, 0.0, 0.0, 0.0};
  set_rudder_chord(c, r.cos, r.sin);
  c.cp_x = Double4{0.0, m.rudder_cp.x(), m.keel_cp.x(), 0.0};
  c.cp_y = Double4{0.0, m.rudder_cp.y(), m.keel_cp.y(), 0.0};
  c.cp_z = Double4{sail_ce(m, 1.0, 0.0).z(), m.rudder_cp.z(), m.keel_cp.z(), 0.0};  // the boom swings level
  c.propeller = wrench(m.propeller_pos, Vec3(m.thrust(s.propeller_level), 0.0, 0.0));
  c.strip_force_scale = m.rho_g_water * m.strip_length_m * m.strip_radius_m * m.strip_radius_m;
  c.inv_strip_radius = 1.0 / m.strip_radius_m;
  c.inv_boom_inertia = 1.0 / m.boom_inertia;
  c.current = w.current.velocity_n != Vec3::Zero();

  // strips in blocks of four lanes
  c.strip_blocks = (m.n_strips + 3) / 4;
  for (int i = 0; i < c.strip_blocks; ++i) {
    StepCache::StripBlock& b = c.strips[static_cast<std::size_t>(i)];
    b = StepCache::StripBlock{};
    for (int j = 0; j < 4 && 4 * i + j < m.n_strips; ++j) {
      const Vec3& r_b = m.strip_pos[static_cast<std::size_t>(4 * i + j)];
      b.x[j] = r_b.x();
      b.y[j] = r_b.y();
      b.z[j] = r_b.z();
      b.on[j] = 1.0;
    }
  }

  Vec3 water_rudder = w.current.velocity_n, water_keel = w.current.velocity_n;
  c.surface = w.waves.n > 0;
  if (c.surface) {
    std::array<PointBlock, BoatModel::kMaxStrips / 4> p0;
    std::array<SurfaceJetBlock, BoatModel::kMaxStrips / 4> jet;
    for (int i = 0; i < c.strip_blocks; ++i) {  // NED positions, lanes as the strips
      StepCache::StripBlock& b = c.strips[static_cast<std::size_t>(i)];
      b.p0n = s.eta[0] + R(0, 0) * b.x + R(0, 1) * b.y + R(0, 2) * b.z;
      b.p0e = s.eta[1] + R(1, 0) * b.x + R(1, 1) * b.y + R(1, 2) * b.z;
      p0[static_cast<std::size_t>(i)] = PointBlock{b.p0n, b.p0e};
    }
    const auto blocks = static_cast<std::size_t>(c.strip_blocks);
    // linear (Airy) kinematics at the foils: orbital velocity decays with depth below still water
    const Vec3 foils[2] = {point_position_n(s, R, m.rudder_cp), point_position_n(s, R, m.keel_cp)};
    const Vec3 omega = s.nu.tail<3>();
    const Vec3 foil_motion[2] = {R * (s.nu.head<3>() + omega.cross(m.rudder_cp)),
                                 R * (s.nu.head<3>() + omega.cross(m.keel_cp))};
    Vec3 orbital[2], orbital_rate[2];
    SurfaceTrack cold;
    sea_at_boat(w.waves, s.time_s, std::span<const PointBlock>(p0.data(), blocks), track ? *track : cold,
                std::span<SurfaceJetBlock>(jet.data(), blocks), foils, foil_motion, orbital, orbital_rate);
    for (std::size_t i = 0; i < blocks; ++i) {
      StepCache::StripBlock& b = c.strips[i];
      b.zeta = jet[i].zeta;
      b.dzeta_dn = jet[i].dzeta_dn;
      b.dzeta_de = jet[i].dzeta_de;
      b.dzeta_dt = jet[i].dzeta_dt;
    }
    water_rudder += orbital[0];
    water_keel += orbital[1];
    c.fluid_rate_n = Double4{0.0, orbital_rate[0].x(), orbital_rate[1].x(), 0.0};
    c.fluid_rate_e = Double4{0.0, orbital_rate[0].y(), orbital_rate[1].y(), 0.0};
    c.fluid_rate_d = Double4{0.0, orbital_rate[0].z(), orbital_rate[1].z(), 0.0};
  } else {
    c.fluid_rate_n = c.fluid_rate_e = c.fluid_rate_d = Double4{};
  }
  // the wind moving with the weather (linear between its ticks)
  c.fluid_rate_n[0] = w.wind.rate_n.x();
  c.fluid_rate_e[0] = w.wind.rate_n.y();
  c.fluid_rate_d[0] = w.wind.rate_n.z();
  const Vec3& wind = w.wind.velocity_ref_n;
  const Vec3& current = w.current.velocity_n;
  c.fluid_n = Double4{wind.x(), water_rudder.x(), water_keel.x(), current.x()};
  c.fluid_e = Double4{wind.y(), water_rudder.y(), water_keel.y(), current.y()};
  c.fluid_d = Double4{wind.z(), water_rudder.z(), water_keel.z(), current.z()};
}

void forward(const BoatModel& m, const World& w, const BoatState& s, StepData& d) {
  StepCache c;
  prepare_step_cache(m, w, s, c);
  forward(m, w, s, c, d);
}

namespace {

// The state derivative into out and, with kTerms, every force term into *d
// (see forward()); without, d is unused (the inner RK4 stages). The total
// wrench is summed in the same order either way; with FMA contraction the two
// instantiations may still round differently in the last bits (measured: the
// bench condition's north position after 5000 steps moves by 3e-14 m).
template <bool kTerms>
inline __attribute__((always_inline)) void evaluate_forces(const BoatModel& m, const World& w,
                                                           const BoatState& s, const StepCache& c,
                                                           StepData* d, StateDerivative& out) {
  const Vec3 v = s.nu.head<3>();
  const Vec3 omega = s.nu.tail<3>();

  // kinematics: eta_dot = J(eta) nu (Fossen 2021, Ch. 2)
  const Angles an = near_angles(s, c);
  const Mat3 R = rotation(an);
  if constexpr (kTerms) {
    d->R = R;
    d->T = tzyx_from(an.cphi, an.sphi, an.cth, an.sth);
  }
  const Vec3 down_b = R.row(2).transpose();  // NED z axis in body axes
  out.eta_dot.head<3>() = R * v;
  out.eta_dot.tail<3>() = euler_rates(an.cphi, an.sphi, an.cth, an.sth, omega);

  // fluid velocities (orbital motion to first order in time) in body axes,
  // lanes as StepCache::fluid_*: R^T u
  const double dt = s.time_s - c.t0;
  const Double4 fluid_n = c.fluid_n + c.fluid_rate_n * dt;
  const Double4 fluid_e = c.fluid_e + c.fluid_rate_e * dt;
  const Double4 fluid_d = c.fluid_d + c.fluid_rate_d * dt;
  const Double4 fluid_x = R(0, 0) * fluid_n + R(1, 0) * fluid_e + R(2, 0) * fluid_d;
  const Double4 fluid_y = R(0, 1) * fluid_n + R(1, 1) * fluid_e + R(2, 1) * fluid_d;
  const Double4 fluid_z = R(0, 2) * fluid_n + R(1, 2) * fluid_e + R(2, 2) * fluid_d;

  // relative velocity nu_r = nu - nu_c (irrotational current, Fossen 2021, Ch. 10)
  const Vec3 v_c(fluid_x[kCurrent], fluid_y[kCurrent], fluid_z[kCurrent]);
  Vec6 nu_r;
  nu_r.head<3>() = v - v_c;
  nu_r.tail<3>() = omega;
  if constexpr (kTerms) d->nu_r = nu_r;

  // strip buoyancy over the surface (paper Fig. 9): sum_i F_i up at r_i,
  // i.e. force -(sum F_i) down_b and moment -(sum F_i r_i) x down_b
  Double4 f_sum{}, frx{}, fry{}, frz{}, zeta_sum{};
  for (int b = 0; b < c.strip_blocks; ++b) {
    const StepCache::StripBlock& k = c.strips[static_cast<std::size_t>(b)];
    Double4 depth = s.eta[2] + (R(2, 0) * k.x + R(2, 1) * k.y + R(2, 2) * k.z);  // axis below still water
    if (c.surface) {
      const Double4 dpn = s.eta[0] + (R(0, 0) * k.x + R(0, 1) * k.y + R(0, 2) * k.z) - k.p0n;
      const Double4 dpe = s.eta[1] + (R(1, 0) * k.x + R(1, 1) * k.y + R(1, 2) * k.z) - k.p0e;
      const Double4 zeta = k.zeta + k.dzeta_dn * dpn + k.dzeta_de * dpe + k.dzeta_dt * dt;
      depth += zeta;  // below the local surface
      zeta_sum += k.on * zeta;
    }
    // strip_buoyancy(): rho g (L/N) R^2 A/R^2 at h/R = (R + depth)/R
    const Double4 u = (m.strip_radius_m + depth) * c.inv_strip_radius;
    const Double4 fb = k.on * (c.strip_force_scale * segment_area_ratio(u));
    if constexpr (kTerms) {
      for (int j = 0; j < 4 && 4 * b + j < m.n_strips; ++j) {
        d->strip_axis_depth_m[static_cast<std::size_t>(4 * b + j)] = depth[j];
        d->strip_force_n[static_cast<std::size_t>(4 * b + j)] = fb[j];
      }
    }
    f_sum += fb;
    frx += fb * k.x;
    fry += fb * k.y;
    frz += fb * k.z;
  }
  const Double4 strip_sums = lane_sums(f_sum, frx, fry, frz);
  const double buoyancy = strip_sums[0];
  const Vec3 fr_sum(strip_sums[1], strip_sums[2], strip_sums[3]);
  // gravity at the CG and buoyancy together: (m g - sum F_i) down_b, (m g r_g - sum F_i r_i) x down_b
  const double mg = m.mass_kg * m.gravity;
  Vec6 tau;
  tau.head<3>() = (mg - buoyancy) * down_b;
  tau.tail<3>() = (mg * m.r_g - fr_sum).cross(down_b);
  if constexpr (kTerms) {
    d->tau.gravity = wrench(m.r_g, mg * down_b);
    d->tau.buoyancy.head<3>() = -buoyancy * down_b;
    d->tau.buoyancy.tail<3>() = -fr_sum.cross(down_b);
    d->wave_elevation_m = lane_sum(zeta_sum) / m.n_strips;
  }

  // hull hydrodynamics: damping and Coriolis terms (paper Eq. 1)
  const Vec6 damping = hull_damping(m, nu_r);
  const Vec6 rb_coriolis = -rigid_body_coriolis(m, s.nu);
  const Vec6 a_coriolis = m.added_mass_coriolis ? Vec6(-added_mass_coriolis(m, nu_r)) : Vec6::Zero();
  // steady current seen from the rotating body: nu_c_dot = [-omega x v_c; 0]
  const Vec6 current_inertia = c.current ? Vec6(m.m_a.leftCols<3>() * -omega.cross(v_c)) : Vec6::Zero();
  tau += damping + rb_coriolis + a_coriolis + current_inertia + c.propeller;
  if constexpr (kTerms) {
    d->tau.hull_damping = damping;
    d->tau.rigid_body_coriolis = rb_coriolis;
    d->tau.added_mass_coriolis = a_coriolis;
    d->tau.current_inertia = current_inertia;
    d->tau.propeller = c.propeller;  // thrust along the shaft at the propeller
  }

  // foils (lanes sail, rudder, keel): apparent flow at the centre of pressure
  // V_A = V_T - (v + omega x r_cp); the sail's chord along the boom, span along
  // the mast, wind at the CE height; rudder and keel in current + orbital motion
  const Vec3 sail_point = sail_ce(m, an.cboom, an.sboom);
  // height above still water, held at the profile floor (as WindField::shear_factor)
  const double height = std::max(point_height(s, R, sail_point), WindField::kMinHeight);
  const double shear = c.shear_f0 + c.shear_slope * (height - c.shear_h0);
  Double4 px = c.cp_x, py = c.cp_y, chord_x = c.chord_x, chord_y = c.chord_y;
  px[kSail] = sail_point.x();
  py[kSail] = sail_point.y();
  chord_x[kSail] = -an.cboom;
  chord_y[kSail] = an.sboom;
  const Double4& pz = c.cp_z;
  const Double4 scale{shear, 1.0, 1.0, 1.0};
  const Double4 flow_x = scale * fluid_x - (v.x() + (omega.y() * pz - omega.z() * py));
  const Double4 flow_y = scale * fluid_y - (v.y() + (omega.z() * px - omega.x() * pz));
  const FoilCoefficients* const coeffs[4] = {&m.sail.coeffs, &m.rudder.coeffs, &m.keel.coeffs, &m.keel.coeffs};
  const FoilLanes f = foil_forces(coeffs, c.foil_k, chord_x, chord_y, flow_x, flow_y);
  // foil moments r_cp x F with F in the x-y plane
  const Double4 foil_sums = lane_sums(f.fx, f.fy, -pz * f.fy, pz * f.fx);
  const Vec3 foil_force(foil_sums[0], foil_sums[1], 0.0);
  const Vec3 foil_moment(foil_sums[2], foil_sums[3], lane_sum(px * f.fy - py * f.fx));
  tau.head<3>() += foil_force;
  tau.tail<3>() += foil_moment;

  // windage: X = 1/2 rho c A_F |V| V_x, Y = 1/2 rho c A_L |V| V_y at the centre
  // of windage, V = apparent wind in the deck plane (Fossen 2021 §10.1)
  const Vec3& rw = m.windage_point;
  const double wx = c.windage_shear * fluid_x[kSail] - (v.x() + (omega.y() * rw.z() - omega.z() * rw.y()));
  const double wy = c.windage_shear * fluid_y[kSail] - (v.y() + (omega.z() * rw.x() - omega.x() * rw.z()));
  const double wspeed = std::sqrt(wx * wx + wy * wy);
  const Vec3 windage_force(m.windage_x * wspeed * wx, m.windage_y * wspeed * wy, 0.0);
  tau.head<3>() += windage_force;
  tau.tail<3>() += rw.cross(windage_force);
  if constexpr (kTerms) {
    FoilData* foil_data[3] = {&d->sail, &d->rudder, &d->keel};
    const Vec3 point[3] = {sail_point, m.rudder_cp, m.keel_cp};
    for (int j = 0; j < 3; ++j) {
      FoilData& o = *foil_data[j];
      o.point = point[j];
      o.flow = Vec3(flow_x[j], flow_y[j], 0.0);
      o.speed_mps = f.speed[j];
      o.alpha_rad = f.alpha[j];
      o.cl = f.cl[j];
      o.cd = f.cd[j];
      o.force = Vec3(f.fx[j], f.fy[j], 0.0);
    }
    d->tau.sail = wrench(sail_point, d->sail.force);
    d->tau.rudder = wrench(m.rudder_cp, d->rudder.force);
    d->tau.keel = wrench(m.keel_cp, d->keel.force);
    d->tau.windage = wrench(rw, windage_force);
    d->wind_at_ce_n = shear * w.wind.velocity_ref_n;
    d->tau.total = tau;
  }

  // (M_RB + M_A) nu_dot = sum of tau
  out.nu_dot = m.m_inv * tau;

  // boom hinge: I_b boom_ddot = M_aero + M_gravity - c_b boom_dot. The sail's
  // moment about the mast axis (up, -z_b; + swings the boom to starboard), and
  // the moment of the boom's weight.
  const Vec3 arm = sail_point - m.boom_pivot;
  const double moment_aero = -(arm.x() * f.fy[kSail] - arm.y() * f.fx[kSail]);
  const Vec3 w_b = m.boom_mass * m.gravity * down_b;
  const double moment_gravity = -m.boom_cg_along * (-an.cboom * w_b.y() - an.sboom * w_b.x());
  if constexpr (kTerms) {
    d->boom_moment_aero = moment_aero;
    d->boom_moment_gravity = moment_gravity;
  }
  out.boom_accel = (moment_aero + moment_gravity - m.boom_damping * s.boom_rate_radps) * c.inv_boom_inertia;
}

}  // namespace

void forward(const BoatModel& m, const World& w, const BoatState& s, const StepCache& c,
             StepData& d) {
  StateDerivative k;
  evaluate_forces<true>(m, w, s, c, &d, k);
  d.eta_dot = k.eta_dot;
  d.nu_dot = k.nu_dot;
  d.boom_accel = k.boom_accel;
}

void derivative(const BoatModel& m, const World& w, const BoatState& s, const StepCache& c,
                StateDerivative& out) {
  evaluate_forces<false>(m, w, s, c, nullptr, out);
}

}  // namespace brisa
