// The immediate return of paper Algorithm 2 (Yara, §5.2.2), and the
// episode's end conditions that come with it.
#pragma once

#include "rl/task.h"

namespace brisa::rl {

struct RewardOutcome {
  double reward = 0.0;
  bool success = false;  ///< D_t < success radius: +1, terminated
  bool too_far = false;  ///< D_t > D_max: -1, terminated
};

/// D_max = dmax_factor * D_0 + dmax_margin_m (Algorithm 2 line 3: 1.25 D_0).
double max_distance(const RewardParams& p, double d0_m);

/// r_t from D_{t-1}, D_t [m], D_max [m] and the propeller level PS_t
/// (Algorithm 2 lines 5-13):
///   D_t < 5            -> +1
///   D_t > D_max        -> -1
///   dD = D_{t-1} - D_t > 0 -> dD / D_max * (1 - 0.9 |PS_t| / 5)
///   otherwise          -> dD / D_max - 0.01 |PS_t|
RewardOutcome waypoint_reward(const RewardParams& p, double d_prev_m, double d_m, double d_max_m,
                              double propeller_level);

}  // namespace brisa::rl
