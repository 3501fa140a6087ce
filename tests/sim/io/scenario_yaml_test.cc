#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/rng.h"
#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/io_test_util.h"
#include "sim/io/scenario.h"
#include "sim/io/scenario_fixture.h"

namespace brisa {
namespace {

using test::find_key;
using test::kFullScenarioYaml;
using test::line_of;
using test::replaced;

// A data dir with boats/eboat.yaml and boats/tiny.yaml; scenarios "live" in <dir>/scen/.
class ScenarioYaml : public ::testing::Test {
 protected:
  ScenarioYaml() : env_("BRISA_DATA_DIR", dir_.path().string()) {
    dir_.write("boats/eboat.yaml", test::kTinyBoatYaml);
    dir_.write("boats/tiny.yaml", test::kTinyBoatYaml);
    file_ = (dir_.path() / "scen/s.yaml").string();
  }
  Scenario parse(const std::string& text) const { return parse_scenario(text, file_); }
  std::vector<Diagnostic> errors(const std::string& text) const {
    return test::diagnostics_of([&] { parse(text); });
  }
  // The single diagnostic of `text` (fails when there is not exactly one).
  Diagnostic only_error(const std::string& text) const {
    const auto ds = errors(text);
    EXPECT_EQ(ds.size(), 1u) << test::all_messages(ds);
    return ds.empty() ? Diagnostic{} : ds[0];
  }

  test::TempDir dir_;
  test::EnvGuard env_;
  std::string file_;
};

const std::string kMinimal = "version: 1\nduration_s: 10\n";

TEST_F(ScenarioYaml, FullScenarioParsesToSiValues) {
  const Scenario s = parse(kFullScenarioYaml);
  EXPECT_EQ(s.file, file_);
  EXPECT_EQ(s.name, "beam reach, 12 kn");
  EXPECT_EQ(s.boat, "../boats/tiny.yaml");
  EXPECT_EQ(s.boat_file, (dir_.path() / "boats/tiny.yaml").string());
  EXPECT_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.dt_s, 0.005);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.origin_lat_deg, -22.9);
  EXPECT_EQ(s.origin_lon_deg, -43.2);
  EXPECT_EQ(s.start.north_m, 1.0);
  EXPECT_EQ(s.start.east_m, 2.0);
  EXPECT_DOUBLE_EQ(s.start.heading_rad, kPi / 2);
  EXPECT_EQ(s.start.surge_mps, 0.5);
  EXPECT_EQ(s.wind.model, WindModel::constant);
  EXPECT_DOUBLE_EQ(s.wind.speed_mps, 12 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(s.wind.from_rad, 1.5 * kPi);
  EXPECT_EQ(s.wind.reference_height_m, 2.0);
  EXPECT_EQ(s.wind.shear_exponent, 0.2);
  EXPECT_TRUE(s.waves.enabled);
  EXPECT_EQ(s.waves.spectrum.spectrum, WaveSpectrum::pierson_moskowitz);
  EXPECT_EQ(s.waves.spectrum.significant_height_m, 0.3);
  EXPECT_EQ(s.waves.spectrum.peak_period_s, 3.0);
  EXPECT_EQ(s.waves.spectrum.from_deg, 200.0);
  EXPECT_EQ(s.waves.spectrum.components, 16);
  EXPECT_EQ(s.waves.spectrum.spread_deg, 20.0);
  EXPECT_EQ(s.waves.spectrum.gamma, 2.0);
  EXPECT_EQ(s.waves.spectrum.steepness, 0.4);
  EXPECT_EQ(s.waves.spectrum.seed, derive_seed(42, 1));
  EXPECT_EQ(s.current.speed_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.current.to_rad, kPi);
  EXPECT_EQ(s.waypoints.tolerance_m, 4.0);
  EXPECT_EQ(s.waypoints.leg_budget_s, 300.0);
  ASSERT_EQ(s.waypoints.points.size(), 2u);
  EXPECT_EQ(s.waypoints.points[1], std::make_pair(70.71, 170.71));
  EXPECT_EQ(s.controller.type, ControllerType::scripted);
  ASSERT_EQ(s.controller.commands.size(), 3u);
  EXPECT_EQ(s.controller.commands[0].sheet_rad, deg2rad(45.0));
  EXPECT_EQ(s.controller.commands[0].propeller, 0);
  EXPECT_EQ(s.controller.commands[1].t_s, 30.0);
  EXPECT_EQ(s.controller.commands[1].rudder_rad, deg2rad(-20.0));
  EXPECT_FALSE(s.controller.commands[1].sheet_rad);  // keeps the previous value
  EXPECT_FALSE(s.controller.commands[1].propeller);
  EXPECT_EQ(s.controller.commands[2].propeller, 3);
  ASSERT_EQ(s.events.size(), 2u);  // sorted by t_s
  EXPECT_EQ(s.events[0].t_s, 60.0);
  EXPECT_DOUBLE_EQ(*s.events[0].wind_speed_mps, kn2mps(20.0));
  EXPECT_EQ(s.events[0].wind_from_rad, deg2rad(300.0));
  EXPECT_FALSE(s.events[0].current_speed_mps);
  EXPECT_EQ(s.events[1].current_speed_mps, 0.5);
  EXPECT_FALSE(s.events[1].current_to_rad);
  EXPECT_EQ(s.output.log_period_s, 0.5);
  EXPECT_TRUE(s.output.forces);
  EXPECT_TRUE(s.output.scan);
}

TEST_F(ScenarioYaml, MinimalScenarioGetsEveryDefault) {
  const Scenario s = parse(kMinimal);
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.boat, "eboat");
  EXPECT_EQ(s.boat_file, (dir_.path() / "boats/eboat.yaml").string());
  EXPECT_EQ(s.dt_s, 0.01);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.origin_lat_deg, -22.87);
  EXPECT_EQ(s.wind.speed_mps, 0.0);
  EXPECT_EQ(s.wind.reference_height_m, 10.0);
  EXPECT_EQ(s.wind.shear_exponent, 0.11);
  EXPECT_FALSE(s.waves.enabled);
  EXPECT_EQ(s.waves.spectrum.seed, derive_seed(0, 1));
  EXPECT_EQ(s.waypoints.tolerance_m, 5.0);
  EXPECT_TRUE(s.controller.commands.empty());
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(s.output.log_period_s, 0.1);
  EXPECT_FALSE(s.output.forces);
  EXPECT_FALSE(s.output.scan);
}

