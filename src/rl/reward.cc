#include "rl/reward.h"

#include <algorithm>
#include <cmath>

namespace brisa::rl {

double max_distance(const RewardParams& p, double d0_m) {
  return p.dmax_factor * d0_m + p.dmax_margin_m;
}

RewardOutcome waypoint_reward(const RewardParams& p, double d_prev_m, double d_m, double d_max_m,
                              double propeller_level) {
  RewardOutcome out;
  const double ps = std::min(std::abs(propeller_level), p.propeller_max_level);
  const double dd = d_prev_m - d_m;  // progress toward the goal this step
  if (d_m < p.success_radius_m) {
    out.reward = 1.0;
    out.success = true;
  } else if (d_m > d_max_m) {
    out.reward = -1.0;
    out.too_far = true;
  } else if (dd > 0.0) {
    out.reward = dd / d_max_m * (1.0 - p.progress_propeller_cut * ps / p.propeller_max_level);
  } else {
    out.reward = p.regress_gain * dd / d_max_m - p.regress_propeller_penalty * ps;
  }
  return out;
}

}  // namespace brisa::rl
