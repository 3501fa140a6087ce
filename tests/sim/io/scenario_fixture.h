// A complete scenario for the sim/io tests, and a field-by-field comparison.
#pragma once

#include <gtest/gtest.h>

#include "sim/io/scenario.h"

namespace brisa::test {

/// Every supported key of SCENARIO_FORMAT.md v1, non-default values; the
/// boat reference is relative to a scenario living in <dir>/scen/.
inline const char* kFullScenarioYaml = R"(version: 1
name: beam reach, 12 kn
boat: ../boats/tiny.yaml
duration_s: 120
dt_s: 0.005
seed: 42
origin: {lat_deg: -22.9, lon_deg: -43.2}
start:
  north_m: 1
  east_m: 2
  heading_deg: 90
  surge_mps: 0.5
wind:
  model: constant
  speed_kn: 12
  from_deg: 270
  reference_height_m: 2
  shear_exponent: 0.2
waves:
  model: gerstner
  significant_height_m: 0.3
  peak_period_s: 3.0
  from_deg: 200
  spectrum: pierson_moskowitz
  components: 16
  spread_deg: 20
  gamma: 2
  steepness: 0.4
current:
  speed_mps: 0.2
  to_deg: 180
obstacles: []
waypoints:
  tolerance_m: 4
  leg_budget_s: 300
  points: [[0, 100], [70.71, 170.71]]
controller:
  type: scripted
  commands:
    - {t_s: 0, rudder_deg: 0, sheet_deg: 45, propeller: 0}
    - {t_s: 30, rudder_deg: -20}
    - {t_s: 30, propeller: 3}
events:
  - {t_s: 90, current: {speed_mps: 0.5}}
  - {t_s: 60, wind: {speed_kn: 20, from_deg: 300}}
output:
  log_period_s: 0.5
  forces: true
  scan: true
)";

