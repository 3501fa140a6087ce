#include "sim/physics/batch_step.h"

#include <algorithm>
#include <array>

#include "core/fast_trig.h"
#include "core/lane_pow.h"
#include "core/units.h"
#include "sim/actuators/actuators.h"
#include "sim/physics/dynamics.h"
#include "sim/physics/foil.h"
#include "sim/physics/hydrostatics.h"
#include "sim/physics/step.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in internal functions (see fast_trig.h)
#endif

namespace brisa {

namespace {

constexpr int kFoils = 4;  // StepCache's foil lanes: sail, rudder, keel, current
constexpr int kSail = 0, kRudder = 1, kKeel = 2, kCurrent = 3;

// a b + c, rounded once (the TU is built without implicit contraction)
template <class T>
inline T fm(const T& a, const T& b, const T& c) {
  return fma_lanes(a, b, c);
}
template <class T>
  requires(!std::is_same_v<T, double>)
inline T fm(double a, const T& b, const T& c) {
  return fma_lanes(lane_splat<T>(a), b, c);
}
// a . (x, y, z) for constant a: the strip and point transforms
template <class T>
inline T dot3(const T& x, const T& y, const T& z, const Vec3& a) {
  return fm(a.z(), z, fm(a.y(), y, x * a.x()));
}

template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// One boat (T = double) still runs the lane-wise kernels four-wide, over
// its own angles, strips and foils: their per-lane arithmetic is that of the
// four-boat lanes, so the bits are the same, at about the cost of step().
template <class T>
inline constexpr bool kOneBoat = std::is_same_v<T, double>;

inline std::array<SinCos, 4> sincos_of(double a, double b, double c, double d) {
  const SinCosOf<Double4> s = fast_sincos(Double4{a, b, c, d});
  return {{{s.sin[0], s.cos[0]}, {s.sin[1], s.cos[1]}, {s.sin[2], s.cos[2]}, {s.sin[3], s.cos[3]}}};
}

// The integrated variables of four boats, and the inputs of one RK4 stage
// that are not integrated: the sheet limit and its rate, the rudder's chord.
template <class T>
struct Lanes {
  T eta[6], nu[6], boom, boom_rate, time;
  T limit, limit_rate, rudder_cx, rudder_cy;
};
template <class T>
struct LaneDeriv {
  T eta_dot[6], nu_dot[6], boom_rate, boom_accel;
};

// StepCache of each boat, transposed: lane j = boat j (the foil and strip
// lanes of StepCache become arrays).
template <class T>
struct LaneCache {
  bool surface = false, current = false;  // in any lane
  T t0, shear_h0, shear_f0, shear_slope, windage_shear;
  T fluid_n[kFoils], fluid_e[kFoils], fluid_d[kFoils];
  T rate_n[kFoils], rate_e[kFoils], rate_d[kFoils];
  T propeller[6];
  std::array<T, BoatModel::kMaxStrips> p0n, p0e, zeta, dzeta_dn, dzeta_de, dzeta_dt;
};

// The sail's centre of effort: along the boom from the gooseneck, above it.
template <class T>
inline V3<T> sail_point(const BoatModel& m, const SinCosOf<T>& boom) {
  return {m.boom_pivot.x() - m.sail_ce_along * boom.cos, m.boom_pivot.y() + m.sail_ce_along * boom.sin,
          lane_splat<T>(m.boom_pivot.z() - m.sail_ce_above)};
}

// The step's constants of each lane (prepare_step_cache() of dynamics.cc
// for four boats at once): the wind-shear factor at the sail's centre of
// effort and its slope, the factor at the centre of windage, the rudder's
// chord, the fluid velocities and their rates, the propeller's wrench; the
// sea (the strips' surface, the foils' orbital flow) from the boat's own
// StepCache when its world has waves.
template <class T>
void prepare_lanes(const BoatModel& m, std::span<const BatchBoat> boats, const int* src, const StepCache* sea,
                   Lanes<T>& s, LaneCache<T>& lc) {
  T rudder;
  for (int j = 0; j < kLanesOf<T>; ++j) lane_set(rudder, j, boats[src[j]].state->rudder_rad);
  SinCosOf<T> phi, th, boom, rc;  // rc: the rudder angle, + = trailing edge to starboard
  if constexpr (kOneBoat<T>) {
    const auto q = sincos_of(s.eta[3], s.eta[4], s.boom, rudder);
    phi = q[0], th = q[1], boom = q[2], rc = q[3];
  } else {
    phi = fast_sincos(s.eta[3]), th = fast_sincos(s.eta[4]), boom = fast_sincos(s.boom), rc = fast_sincos(rudder);
  }
  const T r20 = 0.0 - th.sin, r21 = th.cos * phi.sin, r22 = th.cos * phi.cos;
  const V3<T> ce = sail_point(m, boom);
  const T h_sail = 0.0 - (s.eta[2] + fm(r22, ce.z, fm(r21, ce.y, r20 * ce.x)));
  const T h_windage = 0.0 - (s.eta[2] + dot3(r20, r21, r22, m.windage_point));
  s.rudder_cx = 0.0 - rc.cos;
  s.rudder_cy = rc.sin;
  lc.t0 = s.time;
  // the wind profile (h / h_ref)^alpha at both heights (WindField::shear_factor)
  T alpha, inv_ref;
  for (int j = 0; j < kLanesOf<T>; ++j) {
    const WindField& wind = boats[src[j]].world->wind;
    lane_set(alpha, j, wind.shear_exponent);
    lane_set(inv_ref, j, 1.0 / wind.reference_height_m);
  }
  const T h0 = h_sail > WindField::kMinHeight ? h_sail : WindField::kMinHeight;
  const T hw = h_windage > WindField::kMinHeight ? h_windage : WindField::kMinHeight;
  const auto uniform = alpha == 0.0;
  lc.shear_h0 = h0;
  T f0, fw;
  if constexpr (kOneBoat<T>) {
    const auto f = boats[src[0]].world->wind.shear_factors(h0, hw);
    f0 = f[0], fw = f[1];
  } else {
    f0 = lane_pow(h0 * inv_ref, alpha), fw = lane_pow(hw * inv_ref, alpha);
  }
  lc.shear_f0 = uniform ? 1.0 : f0;
  lc.shear_slope = lc.shear_f0 * alpha / h0;
  lc.windage_shear = uniform ? 1.0 : fw;
  for (int j = 0; j < kLanesOf<T>; ++j) {
    const BatchBoat& b = boats[src[j]];
    const WindField& wind = b.world->wind;
    const Vec3& current = b.world->current.velocity_n;
    lc.current = lc.current || current != Vec3::Zero();
    const StepCache* c = b.world->waves.n > 0 ? &sea[src[j]] : nullptr;
    lc.surface = lc.surface || c;
    const Vec3 water[2] = {c ? Vec3(c->fluid_n[kRudder], c->fluid_e[kRudder], c->fluid_d[kRudder]) : current,
                           c ? Vec3(c->fluid_n[kKeel], c->fluid_e[kKeel], c->fluid_d[kKeel]) : current};
    const Vec3 fluid[kFoils] = {wind.velocity_ref_n, water[0], water[1], current};
    const Vec3 rate[kFoils] = {
        wind.rate_n, c ? Vec3(c->fluid_rate_n[kRudder], c->fluid_rate_e[kRudder], c->fluid_rate_d[kRudder]) : Vec3::Zero(),
        c ? Vec3(c->fluid_rate_n[kKeel], c->fluid_rate_e[kKeel], c->fluid_rate_d[kKeel]) : Vec3::Zero(), Vec3::Zero()};
    for (int f = 0; f < kFoils; ++f) {
      lane_set(lc.fluid_n[f], j, fluid[f].x());
      lane_set(lc.fluid_e[f], j, fluid[f].y());
      lane_set(lc.fluid_d[f], j, fluid[f].z());
      lane_set(lc.rate_n[f], j, rate[f].x());
      lane_set(lc.rate_e[f], j, rate[f].y());
      lane_set(lc.rate_d[f], j, rate[f].z());
    }
    // thrust along the shaft at the propeller: [F; r x F]
    const Vec3 thrust(m.thrust(b.state->propeller_level), 0.0, 0.0);
    const Vec3 moment = m.propeller_pos.cross(thrust);
    for (int i = 0; i < 3; ++i) {
      lane_set(lc.propeller[i], j, thrust[i]);
      lane_set(lc.propeller[3 + i], j, moment[i]);
    }
    for (int i = 0; i < m.n_strips; ++i) {  // calm water: the still surface (zeta = 0)
      const auto k = static_cast<std::size_t>(i);
      const StepCache::StripBlock* q = c ? &c->strips[k / 4] : nullptr;
      const int l = i % 4;
      lane_set(lc.p0n[k], j, q ? q->p0n[l] : 0.0);
      lane_set(lc.p0e[k], j, q ? q->p0e[l] : 0.0);
      lane_set(lc.zeta[k], j, q ? q->zeta[l] : 0.0);
      lane_set(lc.dzeta_dn[k], j, q ? q->dzeta_dn[l] : 0.0);
      lane_set(lc.dzeta_de[k], j, q ? q->dzeta_de[l] : 0.0);
      lane_set(lc.dzeta_dt[k], j, q ? q->dzeta_dt[l] : 0.0);
    }
  }
}

// The state derivative of four boats: evaluate_forces() of dynamics.cc (paper
// Eq. 1; the sources are cited there) with boat j in lane j, then the sheet
// as a one-sided stop (pin_boom of step.cc).
template <class T>
LaneDeriv<T> evaluate(const BoatModel& m, const LaneCache<T>& c, const Lanes<T>& s) {
  LaneDeriv<T> out;
  const V3<T> v{s.nu[0], s.nu[1], s.nu[2]};
  const V3<T> w{s.nu[3], s.nu[4], s.nu[5]};

  // kinematics: eta_dot = J(eta) nu
  SinCosOf<T> phi, th, psi, boom;
  if constexpr (kOneBoat<T>) {
    const auto q = sincos_of(s.eta[3], s.eta[4], s.eta[5], s.boom);
    phi = q[0], th = q[1], psi = q[2], boom = q[3];
  } else {
    phi = fast_sincos(s.eta[3]), th = fast_sincos(s.eta[4]), psi = fast_sincos(s.eta[5]), boom = fast_sincos(s.boom);
  }
  const T cphi = phi.cos, sphi = phi.sin, cth = th.cos, sth = th.sin, cpsi = psi.cos, spsi = psi.sin;
  const T r00 = cpsi * cth, r01 = -spsi * cphi + cpsi * sth * sphi, r02 = spsi * sphi + cpsi * cphi * sth;
  const T r10 = spsi * cth, r11 = cpsi * cphi + sphi * sth * spsi, r12 = -cpsi * sphi + sth * spsi * cphi;
  const T r20 = 0.0 - sth, r21 = cth * sphi, r22 = cth * cphi;
  out.eta_dot[0] = fm(r02, v.z, fm(r01, v.y, r00 * v.x));
  out.eta_dot[1] = fm(r12, v.z, fm(r11, v.y, r10 * v.x));
  out.eta_dot[2] = fm(r22, v.z, fm(r21, v.y, r20 * v.x));
  const T ea = w.y * sphi + w.z * cphi, eb = ea / cth;
  out.eta_dot[3] = w.x + eb * sth;
  out.eta_dot[4] = w.y * cphi - w.z * sphi;
  out.eta_dot[5] = eb;
  const V3<T> down_b{r20, r21, r22};

  // fluid velocities in body axes (orbital flow and wind to first order in time)
  const T dt = s.time - c.t0;
  V3<T> fluid[kFoils];
  for (int f = 0; f < kFoils; ++f) {
    if (f == kCurrent && !c.current) {
      fluid[f] = V3<T>{};
      continue;
    }
    const T fn = fm(c.rate_n[f], dt, c.fluid_n[f]), fe = fm(c.rate_e[f], dt, c.fluid_e[f]),
            fd = fm(c.rate_d[f], dt, c.fluid_d[f]);
    fluid[f] = V3<T>{fm(r20, fd, fm(r10, fe, r00 * fn)), fm(r21, fd, fm(r11, fe, r01 * fn)),
                     fm(r22, fd, fm(r12, fe, r02 * fn))};
  }
  const V3<T>& v_c = fluid[kCurrent];
  const V3<T> vr{v.x - v_c.x, v.y - v_c.y, v.z - v_c.z};  // nu_r = nu - nu_c

  // strip buoyancy over the surface, gravity at the CG
  T f_sum{}, frx{}, fry{}, frz{};
  const T radius = T{} + m.strip_radius_m, inv_radius = T{} + 1.0 / m.strip_radius_m;
  const double force_scale = m.rho_g_water * m.strip_length_m * m.strip_radius_m * m.strip_radius_m;
  const auto add_strip = [&](const Vec3& r, const T& fb) {
    f_sum += fb;
    frx = fm(r.x(), fb, frx);
    fry = fm(r.y(), fb, fry);
    frz = fm(r.z(), fb, frz);
  };
  if constexpr (kOneBoat<T>) {  // four strips at once (padding repeats the last strip)
    for (int b = 0; b < m.n_strips; b += 4) {
      Double4 rx, ry, rz, p0n, p0e, zeta, dzn, dze, dzt;
      for (int q = 0; q < 4; ++q) {
        const auto k = static_cast<std::size_t>(std::min(b + q, m.n_strips - 1));
        rx[q] = m.strip_pos[k].x(), ry[q] = m.strip_pos[k].y(), rz[q] = m.strip_pos[k].z();
        p0n[q] = c.p0n[k], p0e[q] = c.p0e[k], zeta[q] = c.zeta[k];
        dzn[q] = c.dzeta_dn[k], dze[q] = c.dzeta_de[k], dzt[q] = c.dzeta_dt[k];
      }
      const auto at = [](double x) { return lane_splat<Double4>(x); };
      Double4 depth = s.eta[2] + fm(rz, at(r22), fm(ry, at(r21), r20 * rx));
      if (c.surface) {
        const Double4 dpn = s.eta[0] + fm(rz, at(r02), fm(ry, at(r01), r00 * rx)) - p0n;
        const Double4 dpe = s.eta[1] + fm(rz, at(r12), fm(ry, at(r11), r10 * rx)) - p0e;
        depth += fm(dzt, at(dt), fm(dze, dpe, fm(dzn, dpn, zeta)));
      }
      const Double4 fb = force_scale * segment_area_ratio((radius + depth) * inv_radius);
      for (int q = 0; q < 4 && b + q < m.n_strips; ++q) add_strip(m.strip_pos[static_cast<std::size_t>(b + q)], fb[q]);
    }
  } else {  // one strip of four boats at a time
    for (int i = 0; i < m.n_strips; ++i) {
      const Vec3& r = m.strip_pos[static_cast<std::size_t>(i)];
      const auto k = static_cast<std::size_t>(i);
      T depth = s.eta[2] + dot3(r20, r21, r22, r);
      if (c.surface) {
        const T dpn = s.eta[0] + dot3(r00, r01, r02, r) - c.p0n[k];
        const T dpe = s.eta[1] + dot3(r10, r11, r12, r) - c.p0e[k];
        depth += fm(c.dzeta_dt[k], dt, fm(c.dzeta_de[k], dpe, fm(c.dzeta_dn[k], dpn, c.zeta[k])));
      }
      add_strip(r, force_scale * segment_area_ratio((radius + depth) * inv_radius));
    }
  }
  // gravity at the CG and buoyancy together
  const T mg = T{} + m.mass_kg * m.gravity;
  const V3<T> fr{fma_lanes(mg, T{} + m.r_g.x(), -frx), fma_lanes(mg, T{} + m.r_g.y(), -fry),
                 fma_lanes(mg, T{} + m.r_g.z(), -frz)};
  const T net = mg - f_sum;
  T tau[6] = {net * down_b.x, net * down_b.y, net * down_b.z};
  const V3<T> gm = cross(fr, down_b);
  tau[3] = gm.x;
  tau[4] = gm.y;
  tau[5] = gm.z;

  // hull damping -D(nu_r) nu_r, surge scaled astern
  const T nur[6] = {vr.x, vr.y, vr.z, w.x, w.y, w.z};
  for (int i = 0; i < 6; ++i) {
    const T a = nur[i] < 0.0 ? -nur[i] : nur[i];
    T d = -(m.d_lin[i] + m.d_quad[i] * a) * nur[i];
    if (i == 0) d = nur[0] < 0.0 ? d * m.astern_surge_factor : d;
    tau[i] += d;
  }
  // -C_RB(nu) nu about the body origin
  {
    const V3<T> rg{T{} + m.r_g.x(), T{} + m.r_g.y(), T{} + m.r_g.z()};
    const V3<T> wv = cross(w, v);
    const V3<T> wwr = cross(w, cross(w, rg));
    const Mat3& io = m.inertia_o;
    const V3<T> iw{dot3(w.x, w.y, w.z, Vec3(io.row(0))), dot3(w.x, w.y, w.z, Vec3(io.row(1))),
                   dot3(w.x, w.y, w.z, Vec3(io.row(2)))};
    const V3<T> rwv = cross(rg, wv), wiw = cross(w, iw);
    tau[0] -= m.mass_kg * (wv.x + wwr.x);
    tau[1] -= m.mass_kg * (wv.y + wwr.y);
    tau[2] -= m.mass_kg * (wv.z + wwr.z);
    tau[3] -= m.mass_kg * rwv.x + wiw.x;
    tau[4] -= m.mass_kg * rwv.y + wiw.y;
    tau[5] -= m.mass_kg * rwv.z + wiw.z;
  }
  // -C_A(nu_r) nu_r: [a; b] = M_A nu_r (M_A diagonal), [w x a; v_r x a + w x b]
  if (m.added_mass_coriolis) {
    T ab[6];
    for (int i = 0; i < 6; ++i) ab[i] = m.m_a(i, i) * nur[i];
    const V3<T> a{ab[0], ab[1], ab[2]}, b{ab[3], ab[4], ab[5]};
    const V3<T> wa = cross(w, a), va = cross(vr, a), wb = cross(w, b);
    tau[0] -= wa.x;
    tau[1] -= wa.y;
    tau[2] -= wa.z;
    tau[3] -= va.x + wb.x;
    tau[4] -= va.y + wb.y;
    tau[5] -= va.z + wb.z;
  }
  // steady current seen from the rotating body: M_A [-omega x v_c; 0]
  if (c.current) {
    const V3<T> wc = cross(w, v_c);
    for (int i = 0; i < 6; ++i) tau[i] -= m.m_a(i, 0) * wc.x + m.m_a(i, 1) * wc.y + m.m_a(i, 2) * wc.z;
  }
  for (int i = 0; i < 6; ++i) tau[i] += c.propeller[i];

  // foils: apparent flow at the centre of pressure; the sail's centre of
  // effort and chord follow the boom, the wind is taken at its height
  const V3<T> ce = sail_point(m, boom);
  const T &sail_x = ce.x, &sail_y = ce.y;
  const double sail_z = m.boom_pivot.z() - m.sail_ce_above;
  T height = 0.0 - (s.eta[2] + fm(r22, ce.z, fm(r21, sail_y, r20 * sail_x)));
  height = height > WindField::kMinHeight ? height : WindField::kMinHeight;
  const T shear = c.shear_f0 + c.shear_slope * (height - c.shear_h0);
  struct FoilIn {
    const Foil* foil;
    T px, py, cx, cy;
    double pz;
  };
  const FoilIn foils[3] = {
      {&m.sail, sail_x, sail_y, -boom.cos, boom.sin, sail_z},
      {&m.rudder, T{} + m.rudder_cp.x(), T{} + m.rudder_cp.y(), s.rudder_cx, s.rudder_cy, m.rudder_cp.z()},
      {&m.keel, T{} + m.keel_cp.x(), T{} + m.keel_cp.y(), T{} - 1.0, T{}, m.keel_cp.z()}};
  FoilLanesOf<T> fl[3];
  T flow_x[3], flow_y[3];
  for (int f = 0; f < 3; ++f) {
    const FoilIn& in = foils[f];
    const T scale = f == kSail ? shear : T{} + 1.0;
    flow_x[f] = scale * fluid[f].x - (v.x + (w.y * in.pz - w.z * in.py));
    flow_y[f] = scale * fluid[f].y - (v.y + (w.z * in.px - w.x * in.pz));
  }
  if constexpr (kOneBoat<T>) {  // the three foils at once (the fourth lane repeats the keel)
    const FoilCoefficients* const coeffs[4] = {&m.sail.coeffs, &m.rudder.coeffs, &m.keel.coeffs, &m.keel.coeffs};
    const auto lanes = [&](auto field) {
      return Double4{field(foils[0]), field(foils[1]), field(foils[2]), field(foils[2])};
    };
    const Double4 k = lanes([](const FoilIn& in) { return in.foil->half_rho_area; });
    const Double4 cx = lanes([](const FoilIn& in) { return in.cx; });
    const Double4 cy = lanes([](const FoilIn& in) { return in.cy; });
    const FoilLanes all = foil_forces(coeffs, k, cx, cy, Double4{flow_x[0], flow_x[1], flow_x[2], flow_x[2]},
                                      Double4{flow_y[0], flow_y[1], flow_y[2], flow_y[2]});
    for (int f = 0; f < 3; ++f) fl[f] = {all.fx[f], all.fy[f], all.speed[f], all.alpha[f], all.cl[f], all.cd[f]};
  } else {
    for (int f = 0; f < 3; ++f) {
      const FoilCoefficients* const coeffs[4] = {&foils[f].foil->coeffs, &foils[f].foil->coeffs,
                                                 &foils[f].foil->coeffs, &foils[f].foil->coeffs};
      fl[f] = foil_forces(coeffs, T{} + foils[f].foil->half_rho_area, foils[f].cx, foils[f].cy, flow_x[f], flow_y[f]);
    }
  }
  T fx{}, fy{}, mx{}, my{}, mz{};
  for (int f = 0; f < 3; ++f) {
    const FoilIn& in = foils[f];
    fx += fl[f].fx;
    fy += fl[f].fy;
    mx = fma_lanes(T{} - in.pz, fl[f].fy, mx);
    my = fma_lanes(T{} + in.pz, fl[f].fx, my);
    mz += fma_lanes(in.px, fl[f].fy, -(in.py * fl[f].fx));
  }
  tau[0] += fx;
  tau[1] += fy;
  tau[3] += mx;
  tau[4] += my;
  tau[5] += mz;

  // windage at the centre of windage, apparent wind in the deck plane
  const Vec3& rw = m.windage_point;
  const T wx = c.windage_shear * fluid[kSail].x - (v.x + (w.y * rw.z() - w.z * rw.y()));
  const T wy = c.windage_shear * fluid[kSail].y - (v.y + (w.z * rw.x() - w.x * rw.z()));
  const T wspeed = sqrt4(wx * wx + wy * wy);
  const T wfx = m.windage_x * wspeed * wx, wfy = m.windage_y * wspeed * wy;
  tau[0] += wfx;
  tau[1] += wfy;
  tau[3] += -rw.z() * wfy;
  tau[4] += rw.z() * wfx;
  tau[5] += rw.x() * wfy - rw.y() * wfx;

  // (M_RB + M_A) nu_dot = tau
  for (int i = 0; i < 6; ++i) {
    T sum = m.m_inv(i, 0) * tau[0];
    for (int q = 1; q < 6; ++q) sum = fm(m.m_inv(i, q), tau[q], sum);
    out.nu_dot[i] = sum;
  }

  // boom hinge: aerodynamic moment about the mast, the boom's weight, damping
  const T arm_x = sail_x - m.boom_pivot.x(), arm_y = sail_y - m.boom_pivot.y();
  const T moment_aero = -(arm_x * fl[kSail].fy - arm_y * fl[kSail].fx);
  const double wgt = m.boom_mass * m.gravity;
  const T moment_gravity = -m.boom_cg_along * (-boom.cos * (wgt * down_b.y) - boom.sin * (wgt * down_b.x));
  out.boom_rate = s.boom_rate;
  out.boom_accel = (moment_aero + moment_gravity - m.boom_damping * s.boom_rate) * (1.0 / m.boom_inertia);

  // the sheet: pressed against its stop, the boom moves with it
  const auto out_stbd = (s.boom >= s.limit) & (out.boom_rate >= s.limit_rate) & (out.boom_accel > 0.0);
  const auto out_port = (s.boom <= -s.limit) & (out.boom_rate <= -s.limit_rate) & (out.boom_accel < 0.0);
  out.boom_rate = out_stbd ? s.limit_rate : (out_port ? -s.limit_rate : out.boom_rate);
  out.boom_accel = (out_stbd | out_port) ? T{} : out.boom_accel;
  return out;
}

// x = base + h k on the integrated variables.
template <class T>
void advance(const Lanes<T>& base, const LaneDeriv<T>& k, double h, Lanes<T>& x) {
  for (int i = 0; i < 6; ++i) {
    x.eta[i] = fm(h, k.eta_dot[i], base.eta[i]);
    x.nu[i] = fm(h, k.nu_dot[i], base.nu[i]);
  }
  x.boom = fm(h, k.boom_rate, base.boom);
  x.boom_rate = fm(h, k.boom_accel, base.boom_rate);
}

// The per-boat part of step() before the stages; false when the boat does
// not move (diverged before, or a bad state handed in: flagged).
bool begin_step(const BoatModel& m, const BatchBoat& b, BoatState& start, ActuatorMotion& rudder,
                ActuatorMotion& sheet, StepCache& c) {
  BoatState& s = *b.state;
  if (s.diverged) return false;
  if (!state_ok(s)) {
    s.diverged = true;
    return false;
  }
  start = s;
  rudder = rudder_motion(m, s.rudder_rad, b.actuation->rudder_rad);
  sheet = sheet_motion(m, s.sheet_limit_rad, b.actuation->sheet_rad);
  s.propeller_level = propeller_level(m, b.actuation->propeller);
  hold_boom_in_sheet(s, sheet.rate_at(0.0));
  if (b.world->waves.n > 0) prepare_step_cache(m, *b.world, s, c, b.track);  // the sea terms
  return true;
}

// step_batch() with boat j in lane j of T (kLanesOf<T> >= boats.size()).
template <class T>
void step_lanes(const BoatModel& m, double dt, std::span<const BatchBoat> boats) {
  constexpr int kL = kLanesOf<T>;
  const int n = static_cast<int>(boats.size());
  std::array<ActuatorMotion, kL> rudder, sheet;
  std::array<StepCache, kL> cache;
  std::array<BoatState, kL> start;
  std::array<int, kL> src{};  // the boat each lane computes (idle lanes repeat a moving one)
  std::array<bool, kL> moving{};
  int first = -1;
  for (int j = 0; j < n; ++j) {
    moving[j] = begin_step(m, boats[j], start[j], rudder[j], sheet[j], cache[j]);
    if (moving[j] && first < 0) first = j;
  }
  if (first < 0) return;
  for (int j = 0; j < kL; ++j) src[j] = j < n && moving[j] ? j : first;

  LaneCache<T> lc;
  Lanes<T> s0;
  T r_half, r_end, lim_half, lim_end, lr0, lr_half, lr_end;
  for (int j = 0; j < kL; ++j) {
    const int b = src[j];
    const BoatState& s = *boats[b].state;
    for (int i = 0; i < 6; ++i) {
      lane_set(s0.eta[i], j, s.eta[i]);
      lane_set(s0.nu[i], j, s.nu[i]);
    }
    lane_set(s0.boom, j, s.boom_rad);
    lane_set(s0.boom_rate, j, s.boom_rate_radps);
    lane_set(s0.time, j, s.time_s);
    lane_set(s0.limit, j, s.sheet_limit_rad);
    lane_set(r_half, j, rudder[b].at(0.5 * dt));
    lane_set(r_end, j, rudder[b].at(dt));
    lane_set(lim_half, j, sheet[b].at(0.5 * dt));
    lane_set(lim_end, j, sheet[b].at(dt));
    lane_set(lr0, j, sheet[b].rate_at(0.0));
    lane_set(lr_half, j, sheet[b].rate_at(0.5 * dt));
    lane_set(lr_end, j, sheet[b].rate_at(dt));
  }
  prepare_lanes(m, boats, src.data(), cache.data(), s0, lc);
  SinCosOf<T> rh, re;
  if constexpr (kOneBoat<T>) {
    const auto q = sincos_of(r_half, r_end, r_end, r_end);
    rh = q[0], re = q[1];
  } else {
    rh = fast_sincos(r_half), re = fast_sincos(r_end);
  }

  // classic RK4, as step()
  s0.limit_rate = lr0;
  const LaneDeriv<T> k1 = evaluate(m, lc, s0);
  Lanes<T> x = s0;
  x.time = s0.time + 0.5 * dt;
  x.limit = lim_half;
  x.limit_rate = lr_half;
  x.rudder_cx = 0.0 - rh.cos;
  x.rudder_cy = rh.sin;
  advance(s0, k1, 0.5 * dt, x);
  const LaneDeriv<T> k2 = evaluate(m, lc, x);
  advance(s0, k2, 0.5 * dt, x);
  const LaneDeriv<T> k3 = evaluate(m, lc, x);
  x.time = s0.time + dt;
  x.limit = lim_end;
  x.limit_rate = lr_end;
  x.rudder_cx = 0.0 - re.cos;
  x.rudder_cy = re.sin;
  advance(s0, k3, dt, x);
  const LaneDeriv<T> k4 = evaluate(m, lc, x);

  // explicit FMAs, as in evaluate()
  const T h6 = lane_splat<T>(dt / 6.0), two = lane_splat<T>(2.0);
  const auto rk4 = [&](const T& y, const T& a, const T& b, const T& c, const T& d) {
    return fma_lanes(h6, fma_lanes(two, c, fma_lanes(two, b, a)) + d, y);
  };
  Lanes<T> e = s0;
  for (int i = 0; i < 6; ++i) {
    e.eta[i] = rk4(s0.eta[i], k1.eta_dot[i], k2.eta_dot[i], k3.eta_dot[i], k4.eta_dot[i]);
    e.nu[i] = rk4(s0.nu[i], k1.nu_dot[i], k2.nu_dot[i], k3.nu_dot[i], k4.nu_dot[i]);
  }
  e.boom = rk4(s0.boom, k1.boom_rate, k2.boom_rate, k3.boom_rate, k4.boom_rate);
  e.boom_rate = rk4(s0.boom_rate, k1.boom_accel, k2.boom_accel, k3.boom_accel, k4.boom_accel);

  for (int j = 0; j < n; ++j) {
    if (!moving[j]) continue;
    BoatState& s = *boats[j].state;
    for (int i = 0; i < 6; ++i) {
      s.eta[i] = lane_get(e.eta[i], j);
      s.nu[i] = lane_get(e.nu[i], j);
    }
    s.boom_rad = lane_get(e.boom, j);
    s.boom_rate_radps = lane_get(e.boom_rate, j);
    s.time_s = start[j].time_s + dt;
    s.eta[5] = wrap_pi(s.eta[5]);
    s.rudder_rad = lane_get(r_end, j);
    s.sheet_limit_rad = lane_get(lim_end, j);
    hold_boom_in_sheet(s, lane_get(lr_end, j));  // inelastic stop at the sheet limit
    keep_or_flag(s, start[j], boats[j].track);
  }
}

}  // namespace

void step_batch(const BoatModel& m, double dt, std::span<const BatchBoat> boats) {
  while (boats.size() > static_cast<std::size_t>(kBatchLanes)) {  // more boats: batches of four
    step_lanes<Double4>(m, dt, boats.first(kBatchLanes));
    boats = boats.subspan(kBatchLanes);
  }
  if (boats.size() == 1)
    step_lanes<double>(m, dt, boats);
  else if (!boats.empty())
    step_lanes<Double4>(m, dt, boats);
}

}  // namespace brisa
