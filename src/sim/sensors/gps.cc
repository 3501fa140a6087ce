#include "sim/sensors/gps.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

#include "core/units.h"
#include "sim/body_point.h"

namespace brisa {

Gps::Gps(double origin_lat_deg, double origin_lon_deg, double origin_alt_m)
    : lat0_(origin_lat_deg),
      lon0_(origin_lon_deg),
      plane_(std::make_shared<const GeographicLib::LocalCartesian>(origin_lat_deg, origin_lon_deg,
                                                                   origin_alt_m)) {}

void Gps::ned_to_geodetic(const Vec3& p_n, double& lat_deg, double& lon_deg, double& alt_m) const {
  // NED -> ENU: (x, y, z)_ENU = (east, north, -down)
  plane_->Reverse(p_n.y(), p_n.x(), -p_n.z(), lat_deg, lon_deg, alt_m);
}

void Gps::sample(const Vec3& r_ant, const GpsNoise& noise, const BoatState& s, const Mat3& R,
                 Rng& rng, GpsReading& out) const {
  // antenna position and velocity over ground, NED
  Vec3 p = point_position_n(s, R, r_ant);
  Vec3 v = R * point_velocity_b(s, r_ant);
  p.x() += noise.horizontal_m * rng.normal();
  p.y() += noise.horizontal_m * rng.normal();
  p.z() += noise.vertical_m * rng.normal();
  v.x() += noise.velocity_mps * rng.normal();
  v.y() += noise.velocity_mps * rng.normal();
  v.z() += noise.velocity_mps * rng.normal();

  out.north_m = p.x();
  out.east_m = p.y();
  out.down_m = p.z();
  ned_to_geodetic(p, out.lat_deg, out.lon_deg, out.alt_m);
  out.sog_mps = std::hypot(v.x(), v.y());
  out.cog_rad = out.sog_mps > 0.0 ? wrap_2pi(std::atan2(v.y(), v.x())) : 0.0;
}

}  // namespace brisa
