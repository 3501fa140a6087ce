// Sensor readings: plain structs, SI units and radians (the CSV writer
// converts). Every reading carries the simulation time of its sample and a
// valid flag (false until the first sample after SensorSuite::reset()), and
// `fresh` (sampled on the latest SensorSuite::update()). Between samples a
// reading holds its last value. Frames and signs: docs/sensors.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace brisa {

/// Common header of every reading.
struct SampleStamp {
  double t_s = 0.0;          ///< simulation time of the sample [s]
  bool valid = false;        ///< a sample has been taken since reset()
  bool fresh = false;        ///< sampled on the latest update()
  std::uint64_t count = 0;   ///< samples since reset()
};

/// Masthead anemometer + vane, measured in the deck plane (it heels with the boat).
struct WindSensorReading : SampleStamp {
  double aws_mps = 0.0;  ///< apparent wind speed in the deck plane [m/s], >= 0
  double awa_rad = 0.0;  ///< apparent wind angle (-pi, pi]: where the wind comes FROM vs the bow;
                         ///< 0 = head to wind, +pi/2 = from starboard, +-pi = dead run
};

/// GNSS receiver at the antenna.
struct GpsReading : SampleStamp {
  double lat_deg = 0.0, lon_deg = 0.0;  ///< WGS84 geodetic [deg]
  double alt_m = 0.0;                   ///< height above the ellipsoid [m] (origin at origin_alt_m)
  double north_m = 0.0, east_m = 0.0, down_m = 0.0;  ///< the same fix in the scenario NED frame [m]
  double sog_mps = 0.0;                 ///< speed over ground (horizontal) [m/s]
  double cog_rad = 0.0;                 ///< course over ground, compass [0, 2 pi); 0 when SOG = 0
};

/// Inertial measurement unit (attitude from its filter, gyro, accelerometer).
struct ImuReading : SampleStamp {
  double roll_rad = 0.0, pitch_rad = 0.0;  ///< zyx Euler angles, + = starboard down / bow up
  double heading_rad = 0.0;                ///< compass heading [0, 2 pi)
  std::array<double, 3> rate_radps{};      ///< body rates [p q r] (FRD) [rad/s]
  std::array<double, 3> specific_force_mps2{};  ///< a - g at the IMU, FRD [m/s^2]; level at rest: (0, 0, -g)
};

/// Paddle-wheel / ultrasonic log: surge through the water.
struct SpeedLogReading : SampleStamp {
  double surge_mps = 0.0;  ///< u_r = u - u_current (body x) [m/s], + = forward
};

/// Indices of the paper's sensor-array vector (§4.2.2), in its order.
enum SensorArrayIndex : std::size_t {
  kArrayDistance = 0,     ///< horizontal distance to the waypoint [m]
  kArrayTrajectoryAngle,  ///< waypoint bearing - heading, (-pi, pi], + = waypoint to starboard [rad]
  kArraySurge,            ///< surge through the water [m/s]
  kArrayAws,              ///< apparent wind speed [m/s]
  kArrayAwa,              ///< apparent wind angle [rad] (WindSensorReading convention)
  kArrayBoom,             ///< actual boom angle, + = boom to starboard [rad]
  kArrayRudder,           ///< rudder angle, + = turns to starboard [rad]
  kArrayPropeller,        ///< propeller level (-max..max) [1]
  kArrayRoll,             ///< roll, + = starboard down [rad]
  kArraySize
};

/// The paper's sensor-array vector, sampled every sensor_array_period_s.
struct SensorArrayReading : SampleStamp {
  std::array<double, kArraySize> values{};  ///< layout: SensorArrayIndex
  bool has_waypoint = false;   ///< false: distance and trajectory angle are 0 (as Yara)
  double sheet_limit_rad = 0.0;  ///< sheet (cable) limit: what Yara reported as "boom angle"
  double north_m = 0.0, east_m = 0.0;  ///< position used for the waypoint terms (Yara's x, y)
  double operator[](std::size_t i) const { return values[i]; }
};

/// Sectors of the bow ray scanner (spec §7; RayScannerConfig::sectors).
inline constexpr std::size_t kScanSectors = 5;

/// The bow ray scanner's five sector minima (the full 121-ray scan of the
/// latest sample: SensorSuite::scanner().reading()).
struct ScanReading : SampleStamp {
  /// [port-outer, port, ahead, starboard, starboard-outer] [m], in [min, max]
  /// range; max range where nothing is seen (also before the first sample).
  std::array<double, kScanSectors> sectors_m{};
  bool scanned = false;     ///< rays were cast (false: the world has no obstacle, nothing to see)
  bool pose_valid = true;   ///< false: non-finite pose or time, every ray at max range
};

/// Everything the suite measures.
struct SensorReadings {
  WindSensorReading wind;
  GpsReading gps;
  ImuReading imu;
  SpeedLogReading speed_log;
  SensorArrayReading array;
  ScanReading scan;
};

}  // namespace brisa
