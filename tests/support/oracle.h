// A scripted "oracle" for the waypoint tasks (Eboat62/63-v0 observation
// layout): steer at the waypoint, trim the sail from the apparent wind
// angle, and (with a propeller) motor at full power. Shows that the task is
// solvable; not a sailing controller (that is the agents' PID).
#pragma once

#include <algorithm>
#include <cmath>

namespace brisa::testing {

/// obs = [distance, trajectory angle, surge, AWS, AWA] scaled to [-1, 1]
/// (angles / 180 deg); writes [sheet, rudder(, propeller)].
inline void oracle_action(const float* obs, float* action, bool propeller) {
  const float trajectory = obs[1];                       // 1 = waypoint 180 deg to starboard
  const float awa = std::abs(obs[4]);                    // 0 = head to wind, 1 = dead run
  action[0] = awa * 2.0f - 1.0f;                         // sheet = |AWA| / 2: 0 head to wind, 90 running
  action[1] = std::clamp(trajectory, -1.0f, 1.0f);  // rudder = trajectory angle / 3: gentle,
                                                  // as the boat turns ~100 deg/s on full rudder
  if (propeller) action[2] = 1.0f;
}

}  // namespace brisa::testing
