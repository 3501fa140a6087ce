// Task files: the shipped tasks load; problems come with file:line and key.
#include "rl/io/task_yaml.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/units.h"
#include "rl/registry.h"

namespace brisa::rl {
namespace {

std::vector<Diagnostic> errors(const std::string& text) {
  try {
    parse_task(text, BRISA_DATA_DIR "/tasks/test.yaml");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

const char* kMinimal =
    "version: 1\n"
    "id: T-v0\n"
    "actions: [sheet, rudder]\n"
    "observations:\n"
    "  - {name: distance}\n"
    "  - {name: awa, low: -90, high: 90}\n";

TEST(TaskYaml, ShippedTasksLoad) {
  for (const char* id : {"Eboat62-v0", "Eboat63-v0", "Eboat53-v0"}) {
    const auto t = load_task_spec(id);
    EXPECT_EQ(t->id, id);
    EXPECT_EQ(t->observations.size(), 5u);
    EXPECT_DOUBLE_EQ(t->control_period_s, 2.0);
  }
  const auto t = load_task_spec("Eboat63-v0");
  EXPECT_EQ(t->wind_speed_mps.kind, Sampler::Kind::uniform);
  EXPECT_DOUBLE_EQ(t->wind_speed_mps.lo, 2.0);
  EXPECT_DOUBLE_EQ(t->wind_speed_mps.hi, 6.0);
  EXPECT_DOUBLE_EQ(t->reward.dmax_factor, 1.25);
  EXPECT_EQ(t->max_episode_steps, 300);
  const auto ids = task_ids();
  EXPECT_NE(std::find(ids.begin(), ids.end(), "Eboat62-v0"), ids.end());
}

TEST(TaskYaml, AnglesAreReadInDegrees) {
  const TaskSpec t = parse_task(kMinimal, BRISA_DATA_DIR "/tasks/test.yaml");
  ASSERT_EQ(t.observations.size(), 2u);
  EXPECT_FALSE(t.observations[0].high.has_value());  // distance: D_max of the episode
  EXPECT_DOUBLE_EQ(t.observations[1].low, deg2rad(-90.0));
  EXPECT_DOUBLE_EQ(*t.observations[1].high, deg2rad(90.0));
}

TEST(TaskYaml, ProblemsNameLineKeyAndRule) {
  const auto ds = errors(std::string(kMinimal) + "max_episode_steps: 0\nreset: {wind_spead_mps: 3}\n");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].line, 7);
  EXPECT_EQ(ds[0].key, "max_episode_steps");
  EXPECT_NE(ds[0].rule.find("[1, "), std::string::npos) << ds[0].rule;
  EXPECT_EQ(ds[1].key, "reset.wind_spead_mps");
  EXPECT_NE(ds[1].rule.find("wind_speed_mps"), std::string::npos) << ds[1].rule;  // did you mean
}

TEST(TaskYaml, UnknownActionAndObservationNames) {
  const auto ds = errors("id: T\nactions: [sheet, motor]\nobservations: [{name: speed}]\n");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].key, "actions[1]");
  EXPECT_EQ(ds[0].value, "motor");
  EXPECT_EQ(ds[1].key, "observations[0].name");
}

TEST(TaskYaml, ControlPeriodMustBeAMultipleOfThePhysicsStep) {
  const auto ds = errors(std::string(kMinimal) + "physics_dt_s: 0.03\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "control_period_s");
}

TEST(TaskYaml, SamplersTakeANumberUniformOrChoice) {
  const TaskSpec t = parse_task(std::string(kMinimal) +
                                    "reset: {wind_speed_mps: 4, heading_deg: {choice: [0, 90]},"
                                    " wind_from_deg: {uniform: [-90, 90]}}\n",
                                BRISA_DATA_DIR "/tasks/test.yaml");
  EXPECT_EQ(t.wind_speed_mps.kind, Sampler::Kind::constant);
  EXPECT_DOUBLE_EQ(t.wind_speed_mps.value, 4.0);
  ASSERT_EQ(t.heading_rad.values.size(), 2u);
  EXPECT_DOUBLE_EQ(t.heading_rad.values[1], kPi / 2);
  EXPECT_DOUBLE_EQ(t.wind_from_rad.lo, -kPi / 2);
  const auto ds = errors(std::string(kMinimal) + "reset: {wind_speed_mps: {uniform: [5, 2]}}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "reset.wind_speed_mps.uniform");
}

TEST(TaskYaml, OverridesApplyOnTopOfTheFile) {
  const auto t = load_task_spec("Eboat63-v0", R"({"max_episode_steps": 50, "reset": {"wind_speed_mps": 3}})");
  EXPECT_EQ(t->max_episode_steps, 50);
  EXPECT_EQ(t->wind_speed_mps.kind, Sampler::Kind::constant);
  EXPECT_EQ(t->actions.size(), 3u);  // the rest is the file's
  try {
    load_task_spec("Eboat63-v0", "{max_episode_step: 5}");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].file, "overrides");
    EXPECT_EQ(e.diagnostics()[0].key, "max_episode_step");
  }
}

