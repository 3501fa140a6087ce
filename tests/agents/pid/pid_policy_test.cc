// PidPolicy: the task's scaled observations unscaled (both sign conventions),
// actions written in the task's order and scale, tasks it cannot drive.
#include "agents/pid/pid_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.h"
#include "rl/action.h"
#include "rl/observation.h"
#include "rl/registry.h"

namespace brisa::agents {
namespace {

// Scaled observation of a task from raw navigation values (the env's own code).
std::vector<float> observe(const rl::TaskSpec& task, const rl::NavValues& nav) {
  std::vector<float> obs(task.observations.size());
  const double d_max = task.reward.dmax_factor * task.waypoint_distance_m + task.reward.dmax_margin_m;
  const BoatState state;
  rl::write_observation(task.observations, nav, state, d_max, obs.data());
  return obs;
}

TEST(PidPolicy, UnscalesTheTaskObservations) {
  rl::NavValues nav;
  nav.distance_m = 73.0;
  nav.trajectory_angle_rad = deg2rad(-35.0);
  nav.surge_mps = 1.3;
  nav.aws_mps = 4.2;
  nav.awa_rad = deg2rad(48.0);
  for (const char* id : {"Eboat62-v0", "Eboat63-v0", "Eboat53-v0", "Eboat93-v0"}) {  // Brisa's and Yara's signs
    const auto task = rl::load_task_spec(id);
    const PidTaskLayout l = PidTaskLayout::of(*task);
    const NavInput in = l.unscale(observe(*task, nav).data());
    EXPECT_NEAR(in.distance_m, 73.0, 1e-4) << id;
    EXPECT_NEAR(rad2deg(in.bearing_rad), -35.0, 1e-4) << id;
    EXPECT_NEAR(in.surge_mps, 1.3, 1e-5) << id;
    EXPECT_NEAR(in.aws_mps, 4.2, 1e-5) << id;
    EXPECT_NEAR(rad2deg(in.awa_rad), 48.0, 1e-4) << id;
  }
  // distance scale: the episode's D_max (1.25 x 100 m for Eboat62, 1.2 x 100 m for Eboat53)
  EXPECT_NEAR(PidTaskLayout::of(*rl::load_task_spec("Eboat62-v0")).hi[0], 125.0, 1e-12);
  EXPECT_NEAR(PidTaskLayout::of(*rl::load_task_spec("Eboat53-v0")).hi[0], 120.0, 1e-12);
}

TEST(PidPolicy, WritesActionsInTheTaskOrderAndScale) {
  PidCommand c;
  c.rudder_rad = deg2rad(-21.0);
  c.sheet_rad = deg2rad(36.0);
  c.propeller = 3;
  for (const char* id : {"Eboat62-v0", "Eboat63-v0", "Eboat53-v0"}) {  // 53: truncating propeller mapping
    const auto task = rl::load_task_spec(id);
    const auto boat = rl::task_boat(*task);
    const PidTaskLayout l = PidTaskLayout::of(*task);
    std::vector<float> a(task->actions.size(), 9.0f);
    l.write(c, a.data());
    for (float x : a) EXPECT_LE(std::abs(x), 1.0f) << id;
    const Actuation act = rl::map_action(task->actions, task->propeller_mapping, *boat, a.data());
    EXPECT_NEAR(rad2deg(act.rudder_rad), -21.0, 1e-4) << id;
    EXPECT_NEAR(rad2deg(act.sheet_rad), 36.0, 1e-4) << id;
    const bool has_propeller = l.propeller >= 0;
    EXPECT_EQ(has_propeller, std::string(id) != "Eboat62-v0");
    EXPECT_EQ(act.propeller, has_propeller ? 3 : 0) << id;
  }
}

TEST(PidPolicy, NeverMotorsInATaskWithoutAPropeller) {
  const auto task = rl::load_task_spec("Eboat62-v0");
  PidPolicy pid(*task);
  EXPECT_EQ(pid.layout().propeller, -1);
  EXPECT_EQ(pid.controller().limits().max_propeller_level, 0);
  EXPECT_EQ(task->actions.size(), 2u);
}

TEST(PidPolicy, RefusesATaskItCannotDrive) {
  const auto base = rl::load_task_spec("Eboat62-v0");
  rl::TaskSpec no_aws = *base;
  no_aws.observations.erase(no_aws.observations.begin() + 3);  // distance, angle, surge, [aws], awa
  try {
    PidPolicy p(no_aws);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("aws"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Eboat62-v0"), std::string::npos) << e.what();
  }
  rl::TaskSpec no_rudder = *base;
  no_rudder.actions = {rl::ActionKind::sheet};
  EXPECT_THROW(PidPolicy{no_rudder}, std::invalid_argument);
}

TEST(PidPolicy, KeepsOneMemoryPerEnvAndForgetsItAtANewEpisode) {
  const auto task = rl::load_task_spec("Eboat62-v0");
  PidPolicy pid(*task, {}, 2);
  rl::NavValues upwind;  // waypoint dead ahead, wind from ahead: beat
  upwind.distance_m = 100.0;
  upwind.aws_mps = 4.0;
  upwind.awa_rad = deg2rad(5.0);
  rl::NavValues reach = upwind;
  reach.awa_rad = deg2rad(90.0);
  std::vector<float> obs = observe(*task, upwind), o2 = observe(*task, reach);
  obs.insert(obs.end(), o2.begin(), o2.end());
  std::vector<float> act(4);
  pid.act(obs.data(), 2, act.data());
  EXPECT_TRUE(pid.memory(0).beating);
  EXPECT_FALSE(pid.memory(1).beating);
  pid.begin_episode(0);
  EXPECT_FALSE(pid.memory(0).started);
  EXPECT_TRUE(pid.memory(1).started);
  EXPECT_EQ(pid.name(), "pid");
}

}  // namespace
}  // namespace brisa::agents
