// Sea surface: a sum of Gerstner components (paper Eqs. 6-7) whose
// amplitudes, frequencies and directions come from a wave spectrum
// (Pierson-Moskowitz or JONSWAP), with seed-driven random phases.
// Frames: NED horizontal coordinates (north, east) [m]; elevation zeta is
// positive UP (the free surface is at z_down = -zeta).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/fast_trig.h"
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

/// The reference offsets d = P0 - x of points followed from one call to the
/// next (the hull strips, step after step), in blocks of four lanes: the warm
/// start of surface_jets_tracked(). Plain data, copied with its owner;
/// clear() after anything but a regular step (reset, teleport) makes the next
/// call cold (a stale track is detected and costs passes, not accuracy).
struct SurfaceTrack {
  static constexpr int kMaxBlocks = 8;  ///< 32 points
  int blocks = 0;   ///< block count of the stored offsets
  int history = 0;  ///< calls stored (0: cold start; up to 3)
  int passes = 0;   ///< Newton passes of the last call, summed over blocks (cold iterations not counted)
  /// Offsets of the last three calls [m]: [0] the last, [1] the one before, [2] before that.
  std::array<std::array<Double4, kMaxBlocks>, 3> dn, de;
  void clear() { history = 0; }
};

/// Four points in the lanes of Double4 (the points of a block; idle lanes
/// may repeat any point), and their surface jets.
struct PointBlock {
  Double4 north, east;
};
struct SurfaceJetBlock {
  Double4 zeta, dzeta_dn, dzeta_de, dzeta_dt;
};

/// surface_jets for tracked points, solved by Newton's method instead of a
/// fixed number of fixed-point iterations: F(d) = d - S(x + d) = 0, with
/// J = dP/dP0 from the same pass as the jet. The first guess extrapolates the
/// track's last offsets in time (quadratic from three, linear from two; a cold
/// start takes inversion_iterations fixed-point iterations first). Passes
/// repeat until the Newton step moves the shortest wave's phase by at most
/// kTrackedPhaseTolerance rad (a hundredth of it from a cold start; at most
/// kTrackedMaxPasses); the jet of the last pass is that of the surface point
/// over x + r (r the residual), moved to x to first order. Solves min(points, out) blocks (at most
/// SurfaceTrack::kMaxBlocks) and writes their offsets back into track.
inline constexpr double kTrackedPhaseTolerance = 5e-3;
inline constexpr int kTrackedMaxPasses = 8;
void surface_jets_tracked(const WaveField& w, std::span<const PointBlock> points, double t, SurfaceTrack& track,
                          std::span<SurfaceJetBlock> out);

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

/// The sea at one boat for one physics step, from one setup of the
/// components: surface_jets_tracked at the hull strips and
/// orbital_velocities_linear at the underwater foils (the same results), with
/// the velocity's rate of change along each foil's path at its NED velocity
/// foil_motion: du/dt = du/dtheta (k . p_dot - w) + du/d(depth) depth_dot.
void sea_at_boat(const WaveField& w, double t, std::span<const PointBlock> strips, SurfaceTrack& track,
                 std::span<SurfaceJetBlock> jets, std::span<const Vec3> foils, std::span<const Vec3> foil_motion,
                 std::span<Vec3> foil_velocities, std::span<Vec3> foil_velocity_rates);

/// orbital_velocity at the NED point (north, east, down): the depth below the
/// local surface is down + zeta(north, east) (clamped >= 0). One inversion
/// serves both, so this is cheaper than elevation() + orbital_velocity().
Vec3 orbital_velocity_at(const WaveField& w, double north, double east, double down_m, double t);

}  // namespace brisa
