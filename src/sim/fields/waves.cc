// Sea surface: spectrum -> Gerstner components, and the fast evaluators.
// Equations and their sources: docs/waves.md.
#include "sim/fields/waves.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "core/rng.h"
#include "core/units.h"
#include "sim/fields/fast_trig.h"
#include "sim/fields/spectrum.h"

namespace brisa {
namespace {

constexpr int kMax = WaveField::kMaxComponents;
constexpr int kLanes = 4;  // doubles per AVX2 register; sums keep kLanes partial accumulators
static_assert(kMax % kLanes == 0);

// ---------------------------------------------------------------- building

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("make_wave_field: ") + what);
}

// Quantile of the raised-cosine spread density (1 + cos(pi v)) / 2 on [-1, 1]
// (a cos^2 law, like cos-2s but with compact support): solves
// F(v) = (v + 1)/2 + sin(pi v)/(2 pi) = u by bisection (F is monotone).
double raised_cosine_quantile(double u) {
  double lo = -1.0;
  double hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double v = 0.5 * (lo + hi);
    const double f = 0.5 * (v + 1.0) + std::sin(kPi * v) / kTwoPi;
    (f < u ? lo : hi) = v;
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------- evaluation

// Per-call copy of the components at time t, zero-padded to a multiple of
// kLanes so every loop runs whole vectors; fixed-size stack arrays.
struct Components {
  int n4 = 0;              // padded count
  bool displaced = false;  // some horizontal displacement (q_i a_i != 0)
  alignas(32) double kn[kMax];
  alignas(32) double ke[kMax];
  alignas(32) double kmag[kMax];
  alignas(32) double inv_k[kMax];   // 1/|k|
  alignas(32) double theta0[kMax];  // phase_i - omega_i t
  alignas(32) double dn[kMax];      // q_i a_i khat_i: horizontal displacement amplitude
  alignas(32) double de[kMax];
  alignas(32) double a[kMax];
  alignas(32) double omega[kMax];
};

void prepare(const WaveField& w, double t, Components& c) {
  const int n = std::clamp(w.n, 0, kMax);
  c.n4 = (n + kLanes - 1) / kLanes * kLanes;
  int any = 0;
  for (int b = 0; b < c.n4; b += kLanes) {
    for (int i = b; i < b + kLanes; ++i) {
    const bool live = i < n;  // branch-free selects, the loop vectorises
    const double kn = live ? w.kn[i] : 0.0;
    const double ke = live ? w.ke[i] : 0.0;
    const double a = live ? w.a[i] : 0.0;
    const double om = live ? w.omega[i] : 0.0;
    const double qa = live ? w.q[i] * w.a[i] : 0.0;
    const double k2 = kn * kn + ke * ke;
    const double inv_k = fast_rsqrt(k2);  // finite for k2 = 0, where it multiplies zeros
    const double km = k2 * inv_k;
    const double f = qa * inv_k;  // q a / |k|
    c.kn[i] = kn;
    c.ke[i] = ke;
    c.kmag[i] = km;
    c.inv_k[i] = inv_k;
    c.theta0[i] = (live ? w.phase[i] : 0.0) - om * t;
    c.dn[i] = f * kn;
    c.de[i] = f * ke;
    c.a[i] = a;
    c.omega[i] = om;
    any |= qa != 0.0;
    }
  }
  c.displaced = any != 0;
}

// sin and cos of theta_i at reference point (pn, pe), all components.
void phase_sincos(const Components& c, double pn, double pe, double* s, double* co) {
  for (int i = 0; i < c.n4; i += kLanes) {
    for (int j = i; j < i + kLanes; ++j) {  // whole vectors: also vectorises at -O2
      const SinCos sc = fast_sincos(c.kn[j] * pn + c.ke[j] * pe + c.theta0[j]);
      s[j] = sc.sin;
      co[j] = sc.cos;
    }
  }
}

// sum_i x_i y_i in a fixed order (kLanes partial sums), so the result is the
// same bits whether or not the compiler vectorises.
double dot(const double* x, const double* y, int n4) {
  double acc[kLanes] = {};
  for (int i = 0; i < n4; i += kLanes)
    for (int j = 0; j < kLanes; ++j) acc[j] += x[i + j] * y[i + j];
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

// Reference point P0 under horizontal point x: fixed-point iteration
// P0 <- x + sum_i q_i a_i khat_i sin(theta_i(P0)) (inverse of Eq. 6). On
// return s/co hold sin/cos of theta_i at the returned P0.
struct Reference {
  double north;
  double east;
};
Reference invert(const Components& c, int iterations, double north, double east, double* s, double* co) {
  Reference p{north, east};
  if (c.displaced) {
    for (int it = 0; it < iterations; ++it) {
      phase_sincos(c, p.north, p.east, s, co);
      p = {north + dot(c.dn, s, c.n4), east + dot(c.de, s, c.n4)};
    }
  }
  phase_sincos(c, p.north, p.east, s, co);
  return p;
}

}  // namespace

WaveField make_wave_field(const WaveSpectrumParams& p, double gravity_mps2) {
  require(std::isfinite(gravity_mps2) && gravity_mps2 > 0.0, "gravity must be > 0");
  require(std::isfinite(p.significant_height_m) && p.significant_height_m >= 0.0,
          "significant_height_m must be >= 0");
  require(std::isfinite(p.peak_period_s) && p.peak_period_s > 0.0, "peak_period_s must be > 0");
  require(std::isfinite(p.from_deg), "from_deg must be finite");
  require(std::isfinite(p.spread_deg) && p.spread_deg >= 0.0 && p.spread_deg <= 180.0,
          "spread_deg must be in [0, 180]");
  require(std::isfinite(p.steepness) && p.steepness >= 0.0 && p.steepness <= 1.0, "steepness must be in [0, 1]");
  require(p.spectrum != WaveSpectrum::jonswap || (std::isfinite(p.gamma) && p.gamma >= 1.0 && p.gamma <= 10.0),
          "gamma must be in [1, 10]");

  WaveField w;
  w.gravity_mps2 = gravity_mps2;
  const int n = std::clamp(p.components, 0, kMax);
  if (n == 0 || p.significant_height_m == 0.0) return w;  // calm

  std::array<double, kMax> omega{};
  equal_energy_frequencies(p, std::span<double>(omega.data(), n));
  // Equal-energy bins: each carries m0 / n, so a_i = sqrt(2 m0 / n) and the
  // discrete m0 = sum a_i^2 / 2 = H_s^2 / 16 exactly.
  const double m0 = p.significant_height_m * p.significant_height_m / 16.0;
  const double amplitude = std::sqrt(2.0 * m0 / n);
  const double to_rad = deg2rad(p.from_deg + 180.0);  // propagation direction, compass
  const double spread = deg2rad(p.spread_deg);
  Rng rng(p.seed);
  double sum_ak = 0.0;
  for (int i = 0; i < n; ++i) {
    const double dir = to_rad + spread * raised_cosine_quantile(rng.uniform());
    const double k = omega[i] * omega[i] / gravity_mps2;  // deep water
    w.a[i] = amplitude;
    w.omega[i] = omega[i];
    w.kn[i] = k * std::cos(dir);
    w.ke[i] = k * std::sin(dir);
    w.phase[i] = rng.uniform(0.0, kTwoPi);
    sum_ak += amplitude * k;
  }
  // Uniform q so that sum q_i a_i k_i = Q: |dP/dP0 - I| <= Q < 1, no loops.
  const double q = sum_ak > 0.0 ? p.steepness / sum_ak : 0.0;
  for (int i = 0; i < n; ++i) w.q[i] = q;
  w.n = n;
  return w;
}

double significant_height(const WaveField& w) {
  double m0 = 0.0;
  for (int i = 0; i < std::clamp(w.n, 0, kMax); ++i) m0 += 0.5 * w.a[i] * w.a[i];
  return 4.0 * std::sqrt(m0);
}

GerstnerPoint gerstner_point(const WaveField& w, double north0, double east0, double t) {
  Components c;
  prepare(w, t, c);
  alignas(32) double s[kMax];
  alignas(32) double co[kMax];
  phase_sincos(c, north0, east0, s, co);
  return {north0 - dot(c.dn, s, c.n4), east0 - dot(c.de, s, c.n4), dot(c.a, co, c.n4)};
}

double elevation(const WaveField& w, double north, double east, double t) {
  Components c;
  prepare(w, t, c);
  alignas(32) double s[kMax];
  alignas(32) double co[kMax];
  invert(c, w.inversion_iterations, north, east, s, co);
  return dot(c.a, co, c.n4);
}

SurfaceJet surface_jet(const WaveField& w, double north, double east, double t) {
  Components c;
  prepare(w, t, c);
  alignas(32) double s[kMax];
  alignas(32) double co[kMax];
  invert(c, w.inversion_iterations, north, east, s, co);
  // z(P0,t) = sum a cos th; grad_P0 z = -sum a k sin th; dz/dt|P0 = sum a w sin th.
  // J = dP/dP0 = I - sum cos th (q a khat) k^T (symmetric); dP/dt|P0 = sum (q a khat) w cos th.
  double zeta[kLanes] = {}, gn[kLanes] = {}, ge[kLanes] = {}, zt[kLanes] = {};
  double jnn[kLanes] = {}, jne[kLanes] = {}, jee[kLanes] = {}, ptn[kLanes] = {}, pte[kLanes] = {};
  for (int i = 0; i < c.n4; i += kLanes) {
    for (int j = 0; j < kLanes; ++j) {
      const int m = i + j;
      const double as = c.a[m] * s[m];
      const double dcn = c.dn[m] * co[m];
      const double dce = c.de[m] * co[m];
      zeta[j] += c.a[m] * co[m];
      gn[j] += c.kn[m] * as;
      ge[j] += c.ke[m] * as;
      zt[j] += c.omega[m] * as;
      jnn[j] += dcn * c.kn[m];
      jne[j] += dcn * c.ke[m];
      jee[j] += dce * c.ke[m];
      ptn[j] += dcn * c.omega[m];
      pte[j] += dce * c.omega[m];
    }
  }
  const auto total = [](const double* v) { return (v[0] + v[1]) + (v[2] + v[3]); };
  const double gz_n = -total(gn);
  const double gz_e = -total(ge);
  const double j_nn = 1.0 - total(jnn);
  const double j_ne = -total(jne);
  const double j_ee = 1.0 - total(jee);
  // det J >= (1 - Q)^2; the floor only matters at a cusp (Q = 1).
  const double inv_det = 1.0 / std::max(j_nn * j_ee - j_ne * j_ne, 1e-12);
  SurfaceJet out;
  out.zeta = total(zeta);
  out.dzeta_dn = (gz_n * j_ee - gz_e * j_ne) * inv_det;  // grad z^T J^-1
  out.dzeta_de = (gz_e * j_nn - gz_n * j_ne) * inv_det;
  // At fixed x: dP0/dt = -J^-1 dP/dt, so dz/dt = dz/dt|P0 - grad z^T J^-1 dP/dt.
  out.dzeta_dt = total(zt) - (out.dzeta_dn * total(ptn) + out.dzeta_de * total(pte));
  return out;
}

Vec3 orbital_velocity(const WaveField& w, double north, double east, double depth_m, double t) {
  Components c;
  prepare(w, t, c);
  alignas(32) double s[kMax];
  alignas(32) double co[kMax];
  invert(c, w.inversion_iterations, north, east, s, co);
  const double d = std::max(depth_m, 0.0);
  // Airy deep water: u = a w khat cos th e^{-k d}, w_up = a w sin th e^{-k d}.
  double un[kLanes] = {}, ue[kLanes] = {}, wd[kLanes] = {};
  for (int i = 0; i < c.n4; i += kLanes) {
    for (int j = 0; j < kLanes; ++j) {
      const int m = i + j;
      const double aw = c.a[m] * c.omega[m] * fast_exp(-c.kmag[m] * d);
      const double h = aw * co[m] * c.inv_k[m];  // times k -> a w khat cos e
      un[j] += h * c.kn[m];
      ue[j] += h * c.ke[m];
      wd[j] -= aw * s[m];  // NED: down = -up
    }
  }
  const auto total = [](const double* v) { return (v[0] + v[1]) + (v[2] + v[3]); };
  return {total(un), total(ue), total(wd)};
}

}  // namespace brisa