TEST_F(ScenarioYaml, GerstnerDefaults) {
  const Scenario s = parse(kMinimal + "waves: {model: gerstner, significant_height_m: 0.2, "
                                      "peak_period_s: 2.5, from_deg: 10}\n");
  EXPECT_EQ(s.waves.spectrum.spectrum, WaveSpectrum::jonswap);
  EXPECT_EQ(s.waves.spectrum.components, 8);
  EXPECT_EQ(s.waves.spectrum.spread_deg, 30.0);
  EXPECT_EQ(s.waves.spectrum.gamma, 3.3);
  EXPECT_EQ(s.waves.spectrum.steepness, 0.5);
}

TEST_F(ScenarioYaml, UnknownKeySuggestsTheClosestKey) {
  const std::string text = replaced(kFullScenarioYaml, "duration_s: 120", "duraton_s: 120");
  const Diagnostic d = only_error(text);  // and no "missing duration_s"
  EXPECT_EQ(d.file, file_);
  EXPECT_EQ(d.line, line_of(text, "duraton_s"));
  EXPECT_EQ(d.key, "duraton_s");
  EXPECT_EQ(d.rule, "unknown key; did you mean 'duration_s'?");

  const Diagnostic n = only_error(replaced(kFullScenarioYaml, "  to_deg: 180", "  to_dge: 180"));
  EXPECT_EQ(n.key, "current.to_dge");
  EXPECT_EQ(n.rule, "unknown key; did you mean 'to_deg'?");
}

TEST_F(ScenarioYaml, WrongTypes) {
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"duration_s: 120", "duration_s: long", "duration_s", "must be a number"},
      {"duration_s: 120", "duration_s: \"120\"", "duration_s", "must be a number"},
      {"duration_s: 120", "duration_s: !!str 120", "duration_s", "must be a number"},  // a tagged string
      {"forces: true", "forces: !!str true", "output.forces", "must be true or false"},
      {"seed: 42", "seed: -1", "seed", "must be a non-negative integer (at most 18446744073709551615)"},
      {"seed: 42", "seed: 4.2", "seed", "must be a non-negative integer (at most 18446744073709551615)"},
      {"forces: true", "forces: 1", "output.forces", "must be true or false"},
      {"scan: true", "scan: all", "output.scan", "must be true or false"},
      {"  points: [[0, 100], [70.71, 170.71]]", "  points: [[0, 100], [70.71]]", "waypoints.points[1]",
       "must be a list of 2 numbers"},
      {"  points: [[0, 100], [70.71, 170.71]]", "  points: 3", "waypoints.points",
       "must be a list of [north_m, east_m] pairs"},
      {"origin: {lat_deg: -22.9, lon_deg: -43.2}", "origin: here", "origin", "must be a map of keys"},
      {"  model: constant", "  model: breeze", "wind.model",
       "must be one of constant, gusty, timeseries, guanabara"},
      {"  spectrum: pierson_moskowitz", "  spectrum: bretschneider", "waves.spectrum",
       "must be one of jonswap, pierson_moskowitz"},
      {"  type: scripted", "  type: [scripted]", "controller.type", "must be a string"},
  };
  for (const auto& c : cases) {
    const std::string text = replaced(kFullScenarioYaml, c.from, c.to);
    const auto ds = errors(text);
    const auto d = find_key(ds, c.key);
    ASSERT_TRUE(d) << c.to << "\n" << test::all_messages(ds);
    EXPECT_EQ(d->rule, c.rule) << c.to;
    EXPECT_EQ(d->line, line_of(text, c.to)) << c.to;
  }
}

