// Sea surface: spectrum -> Gerstner components, and the fast evaluators.
// Equations and their sources: docs/waves.md.
#include "sim/fields/waves.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>

#include "core/rng.h"
#include "core/units.h"
#include "core/fast_trig.h"
#include "sim/fields/spectrum.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in internal functions (see fast_trig.h)
#endif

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
// kLanes so every loop runs whole vectors; fixed-size stack arrays. Phases
// are kept in quarter turns (2/pi rad): fast_sincos_quarter_turns then needs
// no Cody-Waite step. Phase of component i at reference point P0 = x + d:
//   base_i + un_i d_n + ue_i d_e,  base_i = un_i x_n + ue_i x_e + u0_i.
struct Components {
  int n4 = 0;              // padded count
  bool displaced = false;  // some horizontal displacement (q_i a_i != 0)
  alignas(32) double u0[kMax];  // (phase_i - omega_i t) 2/pi
  alignas(32) double un[kMax];  // k_i 2/pi [quarter turns/m]
  alignas(32) double ue[kMax];
  alignas(32) double dn[kMax];  // q_i a_i khat_i: horizontal displacement amplitude [m]
  alignas(32) double de[kMax];
  alignas(32) double a[kMax];
  alignas(32) double kn[kMax];  // [rad/m]
  alignas(32) double ke[kMax];
  alignas(32) double omega[kMax];
  alignas(32) double kmag[kMax];   // |k|
  alignas(32) double inv_k[kMax];  // 1/|k|
};

// Phases at one query point, base_i above.
struct PointPhases {
  alignas(32) double base[kMax];
};

constexpr double kQuarterTurnsPerRad = 0x1.45f306dc9c883p-1;  // 2/pi

// Restrict pointers (distinct objects): the elementwise loops auto-vectorise
// without alias checks, at -O2 as well. kAll = false fills only what the
// elevation needs (u0, un, ue, dn, de, a). With p, also the phases at the
// query point (north, east) (point_phases() in the same loop).
template <bool kAll = true, bool kPoint = true>
void prepare(const WaveField* __restrict w, double t, Components* __restrict c, PointPhases* __restrict p,
             double north, double east) {
  const int n = std::clamp(w->n, 0, kMax);
  const int n4 = (n + kLanes - 1) / kLanes * kLanes;
  c->n4 = n4;
  // Whole vectors: entries n..n4-1 are in bounds and zeroed below, whatever they hold.
  for (int i = 0; i < n4; ++i) {
    const double kn = w->kn[i];
    const double ke = w->ke[i];
    const double k2 = kn * kn + ke * ke;
    const double inv_k = fast_rsqrt(k2);          // finite for k2 = 0, where it multiplies zeros
    const double f = w->q[i] * w->a[i] * inv_k;  // q a / |k|
    const double u0 = (w->phase[i] - w->omega[i] * t) * kQuarterTurnsPerRad;
    const double un = kn * kQuarterTurnsPerRad;
    const double ue = ke * kQuarterTurnsPerRad;
    c->u0[i] = u0;
    c->un[i] = un;
    c->ue[i] = ue;
    if constexpr (kPoint) p->base[i] = (un * north + ue * east) + u0;  // as point_phases()
    c->dn[i] = f * kn;
    c->de[i] = f * ke;
    c->a[i] = w->a[i];
    if constexpr (kAll) {
      c->kn[i] = kn;
      c->ke[i] = ke;
      c->omega[i] = w->omega[i];
      c->kmag[i] = k2 * inv_k;
      c->inv_k[i] = inv_k;
    }
  }
  for (int i = n; i < n4; ++i) {
    c->u0[i] = c->un[i] = c->ue[i] = c->dn[i] = c->de[i] = c->a[i] = 0.0;
    if constexpr (kPoint) p->base[i] = 0.0;
    if constexpr (kAll) c->kn[i] = c->ke[i] = c->omega[i] = c->kmag[i] = c->inv_k[i] = 0.0;
  }
  bool displaced = false;
  for (int i = 0; i < n; ++i) displaced |= (w->q[i] * w->a[i] != 0.0);
  c->displaced = displaced;
}

