#include "sim/sensors/sensor_array.h"

#include <cmath>

#include "core/units.h"

namespace brisa {

void compose_sensor_array(const ArrayInputs& in, const BoatState& s, const Vec2* waypoint_ne,
                          SensorArrayReading& out) {
  auto& x = out.values;
  out.has_waypoint = waypoint_ne != nullptr;
  x[kArrayDistance] = 0.0;
  x[kArrayTrajectoryAngle] = 0.0;
  if (waypoint_ne != nullptr) {
    const double dn = waypoint_ne->x() - in.north_m;
    const double de = waypoint_ne->y() - in.east_m;
    x[kArrayDistance] = std::hypot(dn, de);
    if (x[kArrayDistance] > 0.0) x[kArrayTrajectoryAngle] = wrap_pi(std::atan2(de, dn) - in.heading_rad);
  }
  x[kArraySurge] = in.surge_mps;
  x[kArrayAws] = in.aws_mps;
  x[kArrayAwa] = in.awa_rad;
  x[kArrayBoom] = s.boom_rad;
  x[kArrayRudder] = s.rudder_rad;
  x[kArrayPropeller] = static_cast<double>(s.propeller_level);
  x[kArrayRoll] = in.roll_rad;
  out.sheet_limit_rad = s.sheet_limit_rad;
  out.north_m = in.north_m;
  out.east_m = in.east_m;
}

}  // namespace brisa
