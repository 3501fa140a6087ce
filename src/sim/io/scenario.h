// A scenario file (SCENARIO_FORMAT.md, version 1) after parsing: file units
// converted to SI / radians, every default filled in. Parsed and validated
// in scenario_yaml.cc only; the runner (sim/scenario_runner.h) consumes it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/actuators/autopilot.h"
#include "sim/fields/waves.h"
#include "sim/world/obstacle.h"
#include "sim/state.h"

namespace brisa {

enum class WindModel { constant, gusty, timeseries, guanabara };

struct ScenarioWind {
  WindModel model = WindModel::constant;
  double speed_mps = 0.0;      ///< at the reference height
  double from_rad = 0.0;       ///< compass direction the wind comes FROM
  double reference_height_m = 10.0;  ///< height of speed_mps above the surface
  double shear_exponent = 0.11;      ///< power-law exponent (0 = uniform)
};

struct ScenarioWaves {
  bool enabled = false;  ///< model: none | gerstner
  WaveSpectrumParams spectrum;  ///< seed filled from the scenario seed
  bool from_wind = false;       ///< later issue: rejected until it lands
};

struct ScenarioCurrent {
  double speed_mps = 0.0;
  double to_rad = 0.0;  ///< compass direction the water goes TO
};

struct WaypointList {
  double tolerance_m = 5.0;
  double leg_budget_s = 0.0;  ///< > 0: time allowed per waypoint (brisa mission); 0 = none
  std::vector<std::pair<double, double>> points;  ///< (north_m, east_m)
};

/// One scripted command change; unset fields keep their previous value.
struct ScriptedCommand {
  double t_s = 0.0;
  std::optional<double> rudder_rad;
  std::optional<double> heading_rad;  ///< autopilot: the rudder holds this compass heading
  std::optional<double> sheet_rad;
  std::optional<int> propeller;
};

enum class ControllerType { scripted, pid, policy };

struct ScenarioController {
  ControllerType type = ControllerType::scripted;
  std::vector<ScriptedCommand> commands;  ///< scripted: sorted by t_s
  AutopilotGains autopilot;               ///< scripted: for commands with heading_rad
  double period_s = 2.0;                  ///< pid: control period (its gains are tuned for 2 s)
  bool propeller = false;                 ///< pid: may motor when in irons or too slow
};

/// Weather change at t_s (only the given fields change).
struct WeatherEvent {
  double t_s = 0.0;
  std::optional<double> wind_speed_mps;
  std::optional<double> wind_from_rad;
  std::optional<double> current_speed_mps;
  std::optional<double> current_to_rad;
};

struct ScenarioOutput {
  double log_period_s = 0.1;
  bool forces = false;
  bool scan = false;  ///< also write every full ray scan (brisa sim: DIR/scan.csv)
};

/// derive_seed() stream of the wave phases: spectrum.seed = derive_seed(seed, kWaveSeedStream).
inline constexpr std::uint64_t kWaveSeedStream = 1;

struct Scenario {
  std::string file;  ///< path of the scenario file
  int version = 1;
  std::string name;
  std::string boat = "eboat";  ///< name in data/boats/ or a path
  std::string boat_file;       ///< resolved path of the boat file
  double duration_s = 60.0;
  double dt_s = 0.01;
  std::uint64_t seed = 0;
  double origin_lat_deg = -22.87, origin_lon_deg = -43.15;
  StartPose start;
  ScenarioWind wind;
  ScenarioWaves waves;
  ScenarioCurrent current;
  WaypointList waypoints;
  std::vector<Obstacle> obstacles;  ///< buoys, boxes, islands; static or moving (docs/world.md)
  ScenarioController controller;
  std::vector<WeatherEvent> events;  ///< sorted by t_s
  ScenarioOutput output;
};

/// Parses and validates a scenario file. Throws InputError listing every
/// problem (file:line, key path, value, rule). Keys of later issues
/// (controller policy, wind models other than constant, waves.from_wind)
/// are reported as "not supported yet".
Scenario load_scenario(const std::string& path);

/// Parses a scenario from YAML text (file name used in messages only).
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name);

/// The scenario with every default filled in, as YAML in file units.
std::string resolved_scenario_yaml(const Scenario& s);

}  // namespace brisa
