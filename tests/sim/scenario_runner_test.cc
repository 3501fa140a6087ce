// ScenarioRunner: command and event timing on the step grid, waypoint
// counting, the log schedule, output conventions and determinism.
#include "sim/scenario_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/scan_csv.h"
#include "sim/io/trajectory_csv.h"

namespace brisa {
namespace {

const BoatModel& eboat() {
  static const BoatModel m = load_boat(resolve_boat_path("eboat", ""));
  return m;
}

Scenario base_scenario(double duration_s = 1.0) {
  Scenario s;
  s.file = "test.yaml";
  s.duration_s = duration_s;
  s.dt_s = 0.01;
  s.output.log_period_s = 0.01;  // every step unless a test says otherwise
  return s;
}

ScriptedCommand command(double t, std::optional<double> rudder_deg, std::optional<double> sheet_deg,
                        std::optional<int> propeller) {
  ScriptedCommand c;
  c.t_s = t;
  if (rudder_deg) c.rudder_rad = deg2rad(*rudder_deg);
  if (sheet_deg) c.sheet_rad = deg2rad(*sheet_deg);
  c.propeller = propeller;
  return c;
}

std::vector<TrajectorySample> run_rows(const Scenario& s, RunStats* stats = nullptr) {
  std::vector<TrajectorySample> rows;
  ScenarioRunner r(s, eboat());
  const RunStats& st = r.run([&](const TrajectorySample& x, const StepData&) { rows.push_back(x); });
  if (stats) *stats = st;
  return rows;
}

std::string run_csv(const Scenario& s) {
  const TrajectoryCsv csv(eboat().n_strips, s.output.forces);
  std::string out = csv.header();
  ScenarioRunner r(s, eboat());
  r.run([&](const TrajectorySample& x, const StepData& d) { csv.append_row(x, d, out); });
  return out;
}

TEST(StepIndex, DecimalTimesLandWhereWritten) {
  EXPECT_EQ(step_index(0.0, 0.01), 0);
  EXPECT_EQ(step_index(0.3, 0.1), 3);  // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_EQ(step_index(30.0, 0.01), 3000);
  EXPECT_EQ(step_index(0.015, 0.01), 2);  // between steps: the next one
  EXPECT_EQ(step_index(120.0, 0.01), 12000);
}

// A time whose step would overflow the counter never comes (it used to wrap
// to a negative step: a command at t_s 1e300 applied at 0, a log period of
// 1e17 s hung the run).
TEST(StepIndex, TimesBeyondTheCounterNeverCome) {
  EXPECT_EQ(step_index(1e300, 0.01), kNeverStep);
  EXPECT_EQ(step_index(1e17, 0.01), kNeverStep);
  EXPECT_EQ(step_index(std::numeric_limits<double>::infinity(), 0.01), kNeverStep);
  EXPECT_EQ(step_index(std::nan(""), 0.01), 0);
  EXPECT_EQ(step_index(1e9, 1e-4), std::int64_t{10000000000000});
}

// The sensors sample on the step grid k dt, not on the state's summed time:
// that drifts by 1e-6 s after about 24 575 s at dt 0.01, and a GPS fix came a
// step late from then on. A 1 Hz sensor has sampled 1 + t times at second t.
TEST(ScenarioRunner, SensorClocksDoNotDriftInLongRuns) {
  ASSERT_EQ(eboat().params.sensors.gps_rate_hz, 1.0);
  ASSERT_EQ(eboat().params.sensors.speed_log_rate_hz, 1.0);
  Scenario s = base_scenario(24600.0);
  s.output.log_period_s = 1.0;
  int late = 0;
  ScenarioRunner r(s, eboat());
  r.run([&](const TrajectorySample& x, const StepData&) {
    const auto want = static_cast<std::uint64_t>(std::llround(x.t_s)) + 1;
    late += x.sensors.gps.count != want || x.sensors.speed_log.count != want;
  });
  EXPECT_EQ(late, 0);
}

TEST(ScenarioRunner, LogScheduleFromTheStepCounter) {
  Scenario s = base_scenario(1.0);
  s.output.log_period_s = 0.1;
  RunStats st;
  const auto rows = run_rows(s, &st);
  ASSERT_EQ(rows.size(), 11u);
  for (std::size_t j = 0; j < rows.size(); ++j)
    EXPECT_EQ(rows[j].t_s, static_cast<double>(10 * j) * 0.01) << j;
  EXPECT_EQ(st.steps, 100);
  EXPECT_EQ(st.rows, 11);
  EXPECT_EQ(st.final.t_s, 1.0);
}

TEST(ScenarioRunner, LogPeriodNotAMultipleOfDt) {
  Scenario s = base_scenario(0.1);
  s.output.log_period_s = 0.015;  // rows at the first step at or after j * 0.015
  const auto rows = run_rows(s);
  const std::vector<int> steps = {0, 2, 3, 5, 6, 8, 9};
  ASSERT_EQ(rows.size(), steps.size());
  for (std::size_t j = 0; j < steps.size(); ++j) EXPECT_EQ(rows[j].t_s, steps[j] * 0.01) << j;

  s.output.log_period_s = 0.004;  // shorter than dt: one row per step, never twice
  EXPECT_EQ(run_rows(s).size(), 11u);
  // far shorter: the same, in the same time (it once took a loop turn per period)
  s.output.log_period_s = 1e-300;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(run_rows(s).size(), 11u);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(ScenarioRunner, ScriptedCommandsArePiecewiseConstant) {
  Scenario s = base_scenario(1.0);
  s.controller.commands = {command(0.0, std::nullopt, 45.0, std::nullopt),
                           command(0.5, 10.0, std::nullopt, std::nullopt),
                           command(0.5, std::nullopt, std::nullopt, 2),
                           command(0.8, -5.0, std::nullopt, std::nullopt)};
  const auto rows = run_rows(s);
  ASSERT_EQ(rows.size(), 101u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    const double rudder = k < 50 ? 0.0 : (k < 80 ? 10.0 : -5.0);
    EXPECT_NEAR(r.rudder_cmd_deg, rudder, 1e-12) << k;
    EXPECT_NEAR(r.sheet_cmd_deg, 45.0, 1e-12) << k;  // kept when later commands omit it
    EXPECT_EQ(r.propeller_cmd, k < 50 ? 0 : 2) << k;
  }
  // The servo starts moving in the step that starts at t = 0.5.
  EXPECT_EQ(rows[50].rudder_deg, 0.0);
  EXPECT_GT(rows[51].rudder_deg, 0.0);
  EXPECT_EQ(rows[50].propeller, 0);
  EXPECT_EQ(rows[51].propeller, 2);
}

TEST(ScenarioRunner, HeadingCommandsEngageTheAutopilotUntilARudderCommand) {
  Scenario s = base_scenario(40.0);
  s.output.log_period_s = 1.0;
  ScriptedCommand hold = command(0.0, std::nullopt, std::nullopt, 3);
  hold.heading_rad = deg2rad(90.0);  // from heading north: turn to the east and hold
  s.controller.commands = {hold, command(30.0, 0.0, std::nullopt, std::nullopt)};
  const auto rows = run_rows(s);
  for (int k = 20; k <= 30; ++k) EXPECT_NEAR(rows[k].heading_deg, 90.0, 2.0) << k;
  EXPECT_NEAR(rows[29].rudder_cmd_deg, 0.0, 3.0);  // settled: little rudder
  EXPECT_GT(std::abs(rows[2].rudder_cmd_deg), 30.0);  // the turn starts with a big rudder
  EXPECT_EQ(rows[35].rudder_cmd_deg, 0.0);  // released by the rudder command at 30 s
}

Obstacle buoy(double north_m, double east_m, double radius_m) {
  Obstacle o;
  o.shape = Circle{radius_m};
  o.pose = Pose2{north_m, east_m, 0.0};
  return o;
}

TEST(ScenarioRunner, MotoringIntoABuoyStopsTheBoatAtTheContact) {
  Scenario s = base_scenario(60.0);
  s.output.log_period_s = 0.5;
  s.controller.commands = {command(0.0, 0.0, std::nullopt, 5)};  // full ahead, heading north
  s.obstacles = {buoy(100.0, 20.0, 1.0), buoy(30.0, 0.0, 1.0)};  // the second is on the course
  RunStats st;
  const auto rows = run_rows(s, &st);
  ASSERT_TRUE(st.collided);
  EXPECT_EQ(st.collision_obstacle, 1);
  EXPECT_LT(st.simulated_s, 60.0);  // the run ended at the contact
  // bow (1.24 m ahead of the origin) at the buoy's edge: origin near 30 - 1 - 1.24 m north
  EXPECT_NEAR(rows.back().north_m, 30.0 - 1.0 - 1.2447, 0.06);
  EXPECT_EQ(rows.back().collided, 1);
  EXPECT_EQ(rows[rows.size() - 2].collided, 0);
  EXPECT_EQ(rows.back().surge_mps, 0.0);  // stopped
  EXPECT_NEAR(st.collision_point_ne.x(), 29.0, 0.06);
}

TEST(ScenarioRunner, PassingHalfAMetreClearIsNoCollision) {
  Scenario s = base_scenario(30.0);
  s.output.log_period_s = 1.0;
  s.controller.commands = {command(0.0, 0.0, std::nullopt, 5)};
  s.obstacles = {buoy(30.0, 0.9584 / 2 + 0.5 + 1.0, 1.0)};  // beam/2 + 0.5 m + radius east of the track
  RunStats st;
  run_rows(s, &st);
  EXPECT_FALSE(st.collided);
  EXPECT_NEAR(st.simulated_s, 30.0, 1e-9);
}

// A thin vessel crossing at 12 m/s moves 1.2 m per 0.1 s step, more than the
// beam plus its own width: checked only at the step ends it would pass
// through the boat; each step's move is sub-divided (check_motion).
TEST(ScenarioRunner, AFastObstacleDoesNotPassThroughTheBoatAtACoarseStep) {
  Scenario s = base_scenario(3.0);
  s.dt_s = 0.1;
  s.output.log_period_s = 0.1;
  Obstacle vessel;
  vessel.shape = Box{5.0, 0.1};  // 10 m long (north-south), 0.2 m wide
  vessel.pose = Pose2{0.0, -6.6, 0.0};
  vessel.motion = ConstantVelocity{Vec2(0.0, 12.0)};
  s.obstacles = {vessel};
  RunStats st;
  run_rows(s, &st);
  ASSERT_TRUE(st.collided);
  // its east face reaches the hull's port side (-0.48 m) at (6.6 - 0.1 - 0.48) / 12 = 0.50 s.
  // The contact's time and point are those of the sub-step that found it (three per 0.1 s
  // step: 0.4 m of the vessel's travel, under half the hull's 0.96 m width), not the step's
  // end (0.6 s, where the face is 1.2 m past the port side)
  EXPECT_GE(st.collided_at_s, 0.5);
  EXPECT_LE(st.collided_at_s, 0.5 + 0.1 / 3 + 1e-9);
  const double face_e = -6.6 + 0.1 + 12.0 * st.collided_at_s;  // the face at that time
  EXPECT_GE(st.collision_point_ne.y(), -0.48 - 1e-9);
  EXPECT_LE(st.collision_point_ne.y(), face_e + 1e-9);
}

// A boat that starts in contact is stopped at once: the t = 0 row is the last.
TEST(ScenarioRunner, AStartInContactEndsTheRunAtTheFirstRow) {
  Scenario s = base_scenario(5.0);
  s.controller.commands = {command(0.0, 0.0, std::nullopt, 5)};
  s.obstacles = {buoy(0.0, 0.6, 0.3)};  // overlaps the starboard side
  RunStats st;
  const auto rows = run_rows(s, &st);
  ASSERT_TRUE(st.collided);
  EXPECT_EQ(st.collided_at_s, 0.0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].collided, 1);
  EXPECT_EQ(st.steps, 0);
}

TEST(ScenarioRunner, ScanSectorsSeeTheObstaclesAndReadMaxRangeWithoutAny) {
  Scenario s = base_scenario(2.0);
  s.output.log_period_s = 0.5;
  s.obstacles = {buoy(30.0, 0.0, 1.0)};  // ahead of the boat at rest, heading north
  const double mount_x = eboat().params.sensors.ray_scanner_m.x();
  for (const TrajectorySample& r : run_rows(s)) {
    ASSERT_TRUE(r.sensors.scan.valid && r.sensors.scan.scanned);
    EXPECT_NEAR(r.sensors.scan.sectors_m[2], 29.0 - mount_x - r.north_m, 0.06) << r.t_s;
    for (const std::size_t k : {0u, 1u, 3u, 4u}) EXPECT_EQ(r.sensors.scan.sectors_m[k], 60.0);
  }
  s.obstacles.clear();
  for (const TrajectorySample& r : run_rows(s)) {
    EXPECT_TRUE(r.sensors.scan.valid);
    EXPECT_FALSE(r.sensors.scan.scanned);  // nothing cast
    for (const double x : r.sensors.scan.sectors_m) EXPECT_EQ(x, 60.0);
  }
}

TEST(ScenarioRunner, DefaultsBeforeTheFirstCommand) {
  Scenario s = base_scenario(0.2);
  s.controller.commands = {command(0.1, std::nullopt, 30.0, std::nullopt)};
  const auto rows = run_rows(s);
  EXPECT_EQ(rows[5].sheet_cmd_deg, 0.0);
  EXPECT_EQ(rows[5].rudder_cmd_deg, 0.0);
  EXPECT_NEAR(rows[10].sheet_cmd_deg, 30.0, 1e-12);
  EXPECT_EQ(rows[10].rudder_cmd_deg, 0.0);
}

TEST(ScenarioRunner, EventsChangeOnlyTheGivenFields) {
  Scenario s = base_scenario(1.0);
  s.wind.speed_mps = kn2mps(10.0);
  s.wind.from_rad = deg2rad(270.0);
  WeatherEvent shift;
  shift.t_s = 0.5;
  shift.wind_from_rad = deg2rad(300.0);
  WeatherEvent current;
  current.t_s = 0.7;
  current.current_speed_mps = 0.5;
  s.events = {shift, current};
  ScenarioRunner r(s, eboat());
  std::vector<TrajectorySample> rows;
  r.run([&](const TrajectorySample& x, const StepData&) { rows.push_back(x); });
  ASSERT_EQ(rows.size(), 101u);
  EXPECT_NEAR(rows[49].twd_deg, 270.0, 1e-9);
  EXPECT_NEAR(rows[50].twd_deg, 300.0, 1e-9);  // the row at t shows the weather from t on
  for (const auto& x : rows) EXPECT_NEAR(x.tws_mps, kn2mps(10.0), 1e-12);
  const Vec3 c = r.simulator().world().current.velocity_n;
  EXPECT_NEAR(c.x(), 0.5, 1e-12);  // to_deg kept at its default 0 (north)
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
}

TEST(ScenarioRunner, CalmWindKeepsItsDirectionForLaterEvents) {
  Scenario s = base_scenario(0.2);
  s.wind.speed_mps = 0.0;
  s.wind.from_rad = deg2rad(90.0);
  WeatherEvent e;
  e.t_s = 0.1;
  e.wind_speed_mps = 5.0;
  s.events = {e};
  const auto rows = run_rows(s);
  EXPECT_NEAR(rows[0].twd_deg, 90.0, 1e-9);  // calm: the set direction, not atan2(0, 0)
  EXPECT_EQ(rows[0].tws_mps, 0.0);
  EXPECT_NEAR(rows[10].twd_deg, 90.0, 1e-9);
  EXPECT_NEAR(rows[10].tws_mps, 5.0, 1e-12);
}

TEST(ScenarioRunner, WaypointsAreCountedInOrder) {
  Scenario s = base_scenario(10.0);
  s.output.log_period_s = 1.0;
  s.controller.commands = {command(0.0, 0.0, 0.0, 5)};  // motor north
  s.waypoints.tolerance_m = 2.0;
  s.waypoints.points = {{0.0, 0.0}, {5.0, 0.0}, {10.0, 0.0}, {0.0, 50.0}, {15.0, 0.0}};
  RunStats st;
  const auto rows = run_rows(s, &st);
  EXPECT_EQ(rows[0].waypoints_reached, 1);  // the start point, at t = 0
  EXPECT_GT(st.final.north_m, 15.0);
  EXPECT_EQ(st.waypoints_reached, 3);  // (0, 50) is never reached, so neither is (15, 0)

  s.waypoints.points = {{10.0, 0.0}, {5.0, 0.0}};  // the second is behind once the first is reached
  run_rows(s, &st);
  EXPECT_EQ(st.waypoints_reached, 1);
}

TEST(ScenarioRunner, AWaypointControllerRunsEveryPeriodUntilTheLastWaypoint) {
  Scenario s = base_scenario(12.0);
  s.output.log_period_s = 0.5;
  s.controller.type = ControllerType::pid;
  s.controller.period_s = 2.0;
  s.wind.speed_mps = 4.0;
  s.wind.from_rad = deg2rad(90.0);
  s.start.heading_rad = 0.0;
  s.waypoints.tolerance_m = 2.0;
  s.waypoints.points = {{0.0, 0.0}, {6.0, 0.5}};  // the first is reached at t = 0
  std::vector<ControllerInput> calls;
  const auto motor = [&](const ControllerInput& in) {
    calls.push_back(in);
    return Actuation{0.0, 0.0, 5};  // motor straight ahead
  };
  ScenarioRunner r(s, eboat(), motor);
  std::vector<TrajectorySample> rows;
  const RunStats& st = r.run([&](const TrajectorySample& x, const StepData&) { rows.push_back(x); });
  ASSERT_GE(calls.size(), 2u);
  EXPECT_EQ(calls[0].t_s, 0.0);
  EXPECT_EQ(calls[1].t_s, 2.0);
  EXPECT_EQ(calls[0].waypoint, 1);
  EXPECT_NEAR(calls[0].distance_m, std::hypot(6.0, 0.5), 1e-6);
  EXPECT_NEAR(calls[0].bearing_rad, std::atan2(0.5, 6.0), 1e-6);  // + = to starboard
  EXPECT_NEAR(calls[0].awa_rad, deg2rad(90.0), 1e-2);             // at rest: the true wind, from the starboard beam
  EXPECT_GT(calls[0].aws_mps, 2.5);                                // 4 m/s at 10 m, less at the masthead
  EXPECT_LT(calls[0].aws_mps, 4.0);
  EXPECT_EQ(calls[0].surge_mps, 0.0);
  EXPECT_EQ(calls[0].heading_rad, 0.0);
  EXPECT_EQ(rows[1].propeller, 5);
  EXPECT_EQ(st.waypoints_reached, 2);
  // after the last waypoint: no more calls; rudder centred, sheet let go, propeller off
  EXPECT_EQ(calls.back().waypoint, 1);
  EXPECT_LT(calls.back().t_s, st.simulated_s - 2.0);
  EXPECT_EQ(rows.back().propeller, 0);
  EXPECT_NEAR(rows.back().sheet_deg, eboat().params.boom.max_angle_deg, 1e-6);
}

TEST(ScenarioRunner, APidScenarioNeedsAController) {
  Scenario s = base_scenario(1.0);
  s.controller.type = ControllerType::pid;
  s.waypoints.points = {{10.0, 0.0}};
  EXPECT_THROW(ScenarioRunner(s, eboat()), std::invalid_argument);
  s.controller.type = ControllerType::policy;
  EXPECT_THROW(ScenarioRunner(s, eboat(), [](const ControllerInput&) { return Actuation{}; }),
               std::invalid_argument);
}

TEST(ScenarioRunner, DistanceAndRollStatistics) {
  Scenario s = base_scenario(10.0);
  s.controller.commands = {command(0.0, 0.0, 0.0, 5)};
  RunStats st;
  const auto rows = run_rows(s, &st);
  EXPECT_NEAR(st.distance_m, std::hypot(st.final.north_m, st.final.east_m), 1e-3);
  double max_roll = 0.0;
  for (const auto& x : rows) max_roll = std::max(max_roll, std::abs(x.roll_deg));
  EXPECT_GE(rad2deg(st.max_abs_roll_rad), max_roll - 1e-12);
  EXPECT_FALSE(st.diverged);
  EXPECT_EQ(st.simulated_s, 10.0);
}

TEST(ScenarioRunner, OutputConventions) {
  Scenario s = base_scenario(0.01);
  s.start.heading_rad = deg2rad(-10.0);
  s.wind.speed_mps = 5.0;
  s.wind.from_rad = deg2rad(350.0 + 90.0);  // from the boat's starboard beam
  auto rows = run_rows(s);
  EXPECT_NEAR(rows[0].heading_deg, 350.0, 1e-9);
  EXPECT_NEAR(rows[0].twd_deg, 80.0, 1e-9);
  EXPECT_NEAR(rows[0].awa_deg, 90.0, 1e-6);  // at rest: apparent = true wind
  EXPECT_EQ(rows[0].cog_deg, 0.0);          // not moving
  s.wind.from_rad = deg2rad(350.0);          // head to wind
  EXPECT_NEAR(run_rows(s)[0].awa_deg, 0.0, 1e-6);
  s.wind.from_rad = deg2rad(260.0);          // from port
  EXPECT_NEAR(run_rows(s)[0].awa_deg, -90.0, 1e-6);
  s.wind.from_rad = deg2rad(170.0);          // dead run
  EXPECT_NEAR(std::abs(run_rows(s)[0].awa_deg), 180.0, 1e-6);
  EXPECT_EQ(compass_out_deg(-1e-12), 0.0);   // never 360
}

TEST(ScenarioRunner, DivergedRunStopsAndReports) {
  Scenario s = base_scenario(1.0);
  s.start.surge_mps = 80.0;  // beyond the divergence speed limit
  RunStats st;
  const auto rows = run_rows(s, &st);
  EXPECT_TRUE(st.diverged);
  EXPECT_EQ(st.diverged_at_s, 0.0);
  EXPECT_EQ(st.steps, 0);
  EXPECT_EQ(rows.size(), 1u);
  EXPECT_EQ(st.final.surge_mps, 80.0);  // the last finite state
}

Scenario wavy(std::uint64_t seed) {
  Scenario s = base_scenario(3.0);
  s.output.log_period_s = 0.1;
  s.output.forces = true;
  s.wind.speed_mps = kn2mps(12.0);
  s.wind.from_rad = deg2rad(270.0);
  s.waves.enabled = true;
  s.waves.spectrum.significant_height_m = 0.3;
  s.waves.spectrum.peak_period_s = 3.0;
  s.waves.spectrum.from_deg = 250.0;
  s.controller.commands = {command(0.0, 3.0, 45.0, 0)};
  return with_seed(s, seed);
}

TEST(ScenarioRunner, SameSeedSameBytesOtherSeedOtherWaves) {
  const std::string a = run_csv(wavy(1)), b = run_csv(wavy(1)), c = run_csv(wavy(2));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(ScenarioRunner, WithSeedDerivesTheWaveSeedLikeTheParser) {
  const std::string text = "version: 1\nduration_s: 1\nseed: SEED\n"
                           "waves: {model: gerstner, significant_height_m: 0.3, peak_period_s: 3, from_deg: 0}\n";
  const auto parsed = [&](const char* seed) {
    std::string t = text;
    t.replace(t.find("SEED"), 4, seed);
    return parse_scenario(t, "seed.yaml");
  };
  const Scenario s7 = parsed("7");
  const Scenario s0 = with_seed(parsed("0"), 7);
  EXPECT_EQ(s0.seed, 7u);
  EXPECT_EQ(s0.waves.spectrum.seed, s7.waves.spectrum.seed);
}

TEST(ScenarioRunner, TheScanSinkGetsEveryScannerSample) {
  Scenario s = base_scenario(1.0);
  s.output.log_period_s = 0.1;
  s.obstacles = {buoy(20.0, 0.0, 1.0)};
  ScenarioRunner r(s, eboat());
  std::vector<TrajectorySample> rows;
  std::vector<double> t, ahead;
  r.run([&](const TrajectorySample& x, const StepData&) { rows.push_back(x); },
        [&](const RayScanReading& scan) {
          ASSERT_EQ(scan.ranges_m.size(), 121u);
          t.push_back(scan.t_s);
          ahead.push_back(*std::min_element(scan.ranges_m.begin() + 48, scan.ranges_m.begin() + 72));
        });
  ASSERT_EQ(t.size(), 41u);  // 40 Hz grid under 0.01 s steps: 0, 0.03, 0.05, 0.08, 0.1, ...
  EXPECT_NEAR(t[4], 0.1, 1e-9);
  // a row at t = 0.1 k holds the scan taken at that time (on the 40 Hz grid)
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k].sensors.scan.sectors_m[2], ahead[4 * k]) << k;
  const std::string csv = scan_csv_header(121);
  EXPECT_EQ(csv.rfind("t_s,ray0_m,ray1_m,", 0), 0u);
  const std::string tail = ",ray119_m,ray120_m\n";
  EXPECT_EQ(csv.substr(csv.size() - tail.size()), tail);
  RayScanReading one;
  one.t_s = 0.25;
  one.ranges_m.assign(121, 60.0);
  one.ranges_m[60] = 12.5;
  std::string row;
  append_scan_row(one, row);
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(csv.begin(), csv.end(), ','));
  EXPECT_EQ(row.rfind("0.25,60,", 0), 0u);
  EXPECT_NE(row.find(",12.5,"), std::string::npos);
}