void point_phases(const Components* __restrict c, double north, double east, PointPhases* __restrict p) {
  const int n4 = c->n4 / kLanes * kLanes;  // visibly a multiple of kLanes: no epilogue
  for (int i = 0; i < n4; ++i) p->base[i] = (c->un[i] * north + c->ue[i] * east) + c->u0[i];
}

// The component loops work on four components at a time in Double4 (the
// fast_trig kernel takes it as well as double): sums keep kLanes partial sums
// in one register, a fixed order, the same bits at any optimisation level.
// (FP sums do not auto-vectorise without reassociation, and an auto-vectorised
// sincos loop plus separate sums cost a store/reload per pass on the critical
// path.)
using Lanes = Double4;
inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// Every lane = (v0 + v2) + (v1 + v3) (addition commutes: the same bits in
// each lane); stays in the vector unit, so no broadcast before the next pass.
inline Lanes lanes_total(const Lanes& v) {
#if defined(__clang__)
  const Lanes h = v + __builtin_shufflevector(v, v, 2, 3, 0, 1);
  return h + __builtin_shufflevector(h, h, 1, 0, 3, 2);
#else
  using Index = std::int64_t __attribute__((vector_size(sizeof(Lanes))));
  const Lanes h = v + __builtin_shuffle(v, Index{2, 3, 0, 1});
  return h + __builtin_shuffle(h, Index{1, 0, 3, 2});
#endif
}
inline double lane_sum(const Lanes& v) { return lanes_total(v)[0]; }

// Offset d = P0 - x from the query point to its reference point [m], held in
// every lane (ready for the next pass).
struct OffsetLanes {
  Lanes n;
  Lanes e;
};

// sin/cos of the phases of block b (components b..b+3) at reference point x + d.
template <bool kAtX>
[[gnu::always_inline]] inline SinCosOf<Lanes> block_sincos(const Components& c, const PointPhases& p, int b,
                                                           const OffsetLanes& d) {
  Lanes u = load(p.base + b);
  if constexpr (!kAtX) u = (u + load(c.un + b) * d.n) + load(c.ue + b) * d.e;
  return fast_sincos_quarter_turns(u);
}

// The fixed-point update: sum_i q_i a_i khat_i sin theta_i(x + d).
template <bool kAtX>
[[gnu::always_inline]] inline OffsetLanes displacement(const Components& c, const PointPhases& p,
                                                       const OffsetLanes& d) {
  const Lanes s0 = block_sincos<kAtX>(c, p, 0, d).sin;
  Lanes sn = load(c.dn) * s0;  // first block initialises: one add less on the critical path
  Lanes se = load(c.de) * s0;
  for (int b = kLanes; b < c.n4; b += kLanes) {
    const Lanes s = block_sincos<kAtX>(c, p, b, d).sin;
    sn += load(c.dn + b) * s;
    se += load(c.de + b) * s;
  }
  return {lanes_total(sn), lanes_total(se)};
}

bool inverts(const Components& c, int iterations) { return c.displaced && iterations > 0; }

// Offset of the reference point P0 = x + d under x: fixed-point iteration of
// the inverse of Eq. 6, d <- displacement(d), from d = 0.
OffsetLanes invert(const Components& c, const PointPhases& p, int iterations) {
  if (!inverts(c, iterations)) return OffsetLanes{};
  OffsetLanes d = displacement<true>(c, p, OffsetLanes{});
  for (int it = 1; it < iterations; ++it) d = displacement<false>(c, p, d);
  return d;
}

// Calls f(b, sincos of block b) for every block at reference point x + d.
template <class F>
void for_blocks_at(const Components& c, const PointPhases& p, const OffsetLanes& d, bool at_x, F&& f) {
  if (at_x) {
    for (int b = 0; b < c.n4; b += kLanes) f(b, block_sincos<true>(c, p, b, d));
  } else {
    for (int b = 0; b < c.n4; b += kLanes) f(b, block_sincos<false>(c, p, b, d));
  }
}

