#include "rl/action.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace brisa::rl {

Actuation map_action(std::span<const ActionKind> kinds, PropellerMapping mapping, const BoatModel& m,
                     const float* action, Actuation out) {
  const BoatParams& p = m.params;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const double a = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
    switch (kinds[i]) {
      case ActionKind::sheet: out.sheet_rad = 0.5 * (a + 1.0) * deg2rad(p.boom.max_angle_deg); break;
      case ActionKind::rudder: out.rudder_rad = a * deg2rad(p.rudder.max_angle_deg); break;
      case ActionKind::propeller: {
        const double x = a * p.propeller.max_level;
        out.propeller = static_cast<int>(mapping == PropellerMapping::round ? std::lround(x) : std::trunc(x));
        break;
      }
    }
  }
  return out;
}

}  // namespace brisa::rl
