#include "agents/pid/pid_policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"
#include "rl/observation.h"
#include "rl/registry.h"
#include "rl/reward.h"

namespace brisa::agents {

namespace {

enum Input { kDistance, kBearing, kSurge, kAws, kAwa };

// Yara's AWA (0 = running, +-pi = head wind) -> Brisa's; its own inverse.
double from_yara_awa(double a) { return a == 0.0 ? kPi : std::copysign(kPi, a) - a; }

}  // namespace

PidTaskLayout PidTaskLayout::of(const rl::TaskSpec& task) {
  PidTaskLayout l;
  l.obs_dim = static_cast<int>(task.observations.size());
  l.act_dim = static_cast<int>(task.actions.size());
  const double d_max = rl::max_distance(task.reward, task.waypoint_distance_m);
  int* slot[5] = {&l.distance, &l.bearing, &l.surge, &l.aws, &l.awa};
  for (int i = 0; i < l.obs_dim; ++i) {
    const rl::ObsTerm& t = task.observations[static_cast<std::size_t>(i)];
    int k = -1;
    switch (t.kind) {
      case rl::ObsKind::distance: k = kDistance; break;
      case rl::ObsKind::trajectory_angle: k = kBearing, l.bearing_yara = false; break;
      case rl::ObsKind::trajectory_angle_yara: k = kBearing, l.bearing_yara = true; break;
      case rl::ObsKind::surge: k = kSurge; break;
      case rl::ObsKind::aws: k = kAws; break;
      case rl::ObsKind::awa: k = kAwa, l.awa_yara = false; break;
      case rl::ObsKind::awa_yara: k = kAwa, l.awa_yara = true; break;
      default: break;
    }
    if (k < 0 || *slot[k] >= 0) continue;  // not an input, or a repeat: the first one counts
    *slot[k] = i;
    double lo = 0.0, hi = 0.0;
    rl::default_range(t.kind, d_max, lo, hi);
    l.lo[k] = t.low;
    l.hi[k] = t.high ? *t.high : hi;
    if (!(l.hi[k] > l.lo[k]))
      throw std::invalid_argument("pid: task " + task.id + ": observation " + std::to_string(i) +
                                  " has an empty range [low, high]");
  }
  std::string missing;
  const char* names[5] = {"distance", "trajectory_angle (or trajectory_angle_yara)", "surge", "aws",
                          "awa (or awa_yara)"};
  for (int k = 0; k < 5; ++k)
    if (*slot[k] < 0) missing += std::string(missing.empty() ? "" : ", ") + names[k];
  for (int i = 0; i < l.act_dim; ++i) {
    switch (task.actions[static_cast<std::size_t>(i)]) {
      case rl::ActionKind::sheet: l.sheet = i; break;
      case rl::ActionKind::rudder: l.rudder = i; break;
      case rl::ActionKind::propeller: l.propeller = i; break;
    }
  }
  if (l.rudder < 0) missing += std::string(missing.empty() ? "" : ", ") + "the rudder action";
  if (!missing.empty())
    throw std::invalid_argument("pid: cannot drive task " + task.id + ": it lacks " + missing +
                                " (the PID needs the observations distance, trajectory_angle, surge, aws, awa "
                                "and the rudder action)");
  const BoatParams& bp = rl::task_boat(task)->params;
  l.max_rudder_rad = deg2rad(bp.rudder.max_angle_deg);
  l.max_sheet_rad = deg2rad(bp.boom.max_angle_deg);
  l.max_propeller_level = l.propeller >= 0 ? bp.propeller.max_level : 0;
  l.propeller_truncates = task.propeller_mapping == rl::PropellerMapping::truncate;
  l.max_distance_m = d_max;
  return l;
}

NavInput PidTaskLayout::unscale(const float* obs) const {
  double x[5];
  const int idx[5] = {distance, bearing, surge, aws, awa};
  for (int k = 0; k < 5; ++k) x[k] = lo[k] + 0.5 * (static_cast<double>(obs[idx[k]]) + 1.0) * (hi[k] - lo[k]);
  NavInput in;
  in.distance_m = std::max(0.0, x[kDistance]);
  in.bearing_rad = bearing_yara ? -x[kBearing] : x[kBearing];
  in.surge_mps = x[kSurge];
  in.aws_mps = std::max(0.0, x[kAws]);
  in.awa_rad = awa_yara ? from_yara_awa(x[kAwa]) : x[kAwa];
  return in;
}

void PidTaskLayout::write(const PidCommand& c, float* action) const {
  if (rudder >= 0) action[rudder] = static_cast<float>(std::clamp(c.rudder_rad / max_rudder_rad, -1.0, 1.0));
  if (sheet >= 0)
    action[sheet] = max_sheet_rad > 0.0
                        ? static_cast<float>(std::clamp(2.0 * c.sheet_rad / max_sheet_rad - 1.0, -1.0, 1.0))
                        : -1.0f;
  if (propeller >= 0) {
    double a = 0.0;
    if (max_propeller_level > 0 && c.propeller != 0) {
      // round(a max) = level exactly; trunc needs the half step
      const double level = c.propeller + (propeller_truncates ? std::copysign(0.5, c.propeller) : 0.0);
      a = std::clamp(level / max_propeller_level, -1.0, 1.0);
    }
    action[propeller] = static_cast<float>(a);
  }
}

PidPolicy::PidPolicy(const rl::TaskSpec& task, const PidParams& params, int num_envs)
    : layout_(PidTaskLayout::of(task)),
      pid_(params, layout_.limits(task.control_period_s)),
      memory_(static_cast<std::size_t>(std::max(num_envs, 1))) {}

void PidPolicy::begin_episode(int env_index) {
  if (env_index < 0) throw std::invalid_argument("pid: negative env index");
  if (static_cast<std::size_t>(env_index) >= memory_.size()) memory_.resize(static_cast<std::size_t>(env_index) + 1);
  memory_[static_cast<std::size_t>(env_index)] = PidMemory{};
}

void PidPolicy::act(const float* obs, int n, float* actions) {
  if (n > static_cast<int>(memory_.size())) memory_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const NavInput in = layout_.unscale(obs + static_cast<std::size_t>(i) * layout_.obs_dim);
    const PidCommand c = pid_.step(in, memory_[static_cast<std::size_t>(i)]);
    layout_.write(c, actions + static_cast<std::size_t>(i) * layout_.act_dim);
  }
}

PidLimits boat_pid_limits(const BoatParams& boat, double period_s, bool propeller) {
  PidLimits lim;
  lim.max_rudder_rad = deg2rad(boat.rudder.max_angle_deg);
  lim.max_sheet_rad = deg2rad(boat.boom.max_angle_deg);
  lim.max_propeller_level = propeller ? boat.propeller.max_level : 0;
  lim.period_s = period_s;
  return lim;
}

}  // namespace brisa::agents
