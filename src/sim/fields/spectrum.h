// One-sided wave spectra S(omega) in terms of H_s and T_p, and their
// equal-energy discretisation (used by make_wave_field, waves.cc).
#pragma once

#include <span>

#include "sim/fields/waves.h"

namespace brisa {

/// Spectral density S(omega) [m^2 s / rad], omega > 0 [rad/s].
/// Pierson-Moskowitz (Pierson & Moskowitz 1964) in the H_s-T_p form of
/// DNV-RP-C205 (2010) §3.5.5:
///   S_PM = 5/16 H_s^2 w_p^4 w^-5 exp(-5/4 (w/w_p)^-4),  w_p = 2 pi / T_p.
/// JONSWAP (Hasselmann et al. 1973), DNV-RP-C205 §3.5.5:
///   S_J = A_g S_PM g^exp(-0.5 ((w - w_p) / (s w_p))^2),
///   A_g = 1 - 0.287 ln g,  s = 0.07 (w <= w_p), 0.09 (w > w_p).
double spectral_density(const WaveSpectrumParams& p, double omega);

/// Zeroth moment m0 = integral of S over omega [m^2] (numerical for JONSWAP;
/// exactly H_s^2/16 for PM, whose cumulative integral is closed-form).
double spectral_m0(const WaveSpectrumParams& p);

/// Splits the spectrum into out.size() bins of equal energy m0/n and writes
/// each bin's energy median (the quantile (i + 1/2)/n of the normalised
/// cumulative spectrum), in increasing order [rad/s].
void equal_energy_frequencies(const WaveSpectrumParams& p, std::span<double> out);

}  // namespace brisa