// Elevation and derivatives at x given the reference offset d (Eqs. 6-7 and
// implicit differentiation through the inversion).
SurfaceJet jet_at(const Components& c, const PointPhases& p, const OffsetLanes& d, bool at_x) {
  // z(P0,t) = sum a cos th; grad_P0 z = -sum a k sin th; dz/dt|P0 = sum a w sin th.
  // J = dP/dP0 = I - sum cos th (q a khat) k^T (symmetric); dP/dt|P0 = sum (q a khat) w cos th.
  Lanes z{}, gn{}, ge{}, zt{}, jnn{}, jne{}, jee{}, ptn{}, pte{};
  for_blocks_at(c, p, d, at_x, [&](int b, const SinCosOf<Lanes>& sc) {
    const Lanes a = load(c.a + b);
    const Lanes as = a * sc.sin;
    const Lanes dcn = load(c.dn + b) * sc.cos;
    const Lanes dce = load(c.de + b) * sc.cos;
    const Lanes kn = load(c.kn + b);
    const Lanes ke = load(c.ke + b);
    const Lanes om = load(c.omega + b);
    z += a * sc.cos;  // the same operations, in the same order, as elevation()
    gn += kn * as;
    ge += ke * as;
    zt += om * as;
    jnn += dcn * kn;
    jne += dcn * ke;
    jee += dce * ke;
    ptn += dcn * om;
    pte += dce * om;
  });
  const double gz_n = -lane_sum(gn);
  const double gz_e = -lane_sum(ge);
  const double j_nn = 1.0 - lane_sum(jnn);
  const double j_ne = -lane_sum(jne);
  const double j_ee = 1.0 - lane_sum(jee);
  // det J >= (1 - Q)^2; the floor only matters at a cusp (Q = 1).
  const double inv_det = 1.0 / std::max(j_nn * j_ee - j_ne * j_ne, 1e-12);
  SurfaceJet out;
  out.zeta = lane_sum(z);
  out.dzeta_dn = (gz_n * j_ee - gz_e * j_ne) * inv_det;  // grad z^T J^-1
  out.dzeta_de = (gz_e * j_nn - gz_n * j_ne) * inv_det;
  // At fixed x: dP0/dt = -J^-1 dP/dt, so dz/dt = dz/dt|P0 - grad z^T J^-1 dP/dt.
  out.dzeta_dt = lane_sum(zt) - (out.dzeta_dn * lane_sum(ptn) + out.dzeta_de * lane_sum(pte));
  return out;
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
  PointPhases p;
  prepare<false>(&w, t, &c, &p, north0, east0);
  if (c.n4 == 0) return {north0, east0, 0.0};
  Lanes sn{}, se{}, z{};
  for_blocks_at(c, p, OffsetLanes{}, true, [&](int b, const SinCosOf<Lanes>& sc) {
    sn += load(c.dn + b) * sc.sin;
    se += load(c.de + b) * sc.sin;
    z += load(c.a + b) * sc.cos;
  });
  return {north0 - lane_sum(sn), east0 - lane_sum(se), lane_sum(z)};
}

double elevation(const WaveField& w, double north, double east, double t) {
  Components c;
  PointPhases p;
  prepare<false>(&w, t, &c, &p, north, east);
  if (c.n4 == 0) return 0.0;
  const int iterations = w.inversion_iterations;
  Lanes z{};
  for_blocks_at(c, p, invert(c, p, iterations), !inverts(c, iterations),
                [&](int b, const SinCosOf<Lanes>& sc) { z += load(c.a + b) * sc.cos; });
  return lane_sum(z);
}

SurfaceJet surface_jet(const WaveField& w, double north, double east, double t) {
  Components c;
  PointPhases p;
  prepare(&w, t, &c, &p, north, east);
  if (c.n4 == 0) return {};
  const int iterations = w.inversion_iterations;
  return jet_at(c, p, invert(c, p, iterations), !inverts(c, iterations));
}

