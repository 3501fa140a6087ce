// PidPolicy: the sailing PID (sailing_pid.h) behind the batched Policy
// interface, for any waypoint task whose observations include distance,
// trajectory_angle (or _yara), surge, aws and awa (or awa_yara) and whose
// actions include the rudder. It unscales the observations with the task's
// ObsTerm ranges (distance: [0, D_max] when the task leaves high out, D_max =
// dmax_factor D_0 + dmax_margin_m) and writes the actions in [-1, 1] in the
// task's order: rudder a = rudder / max rudder, sheet a = 2 sheet / max boom
// - 1, propeller a = level / max level (rl/action.cc inverted). A task
// without a propeller action never gets one; without a sheet action (auto
// sheet) the sail is left to the task.
#pragma once

#include <string>
#include <vector>

#include "agents/pid/sailing_pid.h"
#include "agents/policy.h"
#include "rl/task.h"
#include "sim/model/params.h"

namespace brisa::agents {

/// Where PidPolicy finds its inputs in a task's observation and puts its
/// commands in its action (-1: absent). Throws std::invalid_argument, naming
/// what is missing, for a task the PID cannot drive.
struct PidTaskLayout {
  int distance = -1, bearing = -1, surge = -1, aws = -1, awa = -1;
  bool bearing_yara = false, awa_yara = false;
  double lo[5] = {}, hi[5] = {};  ///< raw range of each input (SI / rad), in the order above
  int obs_dim = 0;
  int sheet = -1, rudder = -1, propeller = -1;
  int act_dim = 0;
  bool propeller_truncates = false;
  double max_rudder_rad = 0.0, max_sheet_rad = 0.0;
  int max_propeller_level = 0;
  double max_distance_m = 0.0;  ///< D_max of the task's episodes [m]

  static PidTaskLayout of(const rl::TaskSpec& task);
  /// The PID's limits for this layout at a control period.
  PidLimits limits(double period_s) const {
    return {max_rudder_rad, max_sheet_rad, max_propeller_level, period_s, max_distance_m};
  }
  /// Raw navigation inputs from one scaled observation.
  NavInput unscale(const float* obs) const;
  /// One scaled action from a command.
  void write(const PidCommand& c, float* action) const;
};

class PidPolicy : public Policy {
 public:
  /// `num_envs`: the envs (memories) it serves; act() with a larger n grows it.
  explicit PidPolicy(const rl::TaskSpec& task, const PidParams& params = {}, int num_envs = 1);

  std::string name() const override { return "pid"; }
  void begin_episode(int env_index) override;
  void act(const float* obs, int n, float* actions) override;

  const SailingPid& controller() const { return pid_; }
  const PidTaskLayout& layout() const { return layout_; }
  const PidMemory& memory(int env_index) const { return memory_.at(static_cast<std::size_t>(env_index)); }

 private:
  PidTaskLayout layout_;
  SailingPid pid_;
  std::vector<PidMemory> memory_;
};

/// The PID's limits on a boat: its rudder and boom limits, its propeller's
/// levels when `propeller` (else none), and the control period.
PidLimits boat_pid_limits(const BoatParams& boat, double period_s, bool propeller);

}  // namespace brisa::agents
