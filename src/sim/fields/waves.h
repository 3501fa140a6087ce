// Sea surface: a sum of Gerstner components (paper Eqs. 6-7) whose
// amplitudes, frequencies and directions come from a wave spectrum
// (Pierson-Moskowitz or JONSWAP), with seed-driven random phases.
// Frames: NED horizontal coordinates (north, east) [m]; elevation zeta is
// positive UP (the free surface is at z_down = -zeta).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/types.h"

namespace brisa {

enum class WaveSpectrum { jonswap, pierson_moskowitz };

/// Explicit sea-state description (scenario `waves:` with model gerstner).
struct WaveSpectrumParams {
  WaveSpectrum spectrum = WaveSpectrum::jonswap;
  double significant_height_m = 0.0;  ///< H_s = 4 sqrt(m0)
  double peak_period_s = 3.0;         ///< T_p
  double from_deg = 0.0;              ///< compass direction the waves come FROM
  int components = 8;                 ///< number of Gerstner components (<= kMaxComponents)
  double spread_deg = 30.0;           ///< directional spread (half-width) around the mean
  double gamma = 3.3;                 ///< JONSWAP peak enhancement
  double steepness = 0.5;             ///< Gerstner steepness Q in [0, 1] (0 = linear Airy)
  std::uint64_t seed = 0;             ///< phases and directions
};

/// The component list, in structure-of-arrays form for fast evaluation.
/// Phase of component i: theta_i = kn_i north0 + ke_i east0 - omega_i t + phase_i.
/// The evaluators read only entries i < n (n clamped to [0, kMaxComponents]).
struct WaveField {
  static constexpr int kMaxComponents = 64;
  int n = 0;                                   ///< components in use (0 = calm)
  std::array<double, kMaxComponents> a{};      ///< amplitude [m]
  std::array<double, kMaxComponents> kn{};     ///< wave vector, north component [rad/m]
  std::array<double, kMaxComponents> ke{};     ///< wave vector, east component [rad/m]
  std::array<double, kMaxComponents> omega{};  ///< angular frequency [rad/s] (omega^2 = g k)
  std::array<double, kMaxComponents> phase{};  ///< phase [rad]
  std::array<double, kMaxComponents> q{};      ///< per-component Gerstner steepness (q_i a_i k_i <= 1 summed)
  int inversion_iterations = 3;                ///< fixed-point iterations of the horizontal inversion
  double gravity_mps2 = 9.81;
};

/// Builds the components from a spectrum (deterministic from params.seed).
/// Equal-energy frequency bins, amplitudes a_i = sqrt(2 m0 / n) so that
/// 4 sqrt(sum a_i^2 / 2) = H_s exactly; uniform q_i = Q / sum_j a_j k_j.
/// H_s = 0 or components <= 0 gives a calm field (n = 0); components above
/// kMaxComponents are clamped. Throws std::invalid_argument on H_s < 0,
/// T_p <= 0, gamma < 1, spread outside [0, 180], Q outside [0, 1], g <= 0
/// or non-finite values. Entries at index >= n are zero. See docs/waves.md.
WaveField make_wave_field(const WaveSpectrumParams& params, double gravity_mps2 = 9.81);

/// H_s of the discrete field, 4 sqrt(sum a_i^2 / 2) [m].
double significant_height(const WaveField& w);

/// Forward Gerstner map (Eqs. 6-7): where the surface point with reference
/// (north0, east0) is at time t, and its elevation.
struct GerstnerPoint {
  double north = 0.0;  ///< displaced horizontal position [m]
  double east = 0.0;
  double zeta = 0.0;   ///< elevation, positive up [m]
};
GerstnerPoint gerstner_point(const WaveField& w, double north0, double east0, double t);

/// Surface elevation and its first derivatives at a fixed horizontal point.
struct SurfaceJet {
  double zeta = 0.0;      ///< elevation, positive up [m]
  double dzeta_dn = 0.0;  ///< slope along north [-]
  double dzeta_de = 0.0;  ///< slope along east [-]
  double dzeta_dt = 0.0;  ///< rate of change at the fixed point [m/s]
};

/// Elevation at horizontal point (north, east) and time t: inverts the Gerstner
/// horizontal displacement (Eq. 6) by fixed-point iterations, then Eq. 7.
double elevation(const WaveField& w, double north, double east, double t);

/// Elevation and its derivatives at a fixed horizontal point (implicit
/// differentiation through the inversion; zeta equals elevation()).
SurfaceJet surface_jet(const WaveField& w, double north, double east, double t);

/// surface_jet at several points at one time: out[i] for points[i] = (north,
/// east), the same bits as single calls; shares the per-time setup and keeps
/// several points in flight (faster than separate calls). Uses
/// min(points.size(), out.size()) entries.
void surface_jets(const WaveField& w, std::span<const Vec2> points, double t, std::span<SurfaceJet> out);

/// Water-particle velocity (NED) at a horizontal point and depth below the
/// local surface [m >= 0], deep-water decay e^{-k depth}.
/// Linear (Airy) kinematics at the phase of the inverted reference point:
/// horizontal sum a w khat cos(theta) e^{-k d}, down -sum a w sin(theta) e^{-k d}.
/// Negative depths are treated as 0.
Vec3 orbital_velocity(const WaveField& w, double north, double east, double depth_m, double t);

/// Linear (Airy) kinematics at the fixed point itself, without inverting the
/// Gerstner displacement (one pass over the components instead of
/// 1 + inversion_iterations): the phase differs from orbital_velocity() by
/// O(sum q a k). Used for the underwater foils in the physics step.
Vec3 orbital_velocity_linear(const WaveField& w, double north, double east, double depth_m, double t);

/// orbital_velocity_linear at several NED points (north, east, depth) at one
/// time, sharing the per-time setup: the same bits as single calls.
void orbital_velocities_linear(const WaveField& w, std::span<const Vec3> points, double t, std::span<Vec3> out);

/// orbital_velocity at the NED point (north, east, down): the depth below the
/// local surface is down + zeta(north, east) (clamped >= 0). One inversion
/// serves both, so this is cheaper than elevation() + orbital_velocity().
Vec3 orbital_velocity_at(const WaveField& w, double north, double east, double down_m, double t);

}  // namespace brisa