TEST_F(ScenarioYaml, RuleViolations) {
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"duration_s: 120", "duration_s: -5", "duration_s", "must be > 0"},
      {"dt_s: 0.005", "dt_s: 0.2", "dt_s", "must be in [1e-04, 0.1]"},
      {"dt_s: 0.005", "dt_s: 0", "dt_s", "must be in [1e-04, 0.1]"},
      {"dt_s: 0.005", "dt_s: 1e-300", "dt_s", "must be in [1e-04, 0.1]"},  // would never end
      {"version: 1", "version: 2", "version", "must be 1 (the only format version)"},
      {"lat_deg: -22.9", "lat_deg: -95", "origin.lat_deg", "must be in [-90, 90]"},
      {"  shear_exponent: 0.2", "  shear_exponent: 0.7", "wind.shear_exponent", "must be in [0, 0.5]"},
      {"  reference_height_m: 2", "  reference_height_m: 0", "wind.reference_height_m", "must be in [0.1, 1000]"},
      {"  reference_height_m: 2", "  reference_height_m: 1e-300", "wind.reference_height_m", "must be in [0.1, 1000]"},
      {"  speed_kn: 12", "  speed_kn: -3", "wind.speed_kn", "must be >= 0"},
      {"  components: 16", "  components: 65", "waves.components", "must be in [1, 64]"},
      {"  spread_deg: 20", "  spread_deg: 91", "waves.spread_deg", "must be in [0, 90]"},
      {"  peak_period_s: 3.0", "  peak_period_s: 0", "waves.peak_period_s", "must be in [0.5, 30]"},
      {"  peak_period_s: 3.0", "  peak_period_s: 1e-300", "waves.peak_period_s", "must be in [0.5, 30]"},
      {"  significant_height_m: 0.3", "  significant_height_m: -0.1", "waves.significant_height_m",
       "must be in [0, 30]"},
      {"  significant_height_m: 0.3", "  significant_height_m: 1e300", "waves.significant_height_m",
       "must be in [0, 30]"},
      {"  steepness: 0.4", "  steepness: 1.5", "waves.steepness", "must be in [0, 1]"},
      {"  speed_mps: 0.2", "  speed_mps: -0.2", "current.speed_mps", "must be in [0, 10]"},
      {"  speed_mps: 0.2", "  speed_mps: 1e300", "current.speed_mps", "must be in [0, 10]"},
      {"current: {speed_mps: 0.5}", "current: {speed_mps: 11}", "events[0].current.speed_mps", "must be in [0, 10]"},
      {"  surge_mps: 0.5", "  surge_mps: 1e10", "start.surge_mps", "must be in [-20, 20]"},
      {"  north_m: 1", "  north_m: 1e300", "start.north_m", "must be in [-1e+09, 1e+09]"},
      {"  tolerance_m: 4", "  tolerance_m: 0", "waypoints.tolerance_m", "must be > 0"},
      {"  leg_budget_s: 300", "  leg_budget_s: -1", "waypoints.leg_budget_s", "must be >= 0"},
      {"rudder_deg: -20", "rudder_deg: -70", "controller.commands[1].rudder_deg", "must be in [-60, 60]"},
      {"sheet_deg: 45", "sheet_deg: 95", "controller.commands[0].sheet_deg", "must be in [0, 90]"},
      {"propeller: 3", "propeller: 6", "controller.commands[2].propeller", "must be in [-5, 5]"},
      {"propeller: 3", "propeller: 1.5", "controller.commands[2].propeller", "must be an integer"},
      {"{t_s: 30, propeller: 3}", "{t_s: 20, propeller: 3}", "controller.commands[2].t_s",
       "must be >= the t_s of the command before (30)"},
      {"{t_s: 90,", "{t_s: -1,", "events[0].t_s", "must be >= 0"},
      {"log_period_s: 0.5", "log_period_s: 0", "output.log_period_s", "must be > 0"},
      {"heading_deg: 90", "heading_deg: .inf", "start.heading_deg", "must be a finite number"},
      {"boat: ../boats/tiny.yaml", "boat: \"\"", "boat", "must not be empty"},
  };
  for (const auto& c : cases) {
    const std::string text = replaced(kFullScenarioYaml, c.from, c.to);
    const auto ds = errors(text);
    const auto d = find_key(ds, c.key);
    ASSERT_TRUE(d) << c.to << "\n" << test::all_messages(ds);
    EXPECT_EQ(ds.size(), 1u) << test::all_messages(ds);
    EXPECT_EQ(d->rule, c.rule) << c.to;
    EXPECT_EQ(d->line, line_of(text, c.to)) << c.to;
  }
}

