// Heading autopilot for scripted runs and the validation manoeuvres: a PD
// law on the heading error, rudder = clamp(k_p e - k_r r, +-max), with
// e = wrap(psi_ref - psi) and r the yaw rate (+ rudder turns to starboard,
// i.e. increases the heading; docs/frames.md). Not the agents' PID.
#pragma once

#include <algorithm>

#include "core/units.h"

namespace brisa {

struct AutopilotGains {
  double heading_gain = 1.5;  ///< k_p: rudder [rad] per heading error [rad]
  double rate_gain_s = 0.3;   ///< k_r: rudder [rad] per yaw rate [rad/s]
};

/// Rudder target [rad] to hold heading_ref_rad.
inline double autopilot_rudder(const AutopilotGains& g, double heading_ref_rad, double heading_rad,
                               double yaw_rate_radps, double max_rudder_rad) {
  const double e = wrap_pi(heading_ref_rad - heading_rad);
  return std::clamp(g.heading_gain * e - g.rate_gain_s * yaw_rate_radps, -max_rudder_rad, max_rudder_rad);
}

}  // namespace brisa
