// WaypointEnv: the one waypoint-task implementation behind every task file
// (ARCHITECTURE.md §7, docs/tasks.md), with the Gymnasium API shapes:
// reset(seed, options) -> (obs, info), step(action) -> (obs, reward,
// terminated, truncated, info). Buffers are float32 and owned by the caller,
// so that VectorEnv can step many envs into contiguous memory.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "rl/box.h"
#include "rl/observation.h"
#include "rl/task.h"
#include "sim/model/boat_model.h"
#include "sim/sensors/ray_scanner.h"
#include "sim/simulator.h"
#include "sim/world/collision.h"

namespace brisa::rl {

struct EnvInfo {
  bool is_success = false;        ///< the waypoint was reached on this step
  bool collided = false;          ///< hit an obstacle (tasks with obstacles; world issue)
  bool physics_diverged = false;  ///< the state went non-finite or out of bounds
  double distance_m = 0.0;        ///< to the waypoint, after the step
  bool episode_end = false;       ///< terminated or truncated on this step
  double episode_return = 0.0;    ///< sum of rewards so far (whole episode at its end)
  int episode_length = 0;         ///< steps so far
  // Conditions of the episode, drawn at reset
  double wind_speed_mps = 0.0;
  double wind_from_rad = 0.0;
  double heading0_rad = 0.0;
};

struct StepResult {
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  EnvInfo info;
};

/// Reset conditions that override the task's draws (Gymnasium `options`).
struct ResetOptions {
  std::optional<double> wind_speed_mps, wind_from_rad, heading_rad;
  std::optional<double> waypoint_distance_m, waypoint_bearing_rad;
  std::optional<double> obstacle_ahead_m, obstacle_lateral_m;  ///< place the task's obstacle (then always there; one alone: the other drawn)
  /// The episode's obstacles (world NED frame; the start is the origin)
  /// instead of the task's: any task, the hull contact and the scanner see
  /// them. Builds an ObstacleSet at reset (allocates); ObstacleSet rules.
  std::optional<std::vector<Obstacle>> obstacles;
};

/// "reset options: key = value: rule" for the first bad option, else "".
std::string reset_options_problem(const ResetOptions& o);

/// Runtime weather changes (Python env.set_weather, docs/weather.md): unset
/// fields keep their value; they hold until the next reset.
struct WeatherChange {
  std::optional<double> wind_speed_mps, wind_from_rad;  ///< mean wind
  std::optional<double> current_speed_mps, current_to_rad;
  std::optional<double> gust_intensity, gust_time_constant_s, gust_cell_m, shift_std_rad, shift_time_constant_s;
};

/// Throws std::invalid_argument ("weather: key = value: rule") for the
/// first value outside the files' rules; nothing changes anywhere.
void check_weather_change(const WeatherChange& c);

class WaypointEnv {
 public:
  WaypointEnv(std::shared_ptr<const TaskSpec> task, std::shared_ptr<const BoatModel> model);

  const Box& observation_space() const { return obs_space_; }
  const Box& action_space() const { return act_space_; }
  const TaskSpec& task() const { return *task_; }

  /// Starts an episode. With a seed the env's RNG is reseeded; without one
  /// it continues (the first reset of an unseeded env seeds from entropy).
  void reset(std::optional<std::uint64_t> seed, const ResetOptions& options, float* obs, EnvInfo& info);
  /// One control period. Throws std::invalid_argument for a non-finite
  /// action and std::logic_error when no episode is running.
  void step(const float* action, float* obs, StepResult& out);
  /// step() on several envs of one boat model at once: their physics steps
  /// are batched four boats at a time (Simulator::step_batch), with the same
  /// bits as step() on each. actions[i], obs[i], out[i] belong to envs[i];
  /// every action is checked before any env changes.
  static void step_group(std::span<WaypointEnv* const> envs, const float* const* actions, float* const* obs,
                         StepResult* out);

  /// Changes the weather now (deterministic: it takes effect from the next
  /// physics step). Throws std::invalid_argument on invalid values.
  void set_weather(const WeatherChange& change);
  WeatherNow weather() const { return sim_.weather().now(); }

  /// True between reset() and the step that ends the episode.
  bool running() const { return running_; }
  /// Ends the running episode without a new one (as a refused reset does):
  /// step() then needs a reset. For option errors found before reset().
  void end_episode() { running_ = false; }
  int steps() const { return steps_; }
  double max_distance_m() const { return d_max_; }
  Vec2 waypoint_ne() const { return waypoint_; }
  const Simulator& simulator() const { return sim_; }
  const ObstacleSet& obstacles() const { return obstacles_; }
  /// The latest full ray scan (taken with each observation), or nullptr
  /// when the task observes no scanner sectors.
  const RayScanReading* last_scan() const { return scans_ ? &scanner_.reading() : nullptr; }
  /// Physics steps per env step.
  int substeps() const { return substeps_; }

 private:
  double draw(const Sampler& s);
  void start_weather(std::uint64_t episode_seed);
  void place_obstacle(const ResetOptions& o, double bearing_rad);
  bool collided(const Pose2& before, double t0_s, bool check_before);
  void observe(float* obs);
  void check_step(const float* action) const;  ///< throws as step() does
  void set_command(const float* action);
  void finish_step(bool hit, float* obs, StepResult& out);  ///< reward, termination, info

  std::shared_ptr<const TaskSpec> task_;
  std::shared_ptr<const BoatModel> model_;
  Box obs_space_, act_space_;
  Simulator sim_;
  BoatState rest_state_;  ///< hydrostatic equilibrium at the origin, heading 0
  Rng rng_;
  bool seeded_ = false;
  bool running_ = false;
  int substeps_ = 1;
  int steps_ = 0;
  double episode_return_ = 0.0;
  Vec2 waypoint_ = Vec2::Zero();
  double d_prev_ = 0.0, d_max_ = 0.0;
  NavValues nav_;  ///< of the latest observation
  Actuation command_;
  EnvInfo conditions_;
  ObstacleSet obstacles_;
  CollisionChecker collisions_;
  RayScanner scanner_;
  bool scans_ = false;  ///< the task observes ray-scanner sectors
};

}  // namespace brisa::rl
