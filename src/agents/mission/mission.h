// The waypoint mission (paper §5.2.3, docs/mission.md): one controller
// sails the scenario's waypoints in order. Every control period (the
// task's, 2 s) it gets the task's observation toward the current waypoint
// and its action is held; a waypoint counts as reached on the physics step
// where the boat comes within the tolerance, and the next one is targeted
// from the next decision. A leg that takes longer than the budget ends the
// mission.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "agents/mission/point_of_sail.h"
#include "agents/policy.h"
#include "core/error.h"
#include "rl/task.h"
#include "sim/io/scenario.h"
#include "sim/model/boat_model.h"

namespace brisa::agents {

/// One row per control period (the state at the decision, the command taken).
struct MissionSample {
  double t_s = 0.0, north_m = 0.0, east_m = 0.0, heading_deg = 0.0, surge_mps = 0.0;
  double rudder_deg = 0.0, boom_deg = 0.0, sheet_deg = 0.0;
  int propeller = 0;
  double twa_deg = 0.0, awa_deg = 0.0, aws_mps = 0.0, distance_m = 0.0;
  int waypoint = 0;  ///< index of the waypoint being sailed to
  PointOfSail point = PointOfSail::in_irons;
};

struct MissionResult {
  int waypoints = 0, waypoints_reached = 0;
  double total_time_s = 0.0;            ///< until the last waypoint, or the end
  std::vector<double> leg_times_s;      ///< of the legs completed
  double distance_m = 0.0;              ///< over ground
  double propeller_energy_j = 0.0;      ///< integral of |thrust x surge| dt
  double propeller_on_s = 0.0;          ///< time with the propeller level != 0
  std::array<double, kPointsOfSail> time_s{};     ///< per point of sail
  std::array<double, kPointsOfSail> mean_surge_mps{};  ///< per point of sail (0 when never)
  bool diverged = false;
  std::string stop_reason;              ///< "completed", "leg budget", "diverged"
  std::vector<MissionSample> samples;
};

struct MissionOptions {
  double leg_budget_s = 600.0;  ///< per waypoint (a training episode: 300 steps x 2 s)
};

/// What keeps the scenario from being sailed with `task`'s controller: no
/// waypoints, or a dt_s the task's control period is not a multiple of
/// (file, key, value, rule; empty when it can run).
std::vector<Diagnostic> mission_problems(const Scenario& s, const rl::TaskSpec& task);

/// Runs `policy` (made for `task`'s observations and actions) through the
/// scenario's waypoints; std::invalid_argument when mission_problems has any.
/// Deterministic: same inputs, same result.
MissionResult run_mission(const Scenario& s, const BoatModel& m, const rl::TaskSpec& task, Policy& policy,
                          const MissionOptions& o = {});

}  // namespace brisa::agents