void surface_jets(const WaveField& w, std::span<const Vec2> points, double t, std::span<SurfaceJet> out) {
  const std::size_t count = std::min(points.size(), out.size());
  Components c;
  prepare<true, false>(&w, t, &c, nullptr, 0.0, 0.0);
  if (c.n4 == 0) {
    std::fill_n(out.begin(), count, SurfaceJet{});
    return;
  }
  const int iterations = w.inversion_iterations;
  const bool at_x = !inverts(c, iterations);
  constexpr std::size_t kBatch = 8;  // points in flight: independent chains for the out-of-order core
  PointPhases p[kBatch];
  OffsetLanes d[kBatch];
  for (std::size_t first = 0; first < count; first += kBatch) {
    const std::size_t m = std::min(kBatch, count - first);
    for (std::size_t k = 0; k < m; ++k) {
      point_phases(&c, points[first + k].x(), points[first + k].y(), &p[k]);
      d[k] = OffsetLanes{};
    }
    if (!at_x) {  // the same steps as invert(), interleaved over the points
      for (std::size_t k = 0; k < m; ++k) d[k] = displacement<true>(c, p[k], OffsetLanes{});
      for (int it = 1; it < iterations; ++it) {
        for (std::size_t k = 0; k < m; ++k) d[k] = displacement<false>(c, p[k], d[k]);
      }
    }
    for (std::size_t k = 0; k < m; ++k) out[first + k] = jet_at(c, p[k], d[k], at_x);
  }
}

namespace {

// The tracked solver works across points (point j of a block in lane j), so
// every sum stays in its lane: no horizontal sums. The sums of one pass at
// the reference points P0 = x + d (Eqs. 6-7, 13-14).
struct JetSumLanes {
  Lanes z{}, gz_n{}, gz_e{}, zt{}, j_nn{}, j_ne{}, j_ee{}, pt_n{}, pt_e{}, s_n{}, s_e{};
};
JetSumLanes jet_sum_lanes(const Components& c, const PointBlock& x, const Lanes& dn, const Lanes& de) {
  const Lanes p0n = x.north + dn;
  const Lanes p0e = x.east + de;
  // sin/cos first, then the sums in two groups: eleven accumulators at once
  // would not fit the registers.
  alignas(32) Lanes sin_th[kMax], cos_th[kMax];
  for (int i = 0; i < c.n4; ++i) {
    const SinCosOf<Lanes> sc = fast_sincos_quarter_turns((c.u0[i] + c.un[i] * p0n) + c.ue[i] * p0e);
    sin_th[i] = sc.sin;
    cos_th[i] = sc.cos;
  }
  JetSumLanes r;
  for (int i = 0; i < c.n4; ++i) {
    const double a = c.a[i];
    r.z += a * cos_th[i];
    r.gz_n -= (a * c.kn[i]) * sin_th[i];  // grad_P0 z = -sum a k sin th
    r.gz_e -= (a * c.ke[i]) * sin_th[i];
    r.zt += (a * c.omega[i]) * sin_th[i];
    r.s_n += c.dn[i] * sin_th[i];
    r.s_e += c.de[i] * sin_th[i];
  }
  for (int i = 0; i < c.n4; ++i) {
    const double qn = c.dn[i], qe = c.de[i];
    r.j_nn += (qn * c.kn[i]) * cos_th[i];  // I - J
    r.j_ne += (qn * c.ke[i]) * cos_th[i];
    r.j_ee += (qe * c.ke[i]) * cos_th[i];
    r.pt_n += (qn * c.omega[i]) * cos_th[i];
    r.pt_e += (qe * c.omega[i]) * cos_th[i];
  }
  r.j_nn = 1.0 - r.j_nn;
  r.j_ne = -r.j_ne;
  r.j_ee = 1.0 - r.j_ee;
  return r;
}

// Cold start: `iterations` fixed-point iterations d <- S(x + d) from d = 0.
void invert_lanes(const Components& c, const PointBlock& x, int iterations, Lanes& dn, Lanes& de) {
  dn = Lanes{};
  de = Lanes{};
  for (int it = 0; it < iterations; ++it) {
    Lanes sn{}, se{};
    for (int i = 0; i < c.n4; ++i) {
      const Lanes s = fast_sincos_quarter_turns((c.u0[i] + c.un[i] * (x.north + dn)) + c.ue[i] * (x.east + de)).sin;
      sn += c.dn[i] * s;
      se += c.de[i] * s;
    }
    dn = sn;
    de = se;
  }
}

Lanes abs_lanes(const Lanes& v) { return v < 0.0 ? -v : v; }
bool any_above(const Lanes& v, double limit) { return v[0] > limit || v[1] > limit || v[2] > limit || v[3] > limit; }

}  // namespace

