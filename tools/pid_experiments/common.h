// Shared pieces of brisa_pid_experiments (tools/pid_experiments/main.cc):
// an Eboat62-v0 episode driven by the sailing PID, the course holder, and
// the helpers of the tables.
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "agents/pid/pid_policy.h"
#include "rl/registry.h"

namespace brisa::pid_experiments {

using agents::PidCommand;
using agents::PidMemory;
using agents::PidParams;
using agents::SailingPid;

inline constexpr const char* kTask = "Eboat62-v0";
inline constexpr double kFarM = 10000.0;  // the held course's waypoint distance [m]
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The sailing PID of a task, with the limits PidPolicy gives it.
SailingPid task_pid(const agents::PidTaskLayout& l, const rl::TaskSpec& t, const PidParams& p);
/// The PID told never to beat: it steers straight at its waypoint.
PidParams course_holder();

// One WaypointEnv episode driven by a sailing PID; sheet_rad >= 0 replaces the PID's sheet.
struct Episode {
  std::unique_ptr<rl::WaypointEnv> env = rl::make_env(kTask);
  agents::PidTaskLayout layout = agents::PidTaskLayout::of(env->task());
  std::vector<float> obs = std::vector<float>(static_cast<std::size_t>(layout.obs_dim));
  std::vector<float> act = std::vector<float>(static_cast<std::size_t>(layout.act_dim));
  PidMemory memory;
  rl::StepResult result;

  void reset(const rl::ResetOptions& o) {
    rl::EnvInfo info;
    env->reset(0, o, obs.data(), info);
    memory = PidMemory{};
  }
  /// One control period; false when the episode has ended. sheet_rad >= 0 replaces the PID's
  /// sheet, a finite rudder_rad its rudder.
  bool step(const SailingPid& pid, double sheet_rad = -1.0, double rudder_rad = kNaN) {
    PidCommand c = pid.step(layout.unscale(obs.data()), memory);
    if (sheet_rad >= 0.0) c.sheet_rad = sheet_rad;
    if (std::isfinite(rudder_rad)) c.rudder_rad = rudder_rad;
    layout.write(c, act.data());
    env->step(act.data(), obs.data(), result);
    return !(result.terminated || result.truncated);
  }
  const BoatState& state() const { return env->simulator().state(); }
  /// |AWA| the controller reads now (the wind sensor, via the observation) [rad].
  double awa() const { return std::abs(layout.unscale(obs.data()).awa_rad); }
};

/// from, from + step, ... up to to.
std::vector<double> range(double from, double to, double step);
/// The q-quantile of sorted samples (NaN when empty).
double quantile(const std::vector<double>& sorted, double q);

/// A course held 120 s at a TWA (tables 1 and 5): means of the last 40 s.
struct Held {
  double surge = kNaN, awa_deg = kNaN;
};
/// sheet_deg < 0: the holding PID's own sheet.
Held held_course(Episode& e, const SailingPid& hold, double wind_mps, double twa_deg, double sheet_deg);

// The tables; each prints itself and returns false when its check fails.
bool vmg_sweep(bool quick);                 // 1
bool forced_changes(bool quick);            // 2
bool sea_awa(bool& filter_ok);              // 3
bool rudder_turns();                        // 4
bool sheet_polar(bool quick);               // 5

}  // namespace brisa::pid_experiments
