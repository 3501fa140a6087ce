// surface_jets_tracked: Newton's inversion with a warm start from the track
// (docs/waves.md, Eq. 12b), against the converged fixed-point surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/rng.h"
#include "sim/fields/waves.h"

namespace brisa {
namespace {

WaveSpectrumParams sea(double steepness = 0.5, int components = 16) {
  WaveSpectrumParams p;
  p.significant_height_m = 1.0;
  p.peak_period_s = 4.0;
  p.from_deg = 30.0;
  p.components = components;
  p.spread_deg = 30.0;
  p.steepness = steepness;
  p.seed = 7;
  return p;
}

// The converged surface: 40 fixed-point iterations (error < 1e-13 at Q = 0.5).
WaveField converged(WaveField w) {
  w.inversion_iterations = 40;
  return w;
}

struct Errors {
  double zeta = 0.0, slope = 0.0, rate = 0.0;
};

// Largest differences of the block's four jets from the converged surface_jet.
void accumulate(const WaveField& exact, const PointBlock& x, const SurfaceJetBlock& j, double t, Errors& e) {
  for (int l = 0; l < 4; ++l) {
    const SurfaceJet r = surface_jet(exact, x.north[l], x.east[l], t);
    e.zeta = std::max(e.zeta, std::abs(j.zeta[l] - r.zeta));
    e.slope = std::max({e.slope, std::abs(j.dzeta_dn[l] - r.dzeta_dn), std::abs(j.dzeta_de[l] - r.dzeta_de)});
    e.rate = std::max(e.rate, std::abs(j.dzeta_dt[l] - r.dzeta_dt));
  }
}

// Four points 1 m apart (a hull's strips) at (n, e).
PointBlock strips_at(double n, double e) { return {Double4{n, n + 1.0, n, n + 1.0}, Double4{e, e, e + 1.0, e + 1.0}}; }

TEST(WaveTracked, ColdStartConvergesToTheSurface) {
  const WaveField w = make_wave_field(sea());
  const WaveField exact = converged(w);
  Rng rng(5);
  Errors e;
  for (int i = 0; i < 100; ++i) {
    SurfaceTrack track;
    const double t = rng.uniform(0.0, 500.0);
    const std::array<PointBlock, 1> x{strips_at(rng.uniform(-50.0, 50.0), rng.uniform(-50.0, 50.0))};
    std::array<SurfaceJetBlock, 1> j;
    surface_jets_tracked(w, x, t, track, j);
    accumulate(exact, x[0], j[0], t, e);
    EXPECT_EQ(track.history, 1);
  }
  std::printf("cold start vs converged: zeta %.2e m, slope %.2e, rate %.2e m/s\n", e.zeta, e.slope, e.rate);
  EXPECT_LT(e.zeta, 1e-6);  // the 3 fixed-point iterations alone: 4.5e-4 m (docs/waves.md)
  EXPECT_LT(e.slope, 1e-4);
  EXPECT_LT(e.rate, 1e-4);
}

// The strips of a boat at 3 m/s turning slowly, stepped at 0.01 s: one
// Newton pass per block and step after the start, and closer to the converged
// surface than the default 3 fixed-point iterations (surface_jets) by orders
// of magnitude in elevation, by one or more in slope and rate.
TEST(WaveTracked, WarmStartTakesOnePassAndBeatsTheFixedPointJets) {
  for (const double q : {0.5, 0.8}) {
    const WaveField w = make_wave_field(sea(q));
    const WaveField exact = converged(w);
    SurfaceTrack track;
    Errors e, fixed_point;
    int warm_passes = 0, warm_calls = 0;
    double heading = 0.3;
    double n = 0.0, east = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const double t = 100.0 + 0.01 * k;
      heading += 0.002;
      n += 0.03 * std::cos(heading);
      east += 0.03 * std::sin(heading);
      const std::array<PointBlock, 2> x{strips_at(n, east), strips_at(n - 2.0, east + 0.5)};
      std::array<SurfaceJetBlock, 2> j;
      surface_jets_tracked(w, x, t, track, j);
      if (k >= 3) {
        warm_passes += track.passes;
        ++warm_calls;
      }
      if (k % 10 != 0) continue;
      accumulate(exact, x[0], j[0], t, e);
      accumulate(exact, x[1], j[1], t, e);
      for (const PointBlock& b : x) {
        std::array<Vec2, 4> p;
        std::array<SurfaceJet, 4> f;
        for (int l = 0; l < 4; ++l) p[l] = Vec2(b.north[l], b.east[l]);
        surface_jets(w, p, t, f);
        SurfaceJetBlock fb;
        for (int l = 0; l < 4; ++l) {
          fb.zeta[l] = f[l].zeta;
          fb.dzeta_dn[l] = f[l].dzeta_dn;
          fb.dzeta_de[l] = f[l].dzeta_de;
          fb.dzeta_dt[l] = f[l].dzeta_dt;
        }
        accumulate(exact, b, fb, t, fixed_point);
      }
    }
    std::printf("Q %.1f: %.3f passes per block; tracked zeta %.2e m, slope %.2e, rate %.2e m/s; "
                "3 fixed-point iterations zeta %.2e m, slope %.2e, rate %.2e m/s\n",
                q, warm_passes / (2.0 * warm_calls), e.zeta, e.slope, e.rate, fixed_point.zeta, fixed_point.slope,
                fixed_point.rate);
    EXPECT_LE(warm_passes, (q < 0.6 ? 1.0 : 1.05) * 2 * warm_calls) << q;
    EXPECT_LT(e.zeta, 1e-6) << q;
    EXPECT_LT(e.zeta, 1e-2 * fixed_point.zeta) << q;
    EXPECT_LT(e.slope, 0.1 * fixed_point.slope) << q;
    EXPECT_LT(e.rate, 0.2 * fixed_point.rate) << q;
  }
}

// A track from elsewhere (a reset without clear(), a teleport) is detected by
// the size of the first Newton step and solved from a cold start.
TEST(WaveTracked, StaleTrackIsSolvedFromScratch) {
  const WaveField w = make_wave_field(sea());
  const WaveField exact = converged(w);
  SurfaceTrack track;
  std::array<SurfaceJetBlock, 1> j;
  surface_jets_tracked(w, std::array<PointBlock, 1>{strips_at(0.0, 0.0)}, 10.0, track, j);
  surface_jets_tracked(w, std::array<PointBlock, 1>{strips_at(0.1, 0.0)}, 10.01, track, j);
  const std::array<PointBlock, 1> far{strips_at(37.3, -21.9)};
  surface_jets_tracked(w, far, 10.02, track, j);
  Errors e;
  accumulate(exact, far[0], j[0], 10.02, e);
  EXPECT_LT(e.zeta, 1e-6);
  EXPECT_LT(e.slope, 1e-3);
}

TEST(WaveTracked, WithoutDisplacementItIsTheLinearSurface) {
  const WaveField w = make_wave_field(sea(0.0));
  SurfaceTrack track;
  const std::array<PointBlock, 1> x{strips_at(3.0, -4.0)};
  std::array<SurfaceJetBlock, 1> j;
  surface_jets_tracked(w, x, 7.0, track, j);
  for (int l = 0; l < 4; ++l) {
    const SurfaceJet r = surface_jet(w, x[0].north[l], x[0].east[l], 7.0);
    EXPECT_NEAR(j[0].zeta[l], r.zeta, 1e-14);
    EXPECT_NEAR(j[0].dzeta_dn[l], r.dzeta_dn, 1e-14);
    EXPECT_NEAR(j[0].dzeta_dt[l], r.dzeta_dt, 1e-14);
  }
  const WaveField calm = make_wave_field(WaveSpectrumParams{});
  surface_jets_tracked(calm, x, 7.0, track, j);
  for (int l = 0; l < 4; ++l) EXPECT_EQ(j[0].zeta[l], 0.0);
  EXPECT_EQ(track.history, 0);
}

TEST(WaveTracked, SameInputsGiveTheSameBits) {
  const WaveField w = make_wave_field(sea());
  SurfaceTrack a, b;
  std::array<SurfaceJetBlock, 1> ja, jb;
  for (int k = 0; k < 50; ++k) {
    const std::array<PointBlock, 1> x{strips_at(0.02 * k, 0.01 * k)};
    surface_jets_tracked(w, x, 0.01 * k, a, ja);
    surface_jets_tracked(w, x, 0.01 * k, b, jb);
    for (int l = 0; l < 4; ++l) ASSERT_EQ(ja[0].zeta[l], jb[0].zeta[l]);
  }
}

// sea_at_boat = surface_jets_tracked + orbital_velocities_linear, bit for bit.
TEST(WaveTracked, SeaAtBoatIsTheTwoCallsInOne) {
  const WaveField w = make_wave_field(sea());
  SurfaceTrack a, b;
  const std::array<Vec3, 2> foils{Vec3(0.5, 1.0, 0.3), Vec3(1.2, 1.1, 0.6)};
  const std::array<Vec3, 2> motion{Vec3(2.0, 0.5, 0.1), Vec3(2.0, 0.4, -0.1)};
  for (int k = 0; k < 20; ++k) {
    const std::array<PointBlock, 1> x{strips_at(0.03 * k, 0.01 * k)};
    std::array<SurfaceJetBlock, 1> ja, jb;
    std::array<Vec3, 2> va, vb, rate;
    sea_at_boat(w, 0.01 * k, x, a, ja, foils, motion, va, rate);
    surface_jets_tracked(w, x, 0.01 * k, b, jb);
    orbital_velocities_linear(w, foils, 0.01 * k, vb);
    for (int l = 0; l < 4; ++l) {
      ASSERT_EQ(ja[0].zeta[l], jb[0].zeta[l]);
      ASSERT_EQ(ja[0].dzeta_dt[l], jb[0].dzeta_dt[l]);
    }
    for (int f = 0; f < 2; ++f) ASSERT_EQ(va[f], vb[f]);
  }
}

// The foils' orbital velocity rate is the derivative along the moving foil's
// path: central differences of orbital_velocities_linear at p(t +- h), t +- h.
TEST(WaveTracked, FoilVelocityRateIsTheDerivativeAlongThePath) {
  const WaveField w = make_wave_field(sea());
  const std::array<Vec3, 2> foils{Vec3(0.5, 1.0, 0.3), Vec3(1.2, 1.1, 0.6)};
  const std::array<Vec3, 2> motion{Vec3(2.0, 0.5, 0.1), Vec3(-1.0, 1.5, -0.2)};
  const std::array<PointBlock, 1> x{strips_at(0.0, 0.0)};
  double largest = 0.0;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.37 * k, h = 1e-4;
    SurfaceTrack track;
    std::array<SurfaceJetBlock, 1> jets;
    std::array<Vec3, 2> u, rate, ahead, behind;
    sea_at_boat(w, t, x, track, jets, foils, motion, u, rate);
    for (int f = 0; f < 2; ++f) {
      const std::array<Vec3, 1> pa{foils[f] + h * motion[f]}, pb{foils[f] - h * motion[f]};
      orbital_velocities_linear(w, pa, t + h, std::span<Vec3>(&ahead[f], 1));
      orbital_velocities_linear(w, pb, t - h, std::span<Vec3>(&behind[f], 1));
      const Vec3 central = (ahead[f] - behind[f]) / (2.0 * h);
      EXPECT_LT((rate[f] - central).norm(), 1e-6 + 1e-6 * central.norm()) << "k " << k << " foil " << f;
      largest = std::max(largest, central.norm());
    }
  }
  EXPECT_GT(largest, 0.1);  // the sea moves the water: the check compares nonzero rates [m/s^2]
}

}  // namespace
}  // namespace brisa