namespace {

void tracked_jets(const WaveField& w, const Components& c, std::span<const PointBlock> points, SurfaceTrack& track,
                  std::span<SurfaceJetBlock> out) {
  const int blocks = static_cast<int>(std::min({points.size(), out.size(), std::size_t{SurfaceTrack::kMaxBlocks}}));
  if (c.n4 == 0) {  // calm (without displacement the passes below stop at the first: step 0)
    std::fill_n(out.begin(), blocks, SurfaceJetBlock{});
    track.clear();
    return;
  }
  double k_max = 0.0;
  for (int i = 0; i < c.n4; ++i) k_max = std::max(k_max, c.kmag[i]);
  const double tolerance_m = kTrackedPhaseTolerance / k_max;
  constexpr double kColdTolerance = 1e-2;  // from a cold start: one pass more (quadratic convergence)
  const double far_m = 1.0 / k_max;  // a first Newton step beyond a radian of the shortest wave: a stale track
  const int warm = track.blocks == blocks ? std::min(track.history, 3) : 0;
  track.passes = 0;
  for (int b = 0; b < blocks; ++b) {
    const PointBlock& x = points[b];
    const auto& dn_h = track.dn;
    const auto& de_h = track.de;
    Lanes dn, de;
    double tol = tolerance_m;
    if (warm == 3) {  // quadratic extrapolation: error O(dt^3)
      dn = 3.0 * (dn_h[0][b] - dn_h[1][b]) + dn_h[2][b];
      de = 3.0 * (de_h[0][b] - de_h[1][b]) + de_h[2][b];
    } else if (warm == 2) {
      dn = 2.0 * dn_h[0][b] - dn_h[1][b];
      de = 2.0 * de_h[0][b] - de_h[1][b];
    } else if (warm == 1) {
      dn = dn_h[0][b];
      de = de_h[0][b];
    } else {
      invert_lanes(c, x, w.inversion_iterations, dn, de);
      tol = kColdTolerance * tolerance_m;
    }
    Lanes open = Lanes{} + 1.0;  // 1 in the lanes still iterating
    for (int pass = 1; pass <= kTrackedMaxPasses; ++pass) {
      const JetSumLanes j = jet_sum_lanes(c, x, dn, de);
      ++track.passes;
      const Lanes inv_det = 1.0 / (j.j_nn * j.j_ee - j.j_ne * j.j_ne);  // det J >= (1 - Q)^2 > 0
      // Newton: step = -J^-1 (d - S)
      const Lanes rn = dn - j.s_n;
      const Lanes re = de - j.s_e;
      const Lanes step_n = (j.j_ne * re - j.j_ee * rn) * inv_det;
      const Lanes step_e = (j.j_ne * rn - j.j_nn * re) * inv_det;
      const Lanes size = abs_lanes(step_n) > abs_lanes(step_e) ? abs_lanes(step_n) : abs_lanes(step_e);
      if (pass == 1 && warm > 0 && any_above(size, far_m)) {
        invert_lanes(c, x, w.inversion_iterations, dn, de);  // restart cold
        tol = kColdTolerance * tolerance_m;
        continue;
      }
      // The jet of the surface point over P0 = x + d, moved to x to first order:
      // zeta(x) = z + grad_P0 z . step; slopes grad_P0 z^T J^-1; Eq. 14 for the rate.
      const Lanes slope_n = (j.gz_n * j.j_ee - j.gz_e * j.j_ne) * inv_det;
      const Lanes slope_e = (j.gz_e * j.j_nn - j.gz_n * j.j_ne) * inv_det;
      const SurfaceJetBlock jet{j.z + (j.gz_n * step_n + j.gz_e * step_e), slope_n, slope_e,
                                j.zt - (slope_n * j.pt_n + slope_e * j.pt_e)};
      const auto take = open != 0.0;  // lanes whose result this pass sets
      SurfaceJetBlock& o = out[b];
      o.zeta = take ? jet.zeta : o.zeta;
      o.dzeta_dn = take ? jet.dzeta_dn : o.dzeta_dn;
      o.dzeta_de = take ? jet.dzeta_de : o.dzeta_de;
      o.dzeta_dt = take ? jet.dzeta_dt : o.dzeta_dt;
      dn = take ? dn + step_n : dn;
      de = take ? de + step_e : de;
      open = size > tol ? open : Lanes{};
      if (!any_above(open, 0.5)) break;
    }
    for (int h = 2; h > 0; --h) {
      track.dn[h][b] = track.dn[h - 1][b];
      track.de[h][b] = track.de[h - 1][b];
    }
    track.dn[0][b] = dn;
    track.de[0][b] = de;
  }
  track.blocks = blocks;
  track.history = std::min(warm + 1, 3);
}

}  // namespace

