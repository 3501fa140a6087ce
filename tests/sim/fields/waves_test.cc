// Sea surface: fast trig, spectra, discretisation, Gerstner surface, kinematics.
// Equations: docs/waves.md.
#include "sim/fields/waves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/rng.h"
#include "core/units.h"
#include "core/fast_trig.h"
#include "sim/fields/spectrum.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 by value in a build without AVX (see fast_trig.h)
#endif

namespace brisa {
namespace {

WaveSpectrumParams sea(WaveSpectrum spectrum = WaveSpectrum::jonswap, int components = 16) {
  WaveSpectrumParams p;
  p.spectrum = spectrum;
  p.significant_height_m = 1.0;
  p.peak_period_s = 4.0;
  p.from_deg = 30.0;
  p.components = components;
  p.spread_deg = 30.0;
  p.steepness = 0.5;
  p.seed = 7;
  return p;
}

// Single long-crested component: waves from `from_deg`, no spread.
WaveField single_component(double from_deg, double steepness) {
  WaveSpectrumParams p = sea(WaveSpectrum::pierson_moskowitz, 1);
  p.from_deg = from_deg;
  p.spread_deg = 0.0;
  p.steepness = steepness;
  return make_wave_field(p);
}

double wavenumber(const WaveField& w, int i) { return std::hypot(w.kn[i], w.ke[i]); }

// ------------------------------------------------------------------ fast trig

// Max |fast - std| of sin and cos over xs (materialised first: with FMA
// contraction an inline expression may be evaluated twice, 1 ulp apart).
double max_sincos_error(const std::vector<double>& xs) {
  double max_err = 0.0;
  for (const double x : xs) {
    const SinCos sc = fast_sincos(x);
    max_err = std::max({max_err, std::abs(sc.sin - std::sin(x)), std::abs(sc.cos - std::cos(x))});
  }
  return max_err;
}

TEST(FastTrig, SinCosMatchStdOverWideRange) {
  Rng rng(1);
  std::vector<double> xs;
  for (int i = 0; i < 1'000'000; ++i) {
    xs.push_back(rng.uniform(-1e4, 1e4));
    xs.push_back((rng.uniform() < 0.5 ? -1.0 : 1.0) * std::pow(10.0, rng.uniform(-8.0, 4.0)));  // log-uniform
  }
  const double max_err = max_sincos_error(xs);
  EXPECT_LT(max_err, 1e-12);  // requirement
  EXPECT_LT(max_err, 1e-15);  // what the implementation achieves
}

TEST(FastTrig, SinCosNearQuadrantBoundariesAndFarOut) {
  std::vector<double> xs;
  for (int k = -2000; k <= 2000; ++k) {
    for (const double off : {-1e-9, 0.0, 1e-9, 0.785, -0.785}) xs.push_back(k * (kPi / 2) + off);
  }
  for (double x = -1.6e6; x <= 1.6e6; x += 997.13) xs.push_back(x);
  EXPECT_LT(max_sincos_error(xs), 1e-15);
  EXPECT_EQ(fast_sin(0.0), 0.0);
  EXPECT_EQ(fast_cos(0.0), 1.0);
  EXPECT_EQ(fast_sin(1e-300), 1e-300);
  EXPECT_TRUE(std::isnan(fast_sin(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(fast_cos(std::numeric_limits<double>::infinity())));
}

TEST(FastTrig, QuarterTurnsMatchLongDouble) {
  Rng rng(2);
  double max_err = 0.0;
  for (int i = 0; i < 200'000; ++i) {
    const double u = i % 2 == 0 ? rng.uniform(-1e4, 1e4) : rng.uniform(-2.0, 2.0);
    const long double x = static_cast<long double>(u) * (3.14159265358979323846264338327950288L / 2);
    const SinCos sc = fast_sincos_quarter_turns(u);
    max_err = std::max({max_err, static_cast<double>(std::abs(sc.sin - std::sin(x))),
                        static_cast<double>(std::abs(sc.cos - std::cos(x)))});
  }
  EXPECT_LT(max_err, 1e-15);
  // Four lanes at once give the same bits as one at a time.
  const Double4 u4 = {0.3, -7.75, 1234.5678, 2.0};
  const SinCosOf<Double4> sc4 = fast_sincos_quarter_turns(u4);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(sc4.sin[j], fast_sincos_quarter_turns(u4[j]).sin);
    EXPECT_EQ(sc4.cos[j], fast_sincos_quarter_turns(u4[j]).cos);
  }
  EXPECT_EQ(fast_sincos_quarter_turns(2.0).sin, 0.0);
  EXPECT_EQ(fast_sincos_quarter_turns(1.0).sin, 1.0);
  EXPECT_EQ(fast_sincos_quarter_turns(-1.0).sin, -1.0);
}

TEST(FastTrig, ExpMatchesStd) {
  double max_rel = 0.0;
  for (double x = -708.0; x <= 709.0; x += 0.0137) max_rel = std::max(max_rel, std::abs(fast_exp(x) / std::exp(x) - 1.0));
  for (double x = -1.0; x <= 1.0; x += 1e-5) max_rel = std::max(max_rel, std::abs(fast_exp(x) / std::exp(x) - 1.0));
  EXPECT_LT(max_rel, 1e-15);
  EXPECT_EQ(fast_exp(0.0), 1.0);
  EXPECT_GT(fast_exp(-1e6), 0.0);  // clamped, tiny but finite
  EXPECT_LT(fast_exp(-1e6), 1e-300);
  EXPECT_TRUE(std::isfinite(fast_exp(1e6)));
  EXPECT_TRUE(std::isnan(fast_exp(std::numeric_limits<double>::quiet_NaN())));
}

TEST(FastTrig, RsqrtMatchesStd) {
  double max_rel = 0.0;
  for (double x = 1e-12; x < 1e12; x *= 1.0137) max_rel = std::max(max_rel, std::abs(fast_rsqrt(x) * std::sqrt(x) - 1.0));
  EXPECT_LT(max_rel, 1e-15);
  EXPECT_TRUE(std::isfinite(fast_rsqrt(0.0)));
  EXPECT_EQ(0.0 * fast_rsqrt(0.0), 0.0);
}

// ------------------------------------------------------------------ spectra

double integrate_density(const WaveSpectrumParams& p, double w0, double w1, int steps) {
  const double h = (w1 - w0) / steps;
  double sum = 0.5 * (spectral_density(p, w0) + spectral_density(p, w1));
  for (int j = 1; j < steps; ++j) sum += spectral_density(p, w0 + j * h);
  return sum * h;
}

TEST(WaveSpectrum, ZerothMomentGivesHs) {
  for (const auto s : {WaveSpectrum::pierson_moskowitz, WaveSpectrum::jonswap}) {
    const WaveSpectrumParams p = sea(s);
    const double wp = kTwoPi / p.peak_period_s;
    const double numeric = integrate_density(p, 0.05 * wp, 40.0 * wp, 400000);
    EXPECT_NEAR(spectral_m0(p), numeric, 1e-5 * numeric);
    // PM: exactly H_s^2/16; JONSWAP: A_gamma = 1 - 0.287 ln(gamma) is good to ~0.3 % at gamma 3.3.
    EXPECT_NEAR(4.0 * std::sqrt(numeric), p.significant_height_m, 0.01);
  }
  EXPECT_DOUBLE_EQ(spectral_m0(sea(WaveSpectrum::pierson_moskowitz)), 1.0 / 16.0);
}

TEST(WaveSpectrum, DensityPeaksAtTp) {
  for (const auto s : {WaveSpectrum::pierson_moskowitz, WaveSpectrum::jonswap}) {
    const WaveSpectrumParams p = sea(s);
    double best = 0.0;
    double best_w = 0.0;
    for (double w = 0.5; w < 5.0; w += 1e-4) {
      if (spectral_density(p, w) > best) best = spectral_density(p, w), best_w = w;
    }
    EXPECT_NEAR(best_w, kTwoPi / p.peak_period_s, 2e-4);
  }
}

TEST(WaveSpectrum, JonswapIsPeakierThanPm) {
  const double wp = kTwoPi / 4.0;
  const double ratio = spectral_density(sea(WaveSpectrum::jonswap), wp) /
                       spectral_density(sea(WaveSpectrum::pierson_moskowitz), wp);
  EXPECT_NEAR(ratio, (1.0 - 0.287 * std::log(3.3)) * 3.3, 1e-12);  // A_gamma gamma at the peak
}

// ------------------------------------------------------------------ discretisation

TEST(WaveField, HsRecoveredFromComponents) {
  for (const auto s : {WaveSpectrum::pierson_moskowitz, WaveSpectrum::jonswap}) {
    for (const int n : {1, 3, 8, 32, 64}) {
      const WaveField w = make_wave_field(sea(s, n));
      ASSERT_EQ(w.n, n);
      EXPECT_NEAR(significant_height(w), 1.0, 0.01);
      EXPECT_NEAR(significant_height(w), 1.0, 1e-12);  // equal-energy bins make it exact
    }
  }
}

TEST(WaveField, EqualEnergyBinsSplitTheSpectrum) {
  // Between consecutive bin medians lies 1/n of the energy (half of each bin).
  for (const auto s : {WaveSpectrum::pierson_moskowitz, WaveSpectrum::jonswap}) {
    const WaveSpectrumParams p = sea(s, 16);
    const WaveField w = make_wave_field(p);
    const double m0 = spectral_m0(p);
    for (int i = 0; i + 1 < w.n; ++i) {
      ASSERT_LT(w.omega[i], w.omega[i + 1]);
      EXPECT_NEAR(integrate_density(p, w.omega[i], w.omega[i + 1], 4000) / m0, 1.0 / 16, 1e-4);
    }
  }
}

TEST(WaveField, SpectralPeakOfComponentsNearTp) {
  for (const auto s : {WaveSpectrum::pierson_moskowitz, WaveSpectrum::jonswap}) {
    const WaveField w = make_wave_field(sea(s, 32));
    // Discrete density: energy a^2/2 per local frequency spacing.
    int best = 1;
    double best_density = 0.0;
    for (int i = 1; i + 1 < w.n; ++i) {
      const double density = 0.5 * w.a[i] * w.a[i] / (0.5 * (w.omega[i + 1] - w.omega[i - 1]));
      if (density > best_density) best_density = density, best = i;
    }
    const double wp = kTwoPi / 4.0;
    EXPECT_NEAR(w.omega[best], wp, 0.05 * wp) << "spectrum " << static_cast<int>(s);
    EXPECT_NEAR(kTwoPi / w.omega[best], 4.0, 0.2);
  }
}

TEST(WaveField, DeepWaterDispersionAndSteepness) {
  const WaveField w = make_wave_field(sea());
  double sum_qak = 0.0;
  for (int i = 0; i < w.n; ++i) {
    EXPECT_NEAR(wavenumber(w, i), w.omega[i] * w.omega[i] / 9.81, 1e-12);
    sum_qak += w.q[i] * w.a[i] * wavenumber(w, i);
  }
  EXPECT_NEAR(sum_qak, 0.5, 1e-12);
  EXPECT_EQ(w.gravity_mps2, 9.81);
}

TEST(WaveField, DirectionsWithinSpreadAroundDownwind) {
  for (const double from : {0.0, 90.0, 200.0, 315.0}) {
    WaveSpectrumParams p = sea(WaveSpectrum::jonswap, 64);
    p.from_deg = from;
    const WaveField w = make_wave_field(p);
    double mean_n = 0.0;
    double mean_e = 0.0;
    for (int i = 0; i < w.n; ++i) {
      const double to = std::atan2(w.ke[i], w.kn[i]);  // compass direction of travel
      EXPECT_LE(std::abs(wrap_pi(to - deg2rad(from + 180.0))), deg2rad(30.0) + 1e-12);
      mean_n += w.kn[i] / wavenumber(w, i);
      mean_e += w.ke[i] / wavenumber(w, i);
    }
    EXPECT_NEAR(rad2deg(wrap_pi(std::atan2(mean_e, mean_n) - deg2rad(from + 180.0))), 0.0, 5.0) << from;
  }
}

TEST(WaveField, SameSeedIdenticalDifferentSeedDifferent) {
  const WaveField a = make_wave_field(sea());
  const WaveField b = make_wave_field(sea());
  EXPECT_EQ(a.n, b.n);  // field by field (memcmp would read padding)
  EXPECT_EQ(a.a, b.a);
  EXPECT_EQ(a.kn, b.kn);
  EXPECT_EQ(a.ke, b.ke);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(elevation(a, 3.0, 4.0, 5.0), elevation(b, 3.0, 4.0, 5.0));
  WaveSpectrumParams p = sea();
  p.seed = 8;
  const WaveField c = make_wave_field(p);
  int differing = 0;
  for (int i = 0; i < a.n; ++i) differing += a.phase[i] != c.phase[i];
  EXPECT_EQ(differing, a.n);
  EXPECT_EQ(a.omega, c.omega);  // frequencies come from the spectrum only
  for (int i = 0; i < a.n; ++i) {
    EXPECT_GE(a.phase[i], 0.0);
    EXPECT_LT(a.phase[i], kTwoPi);
  }
}

TEST(WaveField, CalmAndClamped) {
  WaveSpectrumParams p = sea();
  p.significant_height_m = 0.0;
  EXPECT_EQ(make_wave_field(p).n, 0);
  p = sea();
  p.components = 0;
  const WaveField calm = make_wave_field(p);
  EXPECT_EQ(calm.n, 0);
  EXPECT_EQ(elevation(calm, 1.0, 2.0, 3.0), 0.0);
  const SurfaceJet j = surface_jet(calm, 1.0, 2.0, 3.0);
  EXPECT_EQ(j.zeta, 0.0);
  EXPECT_EQ(j.dzeta_dn, 0.0);
  EXPECT_EQ(j.dzeta_de, 0.0);
  EXPECT_EQ(j.dzeta_dt, 0.0);
  EXPECT_EQ(orbital_velocity(calm, 1.0, 2.0, 0.5, 3.0), Vec3::Zero());
  p.components = 1000;
  const WaveField many = make_wave_field(p);
  EXPECT_EQ(many.n, WaveField::kMaxComponents);
  EXPECT_NEAR(significant_height(many), 1.0, 1e-12);
}

TEST(WaveField, InvalidParametersThrow) {
  const auto bad = [](auto edit) {
    WaveSpectrumParams p = sea();
    edit(p);
    return p;
  };
  EXPECT_THROW(make_wave_field(bad([](auto& p) { p.significant_height_m = -1.0; })), std::invalid_argument);
  EXPECT_THROW(make_wave_field(bad([](auto& p) { p.peak_period_s = 0.0; })), std::invalid_argument);
  EXPECT_THROW(make_wave_field(bad([](auto& p) { p.gamma = 0.5; })), std::invalid_argument);
  EXPECT_THROW(make_wave_field(bad([](auto& p) { p.steepness = 1.5; })), std::invalid_argument);
  EXPECT_THROW(make_wave_field(bad([](auto& p) { p.spread_deg = -1.0; })), std::invalid_argument);
  EXPECT_THROW(make_wave_field(bad([](auto& p) { p.from_deg = NAN; })), std::invalid_argument);
  EXPECT_THROW(make_wave_field(sea(), 0.0), std::invalid_argument);
}

// ------------------------------------------------------------------ surface

TEST(WaveSurface, LinearSumWhenSteepnessZero) {
  WaveSpectrumParams p = sea();
  p.steepness = 0.0;
  const WaveField w = make_wave_field(p);
  for (const double t : {0.0, 7.5, 1234.5}) {
    double z = 0.0;
    for (int i = 0; i < w.n; ++i) z += w.a[i] * std::cos(w.kn[i] * 12.0 + w.ke[i] * -7.0 - w.omega[i] * t + w.phase[i]);
    EXPECT_NEAR(elevation(w, 12.0, -7.0, t), z, 1e-13);
  }
}

TEST(WaveSurface, ElevationInvertsTheGerstnerMap) {
  // Prints the table of docs/waves.md (Q 0.3, 0.5, 0.8); the bounds are for Q = 0.5.
  for (const double q : {0.3, 0.5, 0.8}) {
    WaveSpectrumParams p = sea();
    p.steepness = q;
    WaveField w = make_wave_field(p);
    Rng rng(3);
    std::vector<GerstnerPoint> ref;
    for (int i = 0; i < 200; ++i) {
      const double n0 = rng.uniform(-50.0, 50.0);
      const double e0 = rng.uniform(-50.0, 50.0);
      const GerstnerPoint g = gerstner_point(w, n0, e0, 12.3);
      ref.push_back(g);
      // Eq. 7 at the reference point, written out.
      double z = 0.0;
      for (int k = 0; k < w.n; ++k) z += w.a[k] * std::cos(w.kn[k] * n0 + w.ke[k] * e0 - w.omega[k] * 12.3 + w.phase[k]);
      EXPECT_NEAR(g.zeta, z, 1e-13);
    }
    std::vector<double> err;
    std::printf("inversion error, Q %.1f:", q);
    for (int iterations = 0; iterations <= 12; ++iterations) {
      w.inversion_iterations = iterations;
      double e = 0.0;
      for (const GerstnerPoint& g : ref) e = std::max(e, std::abs(elevation(w, g.north, g.east, 12.3) - g.zeta));
      err.push_back(e);
      std::printf(" N=%d %.1e", iterations, e);
    }
    std::printf("\n");
    // Fixed-point contraction: each iteration gains at least a factor 2 (about 3-10
    // measured, the slowest at Q 0.8), until round-off.
    for (int i = 1; i <= 8; ++i) EXPECT_LT(err[i], 0.5 * err[i - 1]) << "Q " << q << ", N " << i;
    if (q != 0.5) continue;
    EXPECT_LT(err[3], 2e-3);  // default iterations: mm level for H_s = 1 m
    EXPECT_LT(err[8], 1e-6);
    EXPECT_LT(err[12], 1e-8);
  }
}

TEST(WaveSurface, JetMatchesFiniteDifferences) {
  WaveField w = make_wave_field(sea(WaveSpectrum::jonswap, 24));
  w.inversion_iterations = 40;  // converged: elevation() is then the exact surface
  const double h = 1e-4;
  Rng rng(11);
  for (int i = 0; i < 50; ++i) {
    const double n = rng.uniform(-30.0, 30.0);
    const double e = rng.uniform(-30.0, 30.0);
    const double t = rng.uniform(0.0, 100.0);
    const SurfaceJet j = surface_jet(w, n, e, t);
    EXPECT_EQ(j.zeta, elevation(w, n, e, t));
    EXPECT_NEAR(j.dzeta_dn, (elevation(w, n + h, e, t) - elevation(w, n - h, e, t)) / (2 * h), 1e-7);
    EXPECT_NEAR(j.dzeta_de, (elevation(w, n, e + h, t) - elevation(w, n, e - h, t)) / (2 * h), 1e-7);
    EXPECT_NEAR(j.dzeta_dt, (elevation(w, n, e, t + h) - elevation(w, n, e, t - h)) / (2 * h), 1e-7);
  }
}

TEST(WaveSurface, JetAtDefaultIterations) {
  const WaveField w = make_wave_field(sea());  // 3 iterations
  WaveField exact = w;
  exact.inversion_iterations = 40;
  double max_slope_err = 0.0;
  double max_rate_err = 0.0;
  for (double n = -20.0; n <= 20.0; n += 1.7) {
    const SurfaceJet j = surface_jet(w, n, 0.3 * n, 5.0);
    const SurfaceJet x = surface_jet(exact, n, 0.3 * n, 5.0);
    EXPECT_EQ(j.zeta, elevation(w, n, 0.3 * n, 5.0));
    max_slope_err = std::max({max_slope_err, std::abs(j.dzeta_dn - x.dzeta_dn), std::abs(j.dzeta_de - x.dzeta_de)});
    max_rate_err = std::max(max_rate_err, std::abs(j.dzeta_dt - x.dzeta_dt));
  }
  EXPECT_LT(max_slope_err, 0.01);
  EXPECT_LT(max_rate_err, 0.01);
}

TEST(WaveSurface, EmpiricalHsFromTimeSeries) {
  for (const double q : {0.0, 0.5}) {
    WaveSpectrumParams p = sea(WaveSpectrum::jonswap, 32);
    p.peak_period_s = 3.0;
    p.steepness = q;
    const WaveField w = make_wave_field(p);
    double sum = 0.0;
    double sum2 = 0.0;
    int count = 0;
    for (int k = 0; k < 40000; ++k) {  // 2000 s at 0.05 s
      const double z = elevation(w, 3.0, -2.0, 0.05 * k);
      sum += z;
      sum2 += z * z;
      ++count;
    }
    const double mean = sum / count;
    const double hs = 4.0 * std::sqrt(sum2 / count - mean * mean);
    // Gerstner mean level at a fixed point: -sum_i q_i a_i^2 k_i / 2 (docs/waves.md)
    double expected_mean = 0.0;
    for (int i = 0; i < w.n; ++i) expected_mean -= w.q[i] * w.a[i] * w.a[i] * wavenumber(w, i) / 2.0;
    std::printf("Q %.1f, 32 components: 4 std = %.4f m (H_s 1 m), mean %.4f m (expected %.4f m)\n", q, hs, mean,
                expected_mean);
    EXPECT_NEAR(hs, 1.0, 0.01) << "q " << q;  // within 1 % over 2000 s
    EXPECT_NEAR(mean, expected_mean, 0.001) << "q " << q;
  }
}

TEST(WaveSurface, WavesFromNorthTravelSouth) {
  for (const double q : {0.0, 0.5}) {
    const WaveField w = single_component(0.0, q);
    const double k = wavenumber(w, 0);
    const double lambda = kTwoPi / k;
    const double c = w.omega[0] / k;  // phase speed
    const auto crest_near = [&](double n_guess, double t, double window) {
      double best = n_guess;
      for (double n = n_guess - window; n <= n_guess + window; n += lambda / 4000) {
        if (elevation(w, n, 0.0, t) > elevation(w, best, 0.0, t)) best = n;
      }
      return best;
    };
    const double dt = 0.1 * kTwoPi / w.omega[0];
    const double n0 = crest_near(0.0, 0.0, lambda / 2);  // a crest within a wavelength
    const double n1 = crest_near(n0, dt, lambda / 4);    // the same crest, dt later
    EXPECT_NEAR(n1 - n0, -c * dt, 2 * lambda / 4000) << "q " << q;  // toward -north
    EXPECT_NEAR(w.kn[0], -k, 1e-12);
    EXPECT_NEAR(w.ke[0], 0.0, 1e-12);
  }
}

TEST(WaveSurface, SlopeAndRateOfATravellingWave) {
  // Long-crested linear wave moving south: zeta(n, t) = f(n + c t), so dzeta/dt = c dzeta/dn.
  const WaveField w = single_component(0.0, 0.0);
  const double c = w.omega[0] / wavenumber(w, 0);
  for (double n = -5.0; n <= 5.0; n += 0.9) {
    const SurfaceJet j = surface_jet(w, n, 2.0, 1.7);
    EXPECT_NEAR(j.dzeta_dt, c * j.dzeta_dn, 1e-12);
    EXPECT_NEAR(j.dzeta_de, 0.0, 1e-15);
  }
}

TEST(WaveSurface, BatchJetsEqualSingleCalls) {
  for (const int iterations : {0, 3}) {
    WaveField w = make_wave_field(sea(WaveSpectrum::jonswap, 13));  // not a multiple of 4: padded lanes
    w.inversion_iterations = iterations;
    std::vector<Vec2> points;
    for (int k = 0; k < 19; ++k) points.emplace_back(1.3 * k - 9.0, 0.7 * k * k - 20.0);  // > one batch of 8
    std::vector<SurfaceJet> jets(points.size());
    surface_jets(w, points, 42.0, jets);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const SurfaceJet one = surface_jet(w, points[k].x(), points[k].y(), 42.0);
      EXPECT_EQ(jets[k].zeta, one.zeta);
      EXPECT_EQ(jets[k].dzeta_dn, one.dzeta_dn);
      EXPECT_EQ(jets[k].dzeta_de, one.dzeta_de);
      EXPECT_EQ(jets[k].dzeta_dt, one.dzeta_dt);
    }
  }
  const WaveField calm;
  std::vector<Vec2> points(3, Vec2(1.0, 2.0));
  std::vector<SurfaceJet> jets(3, SurfaceJet{1.0, 1.0, 1.0, 1.0});
  surface_jets(calm, points, 0.0, jets);
  EXPECT_EQ(jets[2].zeta, 0.0);
  EXPECT_EQ(jets[2].dzeta_dt, 0.0);
}

TEST(WaveSurface, EntriesBeyondNAreIgnored) {
  WaveField w = make_wave_field(sea(WaveSpectrum::jonswap, 16));
  WaveField cut = w;
  cut.n = 5;
  WaveField clean = cut;
  for (int i = 5; i < WaveField::kMaxComponents; ++i) {
    clean.a[i] = clean.kn[i] = clean.ke[i] = clean.omega[i] = clean.phase[i] = clean.q[i] = 0.0;
    cut.kn[i] = std::numeric_limits<double>::quiet_NaN();  // garbage must not leak in
  }
  EXPECT_EQ(elevation(cut, 2.0, 3.0, 4.0), elevation(clean, 2.0, 3.0, 4.0));
  EXPECT_EQ(surface_jet(cut, 2.0, 3.0, 4.0).dzeta_dt, surface_jet(clean, 2.0, 3.0, 4.0).dzeta_dt);
  EXPECT_EQ(orbital_velocity(cut, 2.0, 3.0, 0.5, 4.0), orbital_velocity(clean, 2.0, 3.0, 0.5, 4.0));
}

// ------------------------------------------------------------------ kinematics

TEST(WaveOrbital, SurfaceVerticalVelocityIsMinusDzetaDtInNed) {
  WaveSpectrumParams p = sea(WaveSpectrum::jonswap, 16);
  p.steepness = 0.0;
  const WaveField w = make_wave_field(p);
  for (double t = 0.0; t < 20.0; t += 1.3) {
    const Vec3 v = orbital_velocity(w, 4.0, -3.0, 0.0, t);
    const SurfaceJet j = surface_jet(w, 4.0, -3.0, t);
    EXPECT_NEAR(v.z(), -j.dzeta_dt, 1e-12);  // NED z down, zeta up
  }
}

TEST(WaveOrbital, DecaysAsExpMinusKDepth) {
  const WaveField w = single_component(0.0, 0.5);
  const double k = wavenumber(w, 0);
  const Vec3 v0 = orbital_velocity(w, 1.0, 2.0, 0.0, 3.0);
  ASSERT_GT(v0.norm(), 0.1);
  for (const double d : {0.5, 2.0, 5.0}) {
    const Vec3 v = orbital_velocity(w, 1.0, 2.0, d, 3.0);
    EXPECT_NEAR(v.x(), v0.x() * std::exp(-k * d), 1e-14);
    EXPECT_NEAR(v.z(), v0.z() * std::exp(-k * d), 1e-14);
  }
  EXPECT_EQ(orbital_velocity(w, 1.0, 2.0, -1.0, 3.0), v0);  // above the surface: as at it
  EXPECT_LT(orbital_velocity(w, 1.0, 2.0, 1e4, 3.0).norm(), 1e-300);
}

TEST(WaveOrbital, AtNedPointUsesDepthBelowTheLocalSurface) {
  const WaveField w = make_wave_field(sea());
  for (double t = 0.0; t < 10.0; t += 1.1) {
    const double zeta = elevation(w, 1.0, -2.0, t);
    const Vec3 expected = orbital_velocity(w, 1.0, -2.0, 0.6 + zeta, t);
    const Vec3 v = orbital_velocity_at(w, 1.0, -2.0, 0.6, t);
    EXPECT_NEAR((v - expected).norm(), 0.0, 1e-15);
  }
  // Above the surface (down < -zeta): as at the surface.
  EXPECT_EQ(orbital_velocity_at(w, 1.0, -2.0, -5.0, 3.0), orbital_velocity(w, 1.0, -2.0, 0.0, 3.0));
}

TEST(WaveOrbital, UnderACrestWaterMovesWithTheWave) {
  // Airy: speed a*omega on the orbit; under a crest the water moves in the propagation direction.
  const WaveField w = single_component(0.0, 0.0);  // travels south
  const double speed = w.a[0] * w.omega[0];
  // Crest at north = 0 when theta = 0: t = phase / omega.
  const double t_crest = w.phase[0] / w.omega[0];
  ASSERT_NEAR(elevation(w, 0.0, 0.0, t_crest), w.a[0], 1e-12);
  const Vec3 v = orbital_velocity(w, 0.0, 0.0, 0.0, t_crest);
  EXPECT_NEAR(v.x(), -speed, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
  for (double t = 0.0; t < 10.0; t += 0.7) EXPECT_NEAR(orbital_velocity(w, 3.0, 1.0, 0.0, t).norm(), speed, 1e-12);
}

}  // namespace
}  // namespace brisa

namespace brisa {
namespace {

TEST(WaveOrbital, LinearVariantEqualsInvertedOneWithoutSteepness) {
  WaveSpectrumParams p;
  p.significant_height_m = 0.5;
  p.peak_period_s = 4.0;
  p.steepness = 0.0;  // no horizontal displacement: nothing to invert
  const WaveField w = make_wave_field(p);
  const Vec3 a = orbital_velocity(w, 3.0, -2.0, 0.4, 7.5);
  const Vec3 b = orbital_velocity_linear(w, 3.0, -2.0, 0.4, 7.5);
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12);
  EXPECT_GT(a.norm(), 0.0);
}

TEST(WaveOrbital, BatchedLinearVariantGivesTheSingleCallBits) {
  WaveSpectrumParams p;
  p.significant_height_m = 0.3;
  p.peak_period_s = 3.0;
  p.components = 11;  // a partial last block
  const WaveField w = make_wave_field(p);
  const Vec3 points[3] = {Vec3(1.0, 2.0, 0.4), Vec3(-3.0, 0.5, 0.0), Vec3(0.2, -7.0, -0.3)};
  Vec3 out[3];
  orbital_velocities_linear(w, points, 4.2, out);
  for (int k = 0; k < 3; ++k) {
    const Vec3 one = orbital_velocity_linear(w, points[k].x(), points[k].y(), points[k].z(), 4.2);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out[k][i], one[i]);
  }
}

TEST(WaveOrbital, LinearVariantStaysCloseWithSteepness) {
  WaveSpectrumParams p;
  p.significant_height_m = 0.3;
  p.peak_period_s = 3.0;
  p.steepness = 0.5;
  const WaveField w = make_wave_field(p);
  double worst = 0.0, scale = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.37 * i;
    const Vec3 a = orbital_velocity(w, 1.0, 2.0, 0.4, t);
    worst = std::max(worst, (a - orbital_velocity_linear(w, 1.0, 2.0, 0.4, t)).norm());
    scale = std::max(scale, a.norm());
  }
  EXPECT_LT(worst, 0.5 * scale);  // same wave, phase shifted by O(Q a k)
}

}  // namespace
}  // namespace brisa
