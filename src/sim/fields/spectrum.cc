#include "sim/fields/spectrum.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace brisa {
namespace {

// Numerical grid for the JONSWAP cumulative spectrum: S is negligible below
// 0.25 w_p (exp(-5/4 * 256)); above kHi the peak factor is 1 (exp(-0.5 (5/0.09)^2)
// underflows) so the tail is A_g times the closed-form PM tail.
constexpr double kLo = 0.25;  // in units of w_p
constexpr double kHi = 6.0;
constexpr int kSteps = 8000;  // trapezoid panels (step 7e-4 w_p, peak width 0.07 w_p)

double peak_omega(const WaveSpectrumParams& p) { return kTwoPi / p.peak_period_s; }

// PM cumulative integral from 0 to w: (H_s^2/16) exp(-5/4 (w_p/w)^4).
double pm_cumulative(double hs, double wp, double w) {
  if (w <= 0.0) return 0.0;
  const double u = std::pow(wp / w, 4);
  return hs * hs / 16.0 * std::exp(-1.25 * u);
}

// Inverse of pm_cumulative: w with F(w) = f, 0 < f < H_s^2/16.
double pm_quantile(double hs, double wp, double f) {
  const double u = -0.8 * std::log(f / (hs * hs / 16.0));
  return wp / std::sqrt(std::sqrt(u));
}

double jonswap_gamma_factor(const WaveSpectrumParams& p) { return 1.0 - 0.287 * std::log(p.gamma); }

}  // namespace

double spectral_density(const WaveSpectrumParams& p, double omega) {
  if (!(omega > 0.0)) return 0.0;
  const double hs = p.significant_height_m;
  const double wp = peak_omega(p);
  const double x = wp / omega;
  const double x4 = x * x * x * x;
  const double pm = 5.0 / 16.0 * hs * hs * x4 / omega * std::exp(-1.25 * x4);
  if (p.spectrum == WaveSpectrum::pierson_moskowitz) return pm;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double d = (omega - wp) / (sigma * wp);
  return jonswap_gamma_factor(p) * pm * std::pow(p.gamma, std::exp(-0.5 * d * d));
}

double spectral_m0(const WaveSpectrumParams& p) {
  const double hs = p.significant_height_m;
  if (p.spectrum == WaveSpectrum::pierson_moskowitz) return hs * hs / 16.0;
  const double wp = peak_omega(p);
  const double h = (kHi - kLo) * wp / kSteps;
  double sum = 0.5 * (spectral_density(p, kLo * wp) + spectral_density(p, kHi * wp));
  for (int j = 1; j < kSteps; ++j) sum += spectral_density(p, (kLo + j * (kHi - kLo) / kSteps) * wp);
  const double tail = jonswap_gamma_factor(p) * (hs * hs / 16.0 - pm_cumulative(hs, wp, kHi * wp));
  return sum * h + tail;
}

void equal_energy_frequencies(const WaveSpectrumParams& p, std::span<double> out) {
  const int n = static_cast<int>(out.size());
  if (n == 0) return;
  const double hs = p.significant_height_m;
  const double wp = peak_omega(p);
  if (p.spectrum == WaveSpectrum::pierson_moskowitz) {
    for (int i = 0; i < n; ++i) out[i] = pm_quantile(hs, wp, (i + 0.5) / n * hs * hs / 16.0);
    return;
  }
  // JONSWAP: trapezoid cumulative on the grid, linear interpolation inside a
  // panel; targets beyond the grid fall in the PM-shaped tail (inverted exactly).
  const double m0 = spectral_m0(p);
  const double h = (kHi - kLo) * wp / kSteps;
  double cum = 0.0;
  double w0 = kLo * wp;
  double s0 = spectral_density(p, w0);
  int i = 0;
  for (int j = 1; j <= kSteps && i < n; ++j) {
    const double w1 = (kLo + j * (kHi - kLo) / kSteps) * wp;
    const double s1 = spectral_density(p, w1);
    const double next = cum + 0.5 * (s0 + s1) * h;
    while (i < n && (i + 0.5) / n * m0 <= next) {
      const double target = (i + 0.5) / n * m0;
      out[i++] = w0 + (w1 - w0) * (target - cum) / std::max(next - cum, 1e-300);
    }
    cum = next;
    w0 = w1;
    s0 = s1;
  }
  const double a_g = jonswap_gamma_factor(p);
  for (; i < n; ++i) {
    const double beyond = ((i + 0.5) / n * m0 - cum) / a_g;  // PM energy past kHi w_p
    const double f = pm_cumulative(hs, wp, kHi * wp) + beyond;
    out[i] = pm_quantile(hs, wp, std::min(f, (1.0 - 1e-12) * hs * hs / 16.0));
  }
}

}  // namespace brisa