void surface_jets_tracked(const WaveField& w, std::span<const PointBlock> points, double t, SurfaceTrack& track,
                          std::span<SurfaceJetBlock> out) {
  Components c;
  prepare<true, false>(&w, t, &c, nullptr, 0.0, 0.0);
  tracked_jets(w, c, points, track, out);
}

namespace {

// Airy deep water at the reference point x + d, depth below the local surface:
// u = a w khat cos th e^{-k depth}, w_up = a w sin th e^{-k depth}; NED down = -up.
Vec3 velocity_at(const Components& c, const PointPhases& p, const OffsetLanes& d, bool at_x, double depth) {
  alignas(32) double aw[kMax];  // a w e^{-k depth} (auto-vectorised loop)
  const int n4 = c.n4 / kLanes * kLanes;
  for (int i = 0; i < n4; ++i) aw[i] = c.a[i] * c.omega[i] * fast_exp(-c.kmag[i] * depth);
  Lanes un{}, ue{}, wd{};
  for_blocks_at(c, p, d, at_x, [&](int b, const SinCosOf<Lanes>& sc) {
    const Lanes awb = load(aw + b);
    const Lanes h = awb * sc.cos * load(c.inv_k + b);  // times k_i: a w khat cos e
    un += h * load(c.kn + b);
    ue += h * load(c.ke + b);
    wd -= awb * sc.sin;
  });
  return {lane_sum(un), lane_sum(ue), lane_sum(wd)};
}

}  // namespace

Vec3 orbital_velocity(const WaveField& w, double north, double east, double depth_m, double t) {
  Components c;
  PointPhases p;
  prepare(&w, t, &c, &p, north, east);
  if (c.n4 == 0) return Vec3::Zero();
  const int iterations = w.inversion_iterations;
  return velocity_at(c, p, invert(c, p, iterations), !inverts(c, iterations), std::max(depth_m, 0.0));
}

Vec3 orbital_velocity_linear(const WaveField& w, double north, double east, double depth_m, double t) {
  Components c;
  PointPhases p;
  prepare(&w, t, &c, &p, north, east);
  if (c.n4 == 0) return Vec3::Zero();
  return velocity_at(c, p, invert(c, p, 0), !inverts(c, 0), std::max(depth_m, 0.0));
}

namespace {

void linear_velocities(const Components& c, std::span<const Vec3> points, std::span<Vec3> out) {
  const std::size_t count = std::min(points.size(), out.size());
  for (std::size_t k = 0; k < count; ++k) {
    if (c.n4 == 0) {
      out[k] = Vec3::Zero();
      continue;
    }
    PointPhases p;
    point_phases(&c, points[k].x(), points[k].y(), &p);
    out[k] = velocity_at(c, p, invert(c, p, 0), !inverts(c, 0), std::max(points[k].z(), 0.0));
  }
}

}  // namespace

