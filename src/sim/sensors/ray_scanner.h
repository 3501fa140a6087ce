// Ray scanner: the bow "beam detector" of eboat4 / eboat4trOD (spec §7,
// Gazebo ray sensor `head_hokuyo_sensor`): 121 horizontal rays from -1.05
// to +1.05 rad about the bow, 0.1..60 m, Gaussian range noise sigma 0.01 m,
// 40 Hz, at camera_link (spec §1.7; boat file sensors.ray_scanner_m).
// Exact ray / outline intersection (sim/world/raycast.h), not sampling.
//
// Ray i has bearing half_fov - i * step relative to the bow, + = starboard
// (Brisa's convention), so ray 0 is the starboard-outer ray: Gazebo's first
// sample (its angle -1.05 about z up). The rays stay horizontal when the
// boat heels (obstacles are vertical prisms); the mount moves with the pose.
// A ray reports the first outline met at t in [min, max] range, plus noise,
// clamped to [min, max]; max range where nothing is met (the originals map
// Gazebo's inf to range_max, spec §7). Noise: one normal draw per ray, in
// ray order 0..n-1, at every scan, hit or not: a scan always takes exactly
// n draws from the caller's Rng (or, with noise_on_hits_only, one per ray
// that hits). No allocation per scan (docs/world.md).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "sim/model/params.h"
#include "sim/sensors/readings.h"
#include "sim/sensors/sample_clock.h"
#include "sim/state.h"
#include "sim/world/obstacle_set.h"

namespace brisa {

/// Sample indices first..last (inclusive) whose minimum forms one sector.
struct ScanSector {
  int first = 0, last = 0;
};

struct RayScannerConfig {
  Vec3 mount_m = Vec3::Zero();  ///< body FRD point [m] (sensors.ray_scanner_m)
  int rays = 121;
  double half_fov_rad = 1.05;   ///< spec §7 (60.16 deg); step = 2 half_fov / (rays - 1)
  double min_range_m = 0.1;
  double max_range_m = 60.0;
  double noise_m = 0.01;        ///< sigma [m]
  double rate_hz = 40.0;
  /// false (the default): one draw per ray, hit or not (a fixed use of a
  /// shared stream, as the RL tasks need); true: draws only for the rays
  /// that hit, in ray order (a stream of its own: SensorSuite).
  bool noise_on_hits_only = false;
  /// The originals' sectors (spec §7 table; Python slices, so samples 23,
  /// 47, 72, 96, 120 are in none): [port-outer, port, ahead, starboard,
  /// starboard-outer].
  std::array<ScanSector, kScanSectors> sectors{{{97, 119}, {73, 95}, {48, 71}, {24, 46}, {0, 22}}};
};

/// Empty when usable, else the first problem ("rays = 1: must be >= 2").
std::string ray_scanner_problem(const RayScannerConfig& c);

/// The boat file's scanner (sensors.ray_scanner_*: mount, rate, noise,
/// range); rays, field of view and sectors are the originals' (spec §7).
RayScannerConfig ray_scanner_config(const SensorParams& p);

struct RayScanReading : SampleStamp {
  std::vector<double> ranges_m;  ///< per ray [m], in [min, max] range
  std::vector<int> obstacle;     ///< per ray: index of the obstacle seen, -1 = none
  std::array<double, kScanSectors> sectors_m{};  ///< minima, order of RayScannerConfig::sectors
  bool pose_valid = true;        ///< false: non-finite pose or time, every ray at max range
};

class RayScanner {
 public:
  /// Throws std::invalid_argument when ray_scanner_problem(c) is not empty.
  explicit RayScanner(const RayScannerConfig& c = {});

  const RayScannerConfig& config() const { return config_; }
  const RayScanReading& reading() const { return reading_; }
  /// Bearing of ray i relative to the bow [rad], + = starboard.
  double bearing_rad(int i) const { return config_.half_fov_rad - i * step_; }

  /// Invalidates the reading and restarts the sample grid.
  void reset();

  /// Scans now from origin_ne (north, east) [m] with the boat heading [rad],
  /// obstacles at time t_s.
  void scan(const ObstacleSet& set, const Vec2& origin_ne, double heading_rad, double t_s, Rng& rng);
  /// Scans now from the mount of a boat at pose `boat` (yaw only).
  void scan(const ObstacleSet& set, const Pose2& boat, double t_s, Rng& rng);
  /// Scans now from the mount of the state's boat (R: body -> NED, heel moves the mount).
  void scan(const ObstacleSet& set, const BoatState& s, const Mat3& R, Rng& rng);
  /// Scans when a sample is due at s.time_s (rate_hz grid); true when it did.
  bool update(const ObstacleSet& set, const BoatState& s, const Mat3& R, Rng& rng);
  /// A sample of a world without obstacles at t_s: every ray at max range,
  /// nothing cast and no noise drawn (what scan() of an empty set reports,
  /// less its 121 draws).
  void clear(double t_s);

 private:
  void cast(const ObstacleSet& set, int obstacle, const Frame2& fr, const Vec2& origin, double heading);

  RayScannerConfig config_;
  double step_ = 0.0;
  std::vector<Vec2> body_dirs_;   ///< per ray: (cos, sin) of its bearing
  std::vector<Vec2> world_dirs_;  ///< per ray, this scan
  std::vector<double> best_;      ///< per ray: nearest hit so far [m]
  SampleClock clock_;
  RayScanReading reading_;
};

}  // namespace brisa
