// A scenario file (SCENARIO_FORMAT.md, version 1) after parsing: file units
// converted to SI / radians, every default filled in. Parsed and validated
// in scenario_yaml.cc only; the runner (sim/scenario_runner.h) consumes it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/actuators/autopilot.h"
#include "sim/fields/waves.h"
#include "sim/weather/guanabara.h"
#include "sim/weather/weather.h"
#include "sim/world/obstacle.h"
#include "sim/state.h"

namespace brisa {

struct ScenarioWind {
  WindModel model = WindModel::constant;
  double speed_mps = 0.0;      ///< constant, gusty: mean at the reference height
  double from_rad = 0.0;       ///< constant, gusty: compass direction the wind comes FROM
  double reference_height_m = 10.0;  ///< height of speed_mps above the surface
  double shear_exponent = 0.11;      ///< power-law exponent (0 = uniform)
  GustParams gusts;                  ///< gusty, timeseries, guanabara (docs/weather.md)
  std::string file;                  ///< timeseries: the CSV as written in the scenario
  std::string file_path;             ///< timeseries: resolved path
  bool loop = false;                 ///< timeseries: repeat the record
  std::shared_ptr<const WindSeries> series;  ///< timeseries, guanabara: the loaded record
  GuanabaraStation station = GuanabaraStation::sbrj;  ///< guanabara
  double start_hour = 14.0;          ///< guanabara: local solar hour at t = 0
};

struct ScenarioWaves {
  bool enabled = false;  ///< model: none | gerstner
  WaveSpectrumParams spectrum;  ///< seed filled from the scenario seed
  bool from_wind = false;       ///< H_s, T_p, direction from the mean wind (docs/weather.md)
  double fetch_m = 0.0;         ///< from_wind: 0 = fully developed
  double response_time_s = 600.0;  ///< from_wind: lag of the sea behind the wind
};

struct ScenarioCurrent {
  double speed_mps = 0.0;
  double to_rad = 0.0;  ///< compass direction the water goes TO
  double tidal_amplitude_mps = 0.0;  ///< tide along tidal_to_rad (docs/weather.md)
  double tidal_period_s = 44714.16;  ///< M2, 12.4206 h
  double tidal_phase_rad = 0.0;
  double tidal_to_rad = 0.0;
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

/// The strongest mean wind a scenario or wind event may set [m/s] (about 194 kn,
/// beyond any recorded gust), and the longest fetch [km] (a sea is fully developed
/// long before): the sea built from them stays finite.
inline constexpr double kMaxWindSpeed_mps = 100.0;
inline constexpr double kMaxFetch_km = 1e5;

/// Bounds of the other physical inputs, past any sea a boat sails in (the
/// largest significant height recorded is about 20 m, the fastest tidal
/// streams about 8 m/s): beyond them the first step diverged.
inline constexpr double kMaxWaveHeight_m = 30.0;
inline constexpr double kMinPeakPeriod_s = 0.5, kMaxPeakPeriod_s = 30.0;
inline constexpr double kMaxCurrentSpeed_mps = 10.0;
inline constexpr double kMinReferenceHeight_m = 0.1, kMaxReferenceHeight_m = 1000.0;
inline constexpr double kMaxStartSurge_mps = 20.0;
inline constexpr double kMaxStartCoordinate_m = 1e9;

/// The longest duration_s a scenario (or brisa sim --duration) may ask for [s].
inline constexpr double kMaxDuration_s = 1e9;

/// derive_seed() stream of the wave phases: spectrum.seed = derive_seed(seed, kWaveSeedStream).
inline constexpr std::uint64_t kWaveSeedStream = 1;
/// derive_seed() stream of the weather's gusts and shifts.
inline constexpr std::uint64_t kWeatherSeedStream = 13;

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

/// Parses and validates a scenario file (a timeseries wind loads its CSV).
/// Throws InputError listing every problem (file:line, key path, value,
/// rule). controller policy is reported as "not supported yet".
Scenario load_scenario(const std::string& path);

/// Parses a scenario from YAML text (file name used in messages only).
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name);

/// The scenario's weather (wind model, wind-coupled sea, tidal current).
WeatherSpec weather_spec(const Scenario& s);

/// The scenario with every default filled in, as YAML in file units.
std::string resolved_scenario_yaml(const Scenario& s);

}  // namespace brisa