// The scanner has a noise stream of its own: an obstacle that the boat
// sees but never touches changes the scan columns and nothing else.
TEST(ScenarioRunner, TheScannerChangesOnlyTheScanColumns) {
  Scenario s = wavy(4);
  s.duration_s = 3.0;
  s.output.log_period_s = 0.1;
  const std::string without = run_csv(s);
  s.obstacles = {buoy(20.0, 3.0, 1.0), buoy(25.0, -10.0, 2.0)};
  const std::string with = run_csv(s);
  const auto strip = [](const std::string& csv) {  // drops the last 5 fields of every line
    std::string out;
    std::size_t begin = 0;
    while (begin < csv.size()) {
      const std::size_t end = csv.find('\n', begin);
      std::string line = csv.substr(begin, end - begin);
      for (int k = 0; k < 5; ++k) line.resize(line.rfind(','));
      out += line + '\n';
      begin = end + 1;
    }
    return out;
  };
  EXPECT_EQ(strip(with), strip(without));
  EXPECT_NE(with, without);  // the buoys are seen
}

TEST(TrajectoryCsv, HeaderAndNumberFormat) {
  const TrajectoryCsv csv(4, true);
  const std::string h = csv.header();
  EXPECT_EQ(h.rfind("t_s,north_m,east_m,down_m,roll_deg,pitch_deg,heading_deg,surge_mps,sway_mps,"
                    "heave_mps,roll_rate_dps,pitch_rate_dps,yaw_rate_dps,sog_mps,cog_deg,rudder_deg,"
                    "sheet_deg,boom_deg,propeller,tws_mps,twd_deg,aws_mps,awa_deg,wave_elevation_m,",
                    0),
            0u);
  EXPECT_NE(h.find(",strip3_force_n,"), std::string::npos);
  EXPECT_NE(h.find(",sail_X_n,sail_Y_n,sail_Z_n,sail_K_nm,sail_M_nm,sail_N_nm,"), std::string::npos);
  const std::string scan = ",scan_port_outer_m,scan_port_m,scan_ahead_m,scan_starboard_m,scan_starboard_outer_m\n";
  EXPECT_EQ(h.substr(h.size() - scan.size()), scan);  // last, after the force terms
  EXPECT_EQ(h.back(), '\n');
  const auto fmt = [](double x) {
    std::string s;
    append_number(s, x);
    return s;
  };
  EXPECT_EQ(fmt(0.1), "0.1");
  EXPECT_EQ(fmt(-0.0), "0");
  EXPECT_EQ(fmt(120.0), "120");
  EXPECT_EQ(fmt(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(fmt(123456789012.0), "1.23456789e+11");
  EXPECT_EQ(fmt(-2.5e-7), "-2.5e-07");

  std::string row;
  csv.append_row(TrajectorySample{}, StepData{}, row);
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(h.begin(), h.end(), ','));
}

// The sensors' compass columns print as the state's do: in [0, 360), a value
// that rounds to 360 as 0 (docs/cli.md; they used to print 360).
TEST(TrajectoryCsv, SensorCompassColumnsNeverPrint360) {
  const TrajectoryCsv csv(4, false);
  TrajectorySample x;
  x.sensors.imu.heading_rad = 2.0 * kPi - 1e-12;
  x.sensors.gps.cog_rad = 2.0 * kPi - 1e-12;
  std::string row;
  csv.append_row(x, StepData{}, row);
  const auto value = [&](const std::string& column) {
    const auto& cols = csv.columns();
    const auto k = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), column) - cols.begin());
    EXPECT_LT(k, cols.size()) << column;
    std::size_t start = 0;
    for (std::size_t i = 0; i < k; ++i) start = row.find(',', start) + 1;
    return row.substr(start, row.find_first_of(",\n", start) - start);
  };
  EXPECT_EQ(value("imu_heading_deg"), "0");
  EXPECT_EQ(value("gps_cog_deg"), "0");
  x.sensors.imu.heading_rad = deg2rad(359.5);
  row.clear();
  csv.append_row(x, StepData{}, row);
  EXPECT_EQ(value("imu_heading_deg"), "359.5");
}

}  // namespace
}  // namespace brisa