void orbital_velocities_linear(const WaveField& w, std::span<const Vec3> points, double t, std::span<Vec3> out) {
  Components c;
  prepare<true, false>(&w, t, &c, nullptr, 0.0, 0.0);
  linear_velocities(c, points, out);
}

namespace {

// velocity_at(c, p, {}, true, depth) (the same operations) and its rate along a
// path at NED velocity v: with e_i = a w e^{-k depth}, u_h = sum e cos th khat,
// w = -sum e sin th, th_dot = k . v_h - w and depth_dot = v_d (0 at the clamp).
void velocity_and_rate(const Components& c, const PointPhases& p, double depth, const Vec3& v, Vec3& u,
                       Vec3& u_dot) {
  alignas(32) double aw[kMax];
  const int n4 = c.n4 / kLanes * kLanes;
  for (int i = 0; i < n4; ++i) aw[i] = c.a[i] * c.omega[i] * fast_exp(-c.kmag[i] * depth);
  const double depth_rate = depth > 0.0 ? v.z() : 0.0;
  Lanes un{}, ue{}, wd{}, rn{}, re{}, rd{};
  for_blocks_at(c, p, OffsetLanes{}, true, [&](int b, const SinCosOf<Lanes>& sc) {
    const Lanes awb = load(aw + b);
    const Lanes inv_k = load(c.inv_k + b), kn = load(c.kn + b), ke = load(c.ke + b), k = load(c.kmag + b);
    const Lanes h = awb * sc.cos * inv_k;
    un += h * kn;
    ue += h * ke;
    wd -= awb * sc.sin;
    const Lanes th_dot = kn * v.x() + ke * v.y() - load(c.omega + b);
    const Lanes g = awb * (sc.sin * th_dot + k * sc.cos * depth_rate) * inv_k;  // -d/dt(e cos th) / k
    rn -= g * kn;
    re -= g * ke;
    rd -= awb * (sc.cos * th_dot - k * sc.sin * depth_rate);
  });
  u = {lane_sum(un), lane_sum(ue), lane_sum(wd)};
  u_dot = {lane_sum(rn), lane_sum(re), lane_sum(rd)};
}

}  // namespace

void sea_at_boat(const WaveField& w, double t, std::span<const PointBlock> strips, SurfaceTrack& track,
                 std::span<SurfaceJetBlock> jets, std::span<const Vec3> foils, std::span<const Vec3> foil_motion,
                 std::span<Vec3> foil_velocities, std::span<Vec3> foil_velocity_rates) {
  Components c;
  prepare<true, false>(&w, t, &c, nullptr, 0.0, 0.0);
  tracked_jets(w, c, strips, track, jets);
  const std::size_t count =
      std::min({foils.size(), foil_motion.size(), foil_velocities.size(), foil_velocity_rates.size()});
  for (std::size_t k = 0; k < count; ++k) {
    if (c.n4 == 0) {
      foil_velocities[k] = foil_velocity_rates[k] = Vec3::Zero();
      continue;
    }
    PointPhases p;
    point_phases(&c, foils[k].x(), foils[k].y(), &p);
    velocity_and_rate(c, p, std::max(foils[k].z(), 0.0), foil_motion[k], foil_velocities[k], foil_velocity_rates[k]);
  }
}

Vec3 orbital_velocity_at(const WaveField& w, double north, double east, double down_m, double t) {
  Components c;
  PointPhases p;
  prepare(&w, t, &c, &p, north, east);
  if (c.n4 == 0) return Vec3::Zero();
  const int iterations = w.inversion_iterations;
  const OffsetLanes d = invert(c, p, iterations);
  const bool at_x = !inverts(c, iterations);
  Lanes z{};
  for_blocks_at(c, p, d, at_x, [&](int b, const SinCosOf<Lanes>& sc) { z += load(c.a + b) * sc.cos; });
  return velocity_at(c, p, d, at_x, std::max(down_m + lane_sum(z), 0.0));  // depth below zeta
}

}  // namespace brisa
