// Runs a scenario (SCENARIO_FORMAT.md): builds the world and the start
// state, applies the scripted commands and weather events on the step grid,
// counts waypoints, and hands every scheduled trajectory row to a sink.
// Time is the integer step counter k (t = k dt): commands, events and log
// rows are scheduled on it, never by accumulating floating-point time.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "sim/io/scenario.h"
#include "sim/sensors/sensor_suite.h"
#include "sim/simulator.h"
#include "sim/trajectory_sample.h"
#include "sim/weather_events.h"
#include "sim/world/collision.h"

namespace brisa {

/// First step k with k dt >= t (t >= 0), with a tolerance of 1e-6 step so
/// that decimal times land where written (t = 0.3 at dt = 0.1 is step 3);
/// kNeverStep for a time beyond it (a command at t_s 1e300 never comes).
inline constexpr std::int64_t kNeverStep = std::int64_t{1} << 62;
std::int64_t step_index(double t_s, double dt_s);

/// Wind (speed at the reference height, shear), current and waves of s;
/// gravity for the wave dispersion comes from the boat.
World make_world(const Scenario& s, double gravity_mps2);

/// s with another seed: also re-derives the wave-phase seed exactly as the
/// scenario parser does (so the resolved file reads back to the same run).
Scenario with_seed(Scenario s, std::uint64_t seed);

/// What summary.json reports about a run.
struct RunStats {
  std::int64_t steps = 0;       ///< physics steps taken
  double simulated_s = 0.0;     ///< steps * dt [s]
  std::int64_t rows = 0;        ///< trajectory rows handed to the sink
  double distance_m = 0.0;      ///< path length over ground (horizontal), summed per step
  double max_abs_roll_rad = 0.0;
  int waypoints_reached = 0;
  bool diverged = false;
  bool collided = false;        ///< the hull touched an obstacle: the run stops there
  double collided_at_s = 0.0;   ///< time of the check that found the contact (a sub-step of a coarse step)
  int collision_obstacle = -1;  ///< index in the scenario's obstacle list
  Vec2 collision_point_ne = Vec2::Zero();
  double diverged_at_s = 0.0;   ///< start time of the step that diverged
  double wall_s = 0.0;          ///< wall-clock time of the loop (incl. the sink)
  TrajectorySample final;       ///< the last state (the last finite one if diverged)
};

/// What a waypoint controller sees once per control period: true
/// (noise-free) navigation values toward the current waypoint, as the RL
/// tasks observe them (docs/tasks.md).
struct ControllerInput {
  double t_s = 0.0;
  int waypoint = 0;          ///< index of the current waypoint (a new one: a new leg)
  double distance_m = 0.0;   ///< horizontal distance to it
  double bearing_rad = 0.0;  ///< its bearing - heading, + = to starboard
  double surge_mps = 0.0;    ///< through the water
  double aws_mps = 0.0;      ///< apparent wind at the wind sensor
  double awa_rad = 0.0;      ///< 0 = head to wind, + = from starboard
  double heading_rad = 0.0;  ///< compass
};

/// A waypoint controller (controller.type: pid): the agents layer provides
/// it (the CLI wires the sailing PID in), so sim does not depend on agents.
using WaypointController = std::function<Actuation(const ControllerInput&)>;

class ScenarioRunner {
 public:
  /// Called for every scheduled row with the sample and the refreshed StepData.
  using RowSink = std::function<void(const TrajectorySample&, const StepData&)>;
  /// Called for every sample of the ray scanner (its rate, 40 Hz for the E-Boat) with the full scan.
  using ScanSink = std::function<void(const RayScanReading&)>;

  /// The model must outlive the runner. Throws std::invalid_argument for a
  /// scenario the runner cannot execute (controller policy, controller pid
  /// without a `controller` to run it, wave parameters make_wave_field
  /// rejects). The controller is called every controller.period_s while a
  /// waypoint is left; after the last one the rudder is centred and the
  /// sheet let go.
  ScenarioRunner(const Scenario& s, const BoatModel& m, WaypointController controller = {});

  /// Runs for the scenario's duration, or until the state diverges. Once.
  /// scans, if given, receives every scanner sample (output.scan).
  const RunStats& run(const RowSink& sink, const ScanSink& scans = {});

  const RunStats& stats() const { return stats_; }
  const Simulator& simulator() const { return sim_; }
  std::int64_t total_steps() const { return n_steps_; }
  const RayScannerConfig& scanner_config() const { return sensors_.scanner().config(); }

 private:
  void apply_due(std::int64_t k);
  void apply_controller(std::int64_t k);
  void update_waypoints();
  void update_sensors(std::int64_t k, const ScanSink& scans);  ///< at step k (time k dt)
  double true_wind_from() const;
  TrajectorySample sample(std::int64_t k);

  const Scenario scenario_;
  Simulator sim_;
  SensorSuite sensors_;
  std::int64_t n_steps_ = 0;
  std::vector<std::int64_t> command_steps_;
  std::size_t next_command_ = 0;
  WeatherEvents events_;
  Actuation command_;
  std::optional<double> heading_ref_rad_;  ///< autopilot engaged (scripted heading_deg)
  WaypointController controller_;          ///< controller.type: pid
  std::int64_t controller_steps_ = 1;      ///< physics steps per control period
  std::size_t next_waypoint_ = 0;
  bool ran_ = false;
  RunStats stats_;
  ObstacleSet obstacles_;
  CollisionChecker collisions_;
  bool check_collisions(const Pose2* before, double t0_s);
};

}  // namespace brisa