TEST_F(ScenarioYaml, NegativeDurationMessage) {
  const Diagnostic d = only_error("version: 1\nduration_s: -5\n");
  EXPECT_EQ(d.to_string(), file_ + ":2: duration_s = -5: must be > 0");
}

TEST_F(ScenarioYaml, WindSpeedTakesExactlyOneUnit) {
  const std::string both = replaced(kFullScenarioYaml, "  speed_kn: 12\n", "  speed_kn: 12\n  speed_mps: 6\n");
  const Diagnostic d = only_error(both);
  EXPECT_EQ(d.key, "wind");
  EXPECT_EQ(d.line, line_of(both, "speed_mps: 6"));
  EXPECT_EQ(d.rule, "give exactly one of speed_mps, speed_kn");

  const std::string none = replaced(kFullScenarioYaml, "  speed_kn: 12\n", "");
  const Diagnostic n = only_error(none);
  EXPECT_EQ(n.key, "wind");
  EXPECT_EQ(n.line, line_of(none, "wind:"));
  EXPECT_EQ(n.rule, "give exactly one of speed_mps, speed_kn");

  const Scenario mps = parse(replaced(kFullScenarioYaml, "speed_kn: 12", "speed_mps: 6.5"));
  EXPECT_EQ(mps.wind.speed_mps, 6.5);
}

TEST_F(ScenarioYaml, EventWindTakesAtMostOneUnit) {
  const std::string text = replaced(kFullScenarioYaml, "wind: {speed_kn: 20, from_deg: 300}",
                                    "wind: {speed_kn: 20, speed_mps: 10}");
  const Diagnostic d = only_error(text);
  EXPECT_EQ(d.key, "events[1].wind");
  EXPECT_EQ(d.rule, "give only one of speed_mps, speed_kn");
  const Scenario s = parse(replaced(kFullScenarioYaml, "speed_kn: 20, from_deg: 300", "from_deg: 300"));
  EXPECT_FALSE(s.events[0].wind_speed_mps);
  EXPECT_EQ(s.events[0].wind_from_rad, deg2rad(300.0));
}

TEST_F(ScenarioYaml, EventsAcceptOnlyWindAndCurrent) {
  const std::string text = replaced(kFullScenarioYaml, "{t_s: 90, current:", "{t_s: 90, waves: {}, current:");
  const Diagnostic d = only_error(text);
  EXPECT_EQ(d.key, "events[0].waves");
  EXPECT_EQ(d.rule, "unknown key");
  EXPECT_EQ(only_error(kMinimal + "events:\n  - {t_s: 5}\n").rule, "an event needs wind and/or current");
}

TEST_F(ScenarioYaml, MissingRequiredKeys) {
  const auto ds = errors("name: x\n");
  ASSERT_EQ(ds.size(), 2u) << test::all_messages(ds);
  EXPECT_TRUE(find_key(ds, "version"));
  EXPECT_EQ(find_key(ds, "duration_s")->rule, "missing required key");
  const Diagnostic t = only_error(kMinimal + "controller:\n  commands:\n    - {rudder_deg: 5}\n");
  EXPECT_EQ(t.key, "controller.commands[0].t_s");
  EXPECT_EQ(t.line, 5);
}

TEST_F(ScenarioYaml, HeadingCommandsAndAutopilotGains) {
  const Scenario s = parse(kMinimal +
                           "controller:\n  commands:\n    - {t_s: 0, heading_deg: 270}\n"
                           "  autopilot: {heading_gain: 2, rate_gain_s: 0.5}\n");
  ASSERT_EQ(s.controller.commands.size(), 1u);
  EXPECT_NEAR(*s.controller.commands[0].heading_rad, deg2rad(-90.0), 1e-12);  // wrapped to (-pi, pi]
  EXPECT_FALSE(s.controller.commands[0].rudder_rad.has_value());
  EXPECT_EQ(s.controller.autopilot.heading_gain, 2.0);
  EXPECT_EQ(s.controller.autopilot.rate_gain_s, 0.5);
  const Diagnostic both =
      only_error(kMinimal + "controller:\n  commands:\n    - {t_s: 0, rudder_deg: 5, heading_deg: 10}\n");
  EXPECT_EQ(both.key, "controller.commands[0].heading_deg");
  EXPECT_NE(both.rule.find("not both"), std::string::npos);
}

