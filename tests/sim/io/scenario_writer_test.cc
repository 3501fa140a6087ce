#include <gtest/gtest.h>

#include <filesystem>

#include "core/units.h"
#include "sim/io/io_test_util.h"
#include "sim/io/scenario.h"
#include "sim/io/scenario_fixture.h"

namespace brisa {
namespace {

using test::kFullScenarioYaml;
using test::replaced;

class ScenarioYamlResolved : public ::testing::Test {
 protected:
  ScenarioYamlResolved() : env_("BRISA_DATA_DIR", dir_.path().string()) {
    dir_.write("boats/eboat.yaml", test::kTinyBoatYaml);
    dir_.write("boats/tiny.yaml", test::kTinyBoatYaml);
    file_ = (dir_.path() / "scen/s.yaml").string();
  }
  // parse -> write -> parse: identical Scenario, and the text is a fixed point.
  void expect_round_trip(const std::string& text) const {
    const Scenario a = parse_scenario(text, file_);
    const std::string resolved = resolved_scenario_yaml(a);
    const Scenario b = parse_scenario(resolved, file_);
    test::expect_same_scenario(a, b);
    EXPECT_EQ(resolved_scenario_yaml(b), resolved);
  }

  test::TempDir dir_;
  test::EnvGuard env_;
  std::string file_;
};

// A boat name is written as given, so the Scenario comes back identical.
std::string with_boat_name(const std::string& text) {
  return replaced(text, "boat: ../boats/tiny.yaml", "boat: tiny");
}

TEST_F(ScenarioYamlResolved, FullScenarioRoundTrips) { expect_round_trip(with_boat_name(kFullScenarioYaml)); }

TEST_F(ScenarioYamlResolved, ObstaclesRoundTrip) {
  expect_round_trip(replaced(with_boat_name(kFullScenarioYaml), "obstacles: []",
                             "obstacles:\n"
                             "  - {type: buoy, north_m: 30, east_m: 10, radius_m: 1.0, name: red_1}\n"
                             "  - {type: box, north_m: 60.5, east_m: -2, length_m: 3, width_m: 1.5, heading_deg: 33}\n"
                             "  - {type: island, polygon: [[200, -20], [260, -10], [250, 40], [190, 30]]}\n"
                             "  - {type: buoy, north_m: 0, east_m: 80, motion: {velocity_ne_mps: [0.5, -0.25]}}\n"
                             "  - {type: box, north_m: 0, east_m: 0, motion: {path_ne_m: [[0, 90], [50, 90]], "
                             "speed_mps: 2, loop: true}}"));
}

TEST_F(ScenarioYamlResolved, PidControllerRoundTrips) {
  const std::string text = "version: 1\nduration_s: 10\nwaypoints: {points: [[10, 0]]}\n"
                           "controller: {type: pid, period_s: 1.5, propeller: true}\n";
  expect_round_trip(text);
  const std::string resolved = resolved_scenario_yaml(parse_scenario(text, file_));
  for (const char* key : {"type: pid", "period_s: 1.5", "propeller: true"})
    EXPECT_NE(resolved.find(key), std::string::npos) << key << "\n" << resolved;
  EXPECT_EQ(resolved.find("commands"), std::string::npos) << resolved;
}

TEST_F(ScenarioYamlResolved, AbsoluteBoatPathRoundTrips) {
  expect_round_trip(replaced(kFullScenarioYaml, "boat: ../boats/tiny.yaml",
                             "boat: " + (dir_.path() / "boats/tiny.yaml").string()));
}

TEST_F(ScenarioYamlResolved, MinimalScenarioRoundTripsWithEveryDefaultWritten) {
  const std::string text = "version: 1\nduration_s: 10\n";
  expect_round_trip(text);
  const std::string resolved = resolved_scenario_yaml(parse_scenario(text, file_));
  for (const char* key : {"dt_s: 0.01", "seed: 0", "boat: \"eboat\"", "lat_deg: -22.87", "model: constant",
                          "reference_height_m: 10", "shear_exponent: 0.11", "model: none", "tolerance_m: 5",
                          "type: scripted", "commands: []", "events: []", "log_period_s: 0.1",
                          "forces: false", "scan: false"})
    EXPECT_NE(resolved.find(key), std::string::npos) << key << "\n" << resolved;
}

TEST_F(ScenarioYamlResolved, AwkwardNumbersRoundTripBitForBit) {
  std::string text = replaced(with_boat_name(kFullScenarioYaml), "heading_deg: 90", "heading_deg: -725.123456789");
  text = replaced(text, "speed_kn: 12", "speed_kn: 13.7");
  text = replaced(text, "from_deg: 270", "from_deg: 359.99999");
  text = replaced(text, "to_deg: 180", "to_deg: 0.1");
  text = replaced(text, "rudder_deg: -20", "rudder_deg: -59.99");
  text = replaced(text, "sheet_deg: 45", "sheet_deg: 1e-7");
  text = replaced(text, "dt_s: 0.005", "dt_s: 0.003");
  text = replaced(text, "seed: 42", "seed: 18446744073709551615");
  text = replaced(text, "name: beam reach, 12 kn", "name: \"null\"");
  expect_round_trip(text);
}

TEST_F(ScenarioYamlResolved, AnglesAreWrittenAsTheDegreesTheUserGave) {
  const std::string resolved = resolved_scenario_yaml(parse_scenario(kFullScenarioYaml, file_));
  EXPECT_NE(resolved.find("from_deg: 270"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("heading_deg: 90"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("{t_s: 30, rudder_deg: -20}"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("# 12 kn"), std::string::npos) << resolved;  // wind written in m/s
}

// A relative path is written absolute: the resolved file works from its own
// directory (DIR/scenario.resolved.yaml) and names the same boat file.
TEST_F(ScenarioYamlResolved, RelativeBoatPathIsWrittenAbsolute) {
  const Scenario s = parse_scenario(kFullScenarioYaml, file_);
  const std::string resolved = resolved_scenario_yaml(s);
  EXPECT_NE(resolved.find("boat: \"" + s.boat_file + "\""), std::string::npos) << resolved;
  // readable from another directory: same boat file
  const Scenario moved = parse_scenario(resolved, (dir_.path() / "out/scenario.resolved.yaml").string());
  EXPECT_EQ(moved.boat_file, s.boat_file);
}

TEST_F(ScenarioYamlResolved, WeatherModelsRoundTrip) {
  for (const std::string& extra :
       {std::string("wind: {model: gusty, speed_kn: 11, from_deg: 33, gust_intensity: 0.2, gust_cell_m: 80}\n"
                    "waves: {model: gerstner, from_wind: true, fetch_km: 7.5}\n"
                    "current: {speed_mps: 0.2, to_deg: 10, tidal: {amplitude_mps: 0.3, period_h: 12.42, phase_deg: 15, to_deg: 200}}\n"),
        std::string("wind: {model: guanabara, station: sbgl, start_hour: 13.5, shift_std_deg: 7}\n"
                    "waves: {model: gerstner, from_wind: true}\n")})
    expect_round_trip("version: 1\nduration_s: 10\n" + extra);
  dir_.write("scen/w.csv", "time_s,from_deg,speed_kn,gust_kn\n0,180,10,\n60,200,12,18\n");
  expect_round_trip("version: 1\nduration_s: 10\nwind: {model: timeseries, file: w.csv, loop: true, gust_intensity: 0.1}\n");
}

TEST_F(ScenarioYamlResolved, GerstnerOffWritesOnlyTheModel) {
  const std::string resolved = resolved_scenario_yaml(parse_scenario("version: 1\nduration_s: 1\n", file_));
  EXPECT_EQ(resolved.find("significant_height_m"), std::string::npos);
}

}  // namespace
}  // namespace brisa