// An override map changes the keys it names; the task's wind model, sea and
// obstacle stay (a partial weather override once reset the wind to constant).
TEST(TaskYaml, PartialOverridesKeepTheTasksWeatherAndObstacle) {
  const auto base = load_task_spec("Eboat63-gusty-v0");
  const auto t = load_task_spec("Eboat63-gusty-v0", "{weather: {current_speed_mps: 0.1, gust_intensity: 0.2}}");
  EXPECT_TRUE(t->weather.gusty);
  EXPECT_EQ(t->weather.gust_intensity.kind, Sampler::Kind::constant);
  EXPECT_EQ(t->weather.gust_intensity.value, 0.2);
  EXPECT_EQ(t->weather.gust_time_constant_s.kind, Sampler::Kind::uniform);  // the file's [4, 15]
  EXPECT_EQ(t->weather.gust_time_constant_s.lo, base->weather.gust_time_constant_s.lo);
  EXPECT_EQ(t->weather.shift_std_rad.hi, base->weather.shift_std_rad.hi);
  EXPECT_EQ(t->weather.current_speed_mps.value, 0.1);
  EXPECT_EQ(t->weather.sea, TaskWeather::Sea::from_wind);

  const auto waves = load_task_spec("Eboat63-gusty-v0", "{weather: {waves: {components: 16}}}");
  EXPECT_EQ(waves->weather.sea, TaskWeather::Sea::from_wind);
  EXPECT_EQ(waves->weather.wave_components, 16);
  EXPECT_EQ(waves->weather.fetch_m.hi, base->weather.fetch_m.hi);

  const auto constant = load_task_spec("Eboat63-gusty-v0", "{weather: {wind_model: constant}}");
  EXPECT_FALSE(constant->weather.gusty);

  const auto fresh = load_task_spec("Eboat63-v0", "{weather: {wind_model: gusty}}");  // defaults as a scenario's
  EXPECT_TRUE(fresh->weather.gusty);
  EXPECT_EQ(fresh->weather.gust_intensity.value, 0.15);
  EXPECT_THROW(load_task_spec("Eboat63-v0", "{weather: {waves: {components: 16}}}"), InputError);  // no sea to keep

  const auto obstacle = load_task_spec("Eboat93-v0", "{obstacle: {empty_probability: 0.0}}");
  EXPECT_TRUE(obstacle->obstacle.enabled);
  EXPECT_EQ(obstacle->obstacle.empty_probability, 0.0);
  EXPECT_EQ(obstacle->obstacle.ahead_m.lo, load_task_spec("Eboat93-v0")->obstacle.ahead_m.lo);
  EXPECT_THROW(load_task_spec("Eboat63-v0", "{obstacle: {empty_probability: 0.0}}"), InputError);  // no ahead_m
}

// Every gust cell a task can draw is 0 or in [1, 1e7] m (0.5 passed the file
// and then failed every reset, at run time).
TEST(TaskYaml, AGustCellIsZeroOrAMetreAndMoreForEveryDraw) {
  for (const char* bad : {"0.5", "{uniform: [0, 5]}", "{uniform: [0.5, 5]}", "{choice: [0, 0.5]}"}) {
    try {
      load_task_spec("Eboat63-v0", std::string("{weather: {wind_model: gusty, gust_cell_m: ") + bad + "}}");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u) << bad;
      EXPECT_EQ(e.diagnostics()[0].key, "weather.gust_cell_m") << bad;
      EXPECT_EQ(e.diagnostics()[0].rule.rfind("must be 0 (the same gust everywhere) or in [1, 1e7] m", 0), 0u);
    }
  }
  for (const char* good : {"0", "1", "{uniform: [0, 0]}", "{uniform: [2, 500]}", "{choice: [0, 100]}"})
    EXPECT_NO_THROW(load_task_spec("Eboat63-v0", std::string("{weather: {wind_model: gusty, gust_cell_m: ") + good + "}}"))
        << good;
}

// The weather a task draws stays in the scenario file's ranges (past them the
// first physics step diverged).
TEST(TaskYaml, WeatherDrawsKeepTheScenarioRanges) {
  const struct {
    const char* overrides;
    const char* key;
  } cases[] = {
      {"{reset: {wind_speed_mps: {uniform: [2, 150]}}}", "reset.wind_speed_mps.uniform[1]"},
      {"{weather: {current_speed_mps: 11}}", "weather.current_speed_mps"},
      {"{weather: {waves: {significant_height_m: 31, peak_period_s: 3}}}", "weather.waves.significant_height_m"},
      {"{weather: {waves: {significant_height_m: 1, peak_period_s: {choice: [3, 0.1]}}}}",
       "weather.waves.peak_period_s.choice[1]"},
  };
  for (const auto& c : cases) {
    try {
      load_task_spec("Eboat63-v0", c.overrides);
      ADD_FAILURE() << c.overrides << " accepted";
    } catch (const InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u) << c.overrides << ": " << e.what();  // no "give a number, ..." too
      EXPECT_EQ(e.diagnostics()[0].key, c.key) << c.overrides;
      EXPECT_EQ(e.diagnostics()[0].rule.rfind("must be in [", 0), 0u) << e.diagnostics()[0].rule;
    }
  }
  EXPECT_NO_THROW(load_task_spec("Eboat63-v0", "{weather: {current_speed_mps: 10, waves: {significant_height_m: 30, "
                                               "peak_period_s: 30}}}"));
}

TEST(TaskYaml, UnknownIdListsTheRegisteredOnes) {
  try {
    load_task_spec("Eboat99-v0");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Eboat63-v0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace brisa::rl