TEST_F(ScenarioYaml, ObstaclesOfEveryKind) {
  const Scenario s = parse(kMinimal +
                           "obstacles:\n"
                           "  - {type: buoy, north_m: 30, east_m: 10, radius_m: 1.0, name: red_1}\n"
                           "  - {type: box, north_m: 60, east_m: 0, length_m: 3, width_m: 1, heading_deg: 90}\n"
                           "  - {type: island, polygon: [[200, -20], [260, -10], [250, 40], [190, 30]]}\n"
                           "  - {type: buoy, north_m: 0, east_m: 50, motion: {velocity_ne_mps: [1, 0]}}\n"
                           "  - {type: box, north_m: 0, east_m: 0, motion: {path_ne_m: [[0, 0], [50, 0]], speed_mps: 2, loop: true}}\n");
  ASSERT_EQ(s.obstacles.size(), 5u);
  EXPECT_EQ(std::get<Circle>(s.obstacles[0].shape).radius_m, 1.0);
  EXPECT_EQ(s.obstacles[0].name, "red_1");
  EXPECT_EQ(std::get<Box>(s.obstacles[1].shape).half_length_m, 1.5);
  EXPECT_NEAR(s.obstacles[1].pose.heading_rad, kPi / 2, 1e-12);
  EXPECT_EQ(std::get<Polygon>(s.obstacles[2].shape).vertices.size(), 4u);
  EXPECT_EQ(std::get<ConstantVelocity>(s.obstacles[3].motion).velocity_mps, Vec2(1.0, 0.0));
  EXPECT_TRUE(std::get<WaypointPath>(s.obstacles[4].motion).loop);
}

TEST_F(ScenarioYaml, BadObstaclesNameTheItem) {
  const auto ds = errors(kMinimal +
                         "obstacles:\n"
                         "  - {type: rock, north_m: 1, east_m: 1}\n"
                         "  - {type: buoy, north_m: 1, radius_m: -2}\n"
                         "  - {type: island, polygon: [[0, 0], [1, 1]]}\n");
  ASSERT_EQ(ds.size(), 4u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].key, "obstacles[0].type");
  EXPECT_TRUE(find_key(ds, "obstacles[1].east_m"));
  EXPECT_EQ(find_key(ds, "obstacles[1].radius_m")->rule, "must be > 0");
  EXPECT_EQ(find_key(ds, "obstacles[2].polygon")->line, 6);
}

// An island's polygon is in world coordinates: a motion would have moved it
// about the origin, so it is an input error.
TEST_F(ScenarioYaml, AnIslandDoesNotMove) {
  const auto d = only_error(kMinimal +
                            "obstacles:\n"
                            "  - {type: island, polygon: [[20, -2], [24, -2], [24, 2], [20, 2]], "
                            "motion: {path_ne_m: [[0, 0], [0, 1]], speed_mps: 1}}\n");
  EXPECT_EQ(d.key, "obstacles[0].motion");
  EXPECT_NE(d.rule.find("island does not move"), std::string::npos) << d.rule;
}

// A shape or path problem of an obstacle is reported with the file's other
// problems (an earlier problem anywhere in the file used to hide it).
TEST_F(ScenarioYaml, ObstacleShapeProblemsAreReportedWithTheOthers) {
  const auto ds = errors(replaced(kMinimal, "duration_s: 10", "duration_s: -5") +
                         "obstacles:\n"
                         "  - {type: island, polygon: [[0, 0], [10, 10], [10, 0], [0, 10]]}\n"
                         "  - {type: buoy, north_m: 50, east_m: 0, motion: {path_ne_m: [[0, 0], [0, 0]], speed_mps: 1}}\n");
  ASSERT_EQ(ds.size(), 3u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].key, "duration_s");
  EXPECT_EQ(ds[1].key, "obstacles[0]");
  EXPECT_EQ(ds[2].key, "obstacles[1]");
}

// An event's wind or current map names at least one value (an empty one was
// accepted, and its resolved file was not).
TEST_F(ScenarioYaml, AnEventsWindOrCurrentIsNotEmpty) {
  EXPECT_EQ(only_error(kMinimal + "events:\n  - {t_s: 1, wind: {}}\n").key, "events[0].wind");
  EXPECT_EQ(only_error(kMinimal + "events:\n  - {t_s: 1, current: {}}\n").key, "events[0].current");
  EXPECT_TRUE(errors(kMinimal + "events:\n  - {t_s: 1, wind: {from_deg: 90}, current: {to_deg: 0}}\n").empty());
}

TEST_F(ScenarioYaml, DurationIsAtMostABillionSeconds) {
  EXPECT_EQ(only_error(replaced(kMinimal, "duration_s: 10", "duration_s: 1e300")).rule,
            "must be <= 1e9 (about 32 years)");
  EXPECT_EQ(parse(replaced(kMinimal, "duration_s: 10", "duration_s: 1e9")).duration_s, 1e9);
}

TEST_F(ScenarioYaml, MalformedYamlReportsTheParserLine) {
  const std::string text = "version: 1\nduration_s: 10\nwind: {speed_kn: 12, from_deg: 270\nseed: 1\n";
  const auto ds = errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].file, file_);
  EXPECT_GE(ds[0].line, 3);
  EXPECT_EQ(ds[0].rule.rfind("invalid YAML: ", 0), 0u) << ds[0].rule;
}