/// Every field equal (doubles bit for bit).
inline void expect_same_scenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.file, b.file);
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.boat, b.boat);
  EXPECT_EQ(a.boat_file, b.boat_file);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.origin_lat_deg, b.origin_lat_deg);
  EXPECT_EQ(a.origin_lon_deg, b.origin_lon_deg);
  EXPECT_EQ(a.start.north_m, b.start.north_m);
  EXPECT_EQ(a.start.east_m, b.start.east_m);
  EXPECT_EQ(a.start.heading_rad, b.start.heading_rad);
  EXPECT_EQ(a.start.surge_mps, b.start.surge_mps);
  EXPECT_EQ(a.wind.model, b.wind.model);
  EXPECT_EQ(a.wind.speed_mps, b.wind.speed_mps);
  EXPECT_EQ(a.wind.from_rad, b.wind.from_rad);
  EXPECT_EQ(a.wind.reference_height_m, b.wind.reference_height_m);
  EXPECT_EQ(a.wind.shear_exponent, b.wind.shear_exponent);
  const GustParams &g = a.wind.gusts, &h = b.wind.gusts;
  EXPECT_EQ(g.gust_intensity, h.gust_intensity);
  EXPECT_EQ(g.gust_time_constant_s, h.gust_time_constant_s);
  EXPECT_EQ(g.gust_cell_m, h.gust_cell_m);
  EXPECT_EQ(g.shift_std_rad, h.shift_std_rad);
  EXPECT_EQ(g.shift_time_constant_s, h.shift_time_constant_s);
  EXPECT_EQ(a.wind.file_path, b.wind.file_path);
  EXPECT_EQ(a.wind.loop, b.wind.loop);
  EXPECT_EQ(a.wind.station, b.wind.station);
  EXPECT_EQ(a.wind.start_hour, b.wind.start_hour);
  EXPECT_EQ(a.wind.series != nullptr, b.wind.series != nullptr);
  if (a.wind.series && b.wind.series) {
    EXPECT_EQ(a.wind.series->records.size(), b.wind.series->records.size());
  }
  EXPECT_EQ(a.waves.enabled, b.waves.enabled);
  EXPECT_EQ(a.waves.from_wind, b.waves.from_wind);
  EXPECT_EQ(a.waves.fetch_m, b.waves.fetch_m);
  EXPECT_EQ(a.waves.response_time_s, b.waves.response_time_s);
  const auto &p = a.waves.spectrum, &q = b.waves.spectrum;
  EXPECT_EQ(p.spectrum, q.spectrum);
  EXPECT_EQ(p.significant_height_m, q.significant_height_m);
  EXPECT_EQ(p.peak_period_s, q.peak_period_s);
  EXPECT_EQ(p.from_deg, q.from_deg);
  EXPECT_EQ(p.components, q.components);
  EXPECT_EQ(p.spread_deg, q.spread_deg);
  EXPECT_EQ(p.gamma, q.gamma);
  EXPECT_EQ(p.steepness, q.steepness);
  EXPECT_EQ(p.seed, q.seed);
  EXPECT_EQ(a.current.speed_mps, b.current.speed_mps);
  EXPECT_EQ(a.current.to_rad, b.current.to_rad);
  EXPECT_EQ(a.current.tidal_amplitude_mps, b.current.tidal_amplitude_mps);
  EXPECT_EQ(a.current.tidal_period_s, b.current.tidal_period_s);
  EXPECT_EQ(a.current.tidal_phase_rad, b.current.tidal_phase_rad);
  EXPECT_EQ(a.current.tidal_to_rad, b.current.tidal_to_rad);
  EXPECT_EQ(a.waypoints.tolerance_m, b.waypoints.tolerance_m);
  EXPECT_EQ(a.waypoints.points, b.waypoints.points);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle &x = a.obstacles[i], &y = b.obstacles[i];
    EXPECT_EQ(x.shape.index(), y.shape.index()) << i;
    EXPECT_EQ(x.motion.index(), y.motion.index()) << i;
    EXPECT_EQ(x.name, y.name) << i;
    EXPECT_EQ(x.pose.north_m, y.pose.north_m) << i;
    EXPECT_EQ(x.pose.east_m, y.pose.east_m) << i;
    EXPECT_EQ(x.pose.heading_rad, y.pose.heading_rad) << i;
    if (const auto* c = std::get_if<Circle>(&x.shape)) {
      EXPECT_EQ(c->radius_m, std::get<Circle>(y.shape).radius_m);
    }
    if (const auto* p = std::get_if<Polygon>(&x.shape)) {
      EXPECT_EQ(p->vertices, std::get<Polygon>(y.shape).vertices);
    }
    if (const auto* w = std::get_if<WaypointPath>(&x.motion)) {
      EXPECT_EQ(w->points, std::get<WaypointPath>(y.motion).points);
      EXPECT_EQ(w->speed_mps, std::get<WaypointPath>(y.motion).speed_mps);
    }
  }
  EXPECT_EQ(a.controller.type, b.controller.type);
  EXPECT_EQ(a.controller.period_s, b.controller.period_s);
  EXPECT_EQ(a.controller.propeller, b.controller.propeller);
  ASSERT_EQ(a.controller.commands.size(), b.controller.commands.size());
  for (std::size_t i = 0; i < a.controller.commands.size(); ++i) {
    const auto &x = a.controller.commands[i], &y = b.controller.commands[i];
    EXPECT_EQ(x.t_s, y.t_s) << i;
    EXPECT_EQ(x.rudder_rad, y.rudder_rad) << i;
    EXPECT_EQ(x.heading_rad, y.heading_rad) << i;
    EXPECT_EQ(x.sheet_rad, y.sheet_rad) << i;
    EXPECT_EQ(x.propeller, y.propeller) << i;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    const auto &x = a.events[i], &y = b.events[i];
    EXPECT_EQ(x.t_s, y.t_s) << i;
    EXPECT_EQ(x.wind_speed_mps, y.wind_speed_mps) << i;
    EXPECT_EQ(x.wind_from_rad, y.wind_from_rad) << i;
    EXPECT_EQ(x.current_speed_mps, y.current_speed_mps) << i;
    EXPECT_EQ(x.current_to_rad, y.current_to_rad) << i;
  }
  EXPECT_EQ(a.output.log_period_s, b.output.log_period_s);
  EXPECT_EQ(a.output.forces, b.output.forces);
  EXPECT_EQ(a.output.scan, b.output.scan);
}

}  // namespace brisa::test
