#include "agents/mission/point_of_sail.h"

#include <cmath>
#include <numbers>

namespace brisa::agents {

PointOfSail point_of_sail(double twa_rad) {
  const double deg = std::abs(std::remainder(twa_rad, 2.0 * std::numbers::pi)) * 180.0 / std::numbers::pi;
  if (deg < 30.0) return PointOfSail::in_irons;
  if (deg < 60.0) return PointOfSail::close_hauled;
  if (deg < 80.0) return PointOfSail::close_reach;
  if (deg < 100.0) return PointOfSail::beam_reach;
  if (deg < 150.0) return PointOfSail::broad_reach;
  return PointOfSail::running;
}

}  // namespace brisa::agents