TEST_F(ScenarioYaml, ASecondYamlDocumentIsAnError) {
  // it used to be skipped unread, with its typos and its invalid YAML
  const Diagnostic d = only_error(kMinimal + "---\nduration_s: -5\ntypo_key: 3\n");
  EXPECT_EQ(d.line, line_of(kMinimal + "---\n", "---") + 1);
  EXPECT_EQ(d.rule.rfind("a second YAML document", 0), 0u) << d.rule;
  EXPECT_EQ(only_error(kMinimal + "...\nwhatever: [\n").rule.rfind("invalid YAML: ", 0), 0u);
  EXPECT_EQ(parse("---\n" + kMinimal + "...\n").duration_s, 10.0);  // one document, marked
  EXPECT_EQ(parse(kMinimal + "---\n# nothing more\n").duration_s, 10.0);  // an empty second one
}

TEST_F(ScenarioYaml, MissingBoatFileIsAttributedToTheBoatKey) {
  const std::string text = replaced(kFullScenarioYaml, "boat: ../boats/tiny.yaml", "boat: ../boats/nothere.yaml");
  const Diagnostic d = only_error(text);
  EXPECT_EQ(d.file, file_);
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.key, "boat");
  EXPECT_EQ(d.value, "../boats/nothere.yaml");
  EXPECT_EQ(d.rule, "file not found: " + (dir_.path() / "boats/nothere.yaml").string());

  EXPECT_EQ(only_error(kMinimal + "boat: [eboat]\n").rule, "must be a string");  // no "file not found"
  const Diagnostic n = only_error(kMinimal + "boat: catamaran\n");
  EXPECT_EQ(n.rule, "file not found: " + (dir_.path() / "boats/catamaran.yaml").string());
}

TEST_F(ScenarioYaml, PolicyControllerIsNotSupportedYet) {
  const Diagnostic d = only_error(kMinimal + "controller: {type: policy, path: p.pt, task: Eboat63-v0}\n");
  EXPECT_EQ(d.key, "controller.type");
  EXPECT_EQ(d.rule, "controller 'policy' is not supported yet (agents issue)");
  EXPECT_EQ(d.line, 3);
}

TEST_F(ScenarioYaml, GustyWindKeys) {
  const Scenario s = parse(kMinimal +
                           "wind: {model: gusty, speed_kn: 12, from_deg: 90, gust_intensity: 0.2,"
                           " gust_time_constant_s: 6, gust_cell_m: 150, shift_std_deg: 12, shift_time_constant_s: 300}\n");
  EXPECT_EQ(s.wind.model, WindModel::gusty);
  EXPECT_DOUBLE_EQ(s.wind.speed_mps, kn2mps(12.0));
  EXPECT_EQ(s.wind.gusts.gust_intensity, 0.2);
  EXPECT_EQ(s.wind.gusts.gust_time_constant_s, 6.0);
  EXPECT_EQ(s.wind.gusts.gust_cell_m, 150.0);
  EXPECT_DOUBLE_EQ(s.wind.gusts.shift_std_rad, deg2rad(12.0));
  EXPECT_EQ(s.wind.gusts.shift_time_constant_s, 300.0);
  const Scenario d = parse(kMinimal + "wind: {model: gusty, speed_kn: 12, from_deg: 90}\n");
  EXPECT_EQ(d.wind.gusts.gust_intensity, 0.15);  // SCENARIO_FORMAT.md defaults
  EXPECT_EQ(d.wind.gusts.gust_time_constant_s, 8.0);
  EXPECT_DOUBLE_EQ(d.wind.gusts.shift_std_rad, deg2rad(10.0));
  EXPECT_EQ(d.wind.gusts.shift_time_constant_s, 120.0);
  const Diagnostic bad = only_error(kMinimal + "wind: {model: gusty, speed_kn: 12, from_deg: 90, gust_intensity: 2}\n");
  EXPECT_EQ(bad.key, "wind.gust_intensity");
  const Diagnostic stray = only_error(kMinimal + "wind: {model: constant, speed_kn: 12, from_deg: 90, shift_std_deg: 5}\n");
  EXPECT_EQ(stray.key, "wind.shift_std_deg");
}

