// GNSS receiver: position of the antenna as WGS84 latitude / longitude /
// height, from the scenario origin through a local tangent plane
// (GeographicLib::LocalCartesian, Karney 2013; it works in ENU, Brisa in
// NED: east = y, north = x, up = -z), plus speed and course over ground of
// the antenna. Noise: independent zero-mean Gaussian per axis (north, east:
// sigma_h each; down: sigma_v; velocity north / east / down: sigma_vel).
#pragma once

#include <memory>

#include "core/rng.h"
#include "core/types.h"
#include "sim/sensors/readings.h"
#include "sim/state.h"

namespace GeographicLib {
class LocalCartesian;
}

namespace brisa {

struct GpsNoise {
  double horizontal_m = 0.0;  ///< per horizontal axis [m]
  double vertical_m = 0.0;    ///< [m]
  double velocity_mps = 0.0;  ///< per axis [m/s]
};

class Gps {
 public:
  /// Local tangent plane at the scenario origin [deg, deg, m above the ellipsoid].
  Gps(double origin_lat_deg, double origin_lon_deg, double origin_alt_m = 0.0);

  /// Geodetic coordinates of a NED point of the scenario frame.
  void ned_to_geodetic(const Vec3& p_n, double& lat_deg, double& lon_deg, double& alt_m) const;

  /// Samples the receiver at antenna r_ant (body): six normal draws, always
  /// in the order n, e, d, v_n, v_e, v_d. Fills the values only (not the stamp).
  void sample(const Vec3& r_ant, const GpsNoise& noise, const BoatState& s, const Mat3& R, Rng& rng,
              GpsReading& out) const;

  double origin_lat_deg() const { return lat0_; }
  double origin_lon_deg() const { return lon0_; }

 private:
  double lat0_, lon0_;
  std::shared_ptr<const GeographicLib::LocalCartesian> plane_;  ///< immutable, shared by copies
};

}  // namespace brisa