TEST_F(ScenarioYaml, TimeseriesWindLoadsItsRecordRelativeToTheScenario) {
  dir_.write("scen/w.csv", "time_s,from_deg,speed_kn\n0,180,10\n60,200,12\n");
  const Scenario s = parse(kMinimal + "wind: {model: timeseries, file: w.csv, loop: true}\n");
  EXPECT_EQ(s.wind.model, WindModel::timeseries);
  ASSERT_TRUE(s.wind.series);
  EXPECT_EQ(s.wind.series->records.size(), 2u);
  EXPECT_TRUE(s.wind.loop);
  EXPECT_EQ(s.wind.gusts.gust_intensity, 0.0);  // a pure replay unless gusts are asked for
  const auto missing = errors(kMinimal + "wind: {model: timeseries, file: nope.csv}\n");
  ASSERT_FALSE(missing.empty());
  EXPECT_EQ(missing[0].key, "wind.file");
  dir_.write("scen/bad.csv", "time_s,from_deg,speed_kn\n0,180,x\n");
  const Diagnostic bad = only_error(kMinimal + "wind: {model: timeseries, file: bad.csv}\n");
  EXPECT_NE(bad.rule.find("bad.csv:2"), std::string::npos) << bad.rule;  // the record's own file:line
  const Diagnostic speed = only_error(kMinimal + "wind: {model: timeseries, file: w.csv, speed_kn: 3}\n");
  EXPECT_EQ(speed.key, "wind.speed_kn");
  const Diagnostic event = only_error(kMinimal + "wind: {model: timeseries, file: w.csv}\n"
                                                 "events: [{t_s: 5, wind: {speed_kn: 3}}]\n");
  EXPECT_EQ(event.key, "events");
  // not beside the scenario: relative to the repository, the data directory's parent,
  // also when BRISA_DATA_DIR ends in a slash
  const std::string data_name = dir_.path().filename().string();
  dir_.write("wind/r.csv", "time_s,from_deg,speed_kn\n0,90,8\n60,95,9\n");
  const std::string repo_relative = kMinimal + "wind: {model: timeseries, file: " + data_name + "/wind/r.csv}\n";
  EXPECT_EQ(parse(repo_relative).wind.series->records.size(), 2u);
  test::EnvGuard slash("BRISA_DATA_DIR", dir_.path().string() + "/");
  EXPECT_EQ(brisa_data_dir(), dir_.path().string());
  EXPECT_EQ(parse(repo_relative).wind.series->records.size(), 2u);
}

TEST_F(ScenarioYaml, GuanabaraPresetKeys) {
  const Scenario s = parse(kMinimal + "wind: {model: guanabara, station: sbgl, start_hour: 9}\n");
  EXPECT_EQ(s.wind.model, WindModel::guanabara);
  EXPECT_EQ(s.wind.station, GuanabaraStation::sbgl);
  EXPECT_EQ(s.wind.start_hour, 9.0);
  ASSERT_TRUE(s.wind.series);
  EXPECT_EQ(s.wind.gusts.gust_intensity, guanabara_gusts(GuanabaraStation::sbgl).gust_intensity);
  EXPECT_EQ(only_error(kMinimal + "wind: {model: guanabara, station: sbxx}\n").key, "wind.station");
  EXPECT_EQ(only_error(kMinimal + "wind: {model: guanabara, start_hour: 25}\n").key, "wind.start_hour");
}

TEST_F(ScenarioYaml, WavesFromWindAndTidalCurrent) {
  const Scenario s = parse(kMinimal +
                           "waves: {model: gerstner, from_wind: true, fetch_km: 12, response_time_s: 300, components: 16}\n"
                           "current: {speed_mps: 0.1, to_deg: 90, tidal: {amplitude_mps: 0.4, period_h: 12, phase_deg: 30, to_deg: 45}}\n");
  EXPECT_TRUE(s.waves.from_wind);
  EXPECT_EQ(s.waves.fetch_m, 12000.0);
  EXPECT_EQ(s.waves.response_time_s, 300.0);
  EXPECT_EQ(s.waves.spectrum.components, 16);
  EXPECT_EQ(s.current.tidal_amplitude_mps, 0.4);
  EXPECT_EQ(s.current.tidal_period_s, 43200.0);
  EXPECT_DOUBLE_EQ(s.current.tidal_phase_rad, deg2rad(30.0));
  EXPECT_DOUBLE_EQ(s.current.tidal_to_rad, deg2rad(45.0));
  EXPECT_EQ(only_error(kMinimal + "waves: {model: gerstner, from_wind: true, significant_height_m: 1}\n").key,
            "waves.significant_height_m");
  EXPECT_EQ(only_error(kMinimal + "waves: {model: gerstner, significant_height_m: 1, peak_period_s: 3,"
                                  " from_deg: 0, fetch_km: 5}\n").key,
            "waves.fetch_km");
  EXPECT_EQ(only_error(kMinimal + "current: {tidal: {period_h: 12}}\n").key, "current.tidal.amplitude_mps");
}

TEST_F(ScenarioYaml, PidControllerSteersAtTheWaypoints) {
  const Scenario d = parse(kMinimal + "waypoints: {points: [[10, 0]]}\ncontroller: {type: pid}\n");
  EXPECT_EQ(d.controller.type, ControllerType::pid);
  EXPECT_EQ(d.controller.period_s, 2.0);
  EXPECT_FALSE(d.controller.propeller);
  const Scenario s =
      parse(kMinimal + "waypoints: {points: [[10, 0]]}\ncontroller: {type: pid, period_s: 1, propeller: true}\n");
  EXPECT_EQ(s.controller.period_s, 1.0);
  EXPECT_TRUE(s.controller.propeller);

  const struct {
    std::string extra, key, rule;
  } cases[] = {
      {"controller: {type: pid}", "controller", "controller pid needs waypoints (waypoints.points)"},
      {"waypoints: {points: [[1, 0]]}\ncontroller: {type: pid, commands: []}", "controller.commands",
       "used only with controller.type: scripted"},
      {"waypoints: {points: [[1, 0]]}\ncontroller: {type: pid, period_s: 0}", "controller.period_s", "must be > 0"},
      {"waypoints: {points: [[1, 0]]}\ncontroller: {type: pid, period_s: 90}", "controller.period_s",
       "must be in (0, 60]"},
      {"controller: {type: scripted, propeller: true}", "controller.propeller", "used only with controller.type: pid"},
  };
  for (const auto& c : cases) {
    const Diagnostic e = only_error(kMinimal + c.extra + "\n");
    EXPECT_EQ(e.key, c.key) << c.extra;
    EXPECT_EQ(e.rule, c.rule) << c.extra;
  }
}

TEST_F(ScenarioYaml, WaveKeysNeedTheGerstnerModel) {
  const Diagnostic d = only_error(kMinimal + "waves:\n  significant_height_m: 0.3\n");
  EXPECT_EQ(d.key, "waves.significant_height_m");
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.rule, "used only with waves.model: gerstner");
}

TEST_F(ScenarioYaml, SeveralProblemsAreReportedTogetherInLineOrder) {
  std::string text = replaced(kFullScenarioYaml, "duration_s: 120", "duration_s: -1");
  text = replaced(text, "  speed_kn: 12\n", "  speed_kn: 12\n  speed_mps: 6\n");
  text = replaced(text, "  spread_deg: 20", "  sprad_deg: 20");
  text = replaced(text, "sheet_deg: 45", "sheet_deg: 145");
  text = replaced(text, "  forces: true", "  forces: yes please");
  try {
    parse(text);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const auto& ds = e.diagnostics();
    ASSERT_EQ(ds.size(), 5u) << e.what();
    EXPECT_EQ(ds[0].key, "duration_s");
    EXPECT_EQ(ds[1].key, "wind");
    EXPECT_EQ(ds[2].key, "waves.sprad_deg");
    EXPECT_EQ(ds[2].rule, "unknown key; did you mean 'spread_deg'?");
    EXPECT_EQ(ds[3].key, "controller.commands[0].sheet_deg");
    EXPECT_EQ(ds[4].key, "output.forces");
    for (std::size_t i = 1; i < ds.size(); ++i) EXPECT_LT(ds[i - 1].line, ds[i].line);
  }
}

TEST_F(ScenarioYaml, LoadResolvesTheBoatRelativeToTheScenarioFile) {
  const std::string path = dir_.write("scen/s.yaml", kFullScenarioYaml);
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.boat_file, (dir_.path() / "boats/tiny.yaml").string());
  const auto ds = test::diagnostics_of([&] { load_scenario((dir_.path() / "nope.yaml").string()); });
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].rule, "file not found");
}

TEST_F(ScenarioYaml, AStartHeadingOfATurnOrMoreIsTakenModulo360) {
  // 1e100 deg passed check and the run went NaN (its sine out of fast_sincos's range)
  const double h = parse(kMinimal + "start: {heading_deg: 1e100}\n").start.heading_rad;
  EXPECT_GE(h, 0.0);
  EXPECT_LT(h, kTwoPi);
  EXPECT_NEAR(parse(kMinimal + "start: {heading_deg: 450}\n").start.heading_rad, kPi / 2, 1e-12);
  EXPECT_EQ(parse(kMinimal + "start: {heading_deg: 270}\n").start.heading_rad, deg2rad(270.0));  // as given
  EXPECT_EQ(parse(kMinimal + "start: {heading_deg: -90}\n").start.heading_rad, deg2rad(-90.0));
}

TEST_F(ScenarioYaml, EmptySectionsAndEmptyObstacleListAreAccepted) {
  const Scenario s = parse(kMinimal + "start:\nwaypoints:\nevents: []\nobstacles: []\n");
  EXPECT_EQ(s.start.heading_rad, 0.0);
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(only_error(kMinimal + "events: {t_s: 1}\n").rule, "must be a list");
}

// The complete example of docs/scenarios.md is a valid scenario.
TEST_F(ScenarioYaml, DocumentedExampleParses) {
  const auto doc = std::filesystem::path(BRISA_DATA_DIR).parent_path() / "docs/scenarios.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto section = text.find("## Complete example");
  ASSERT_NE(section, std::string::npos);
  const auto begin = text.find("```yaml\n", section) + 8;
  const auto end = text.find("```", begin);
  const Scenario s = parse(text.substr(begin, end - begin));
  EXPECT_EQ(s.controller.commands.size(), 3u);
  EXPECT_TRUE(s.waves.enabled);
}

}  // namespace
}  // namespace brisa
