// Eboat93-v0: the box between start and waypoint, the ray-scanner sectors in
// the observation, and collisions ending the episode (docs/tasks.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/units.h"
#include "rl/registry.h"
#include "support/oracle.h"

namespace brisa::rl {
namespace {

constexpr std::size_t kAhead = 7;  // observation index of sector_ahead

ResetOptions box_ahead(double ahead_m) {
  ResetOptions o;
  o.heading_rad = 0.0;  // bow at the waypoint (north)
  o.wind_speed_mps = 0.0;
  o.obstacle_ahead_m = ahead_m;
  o.obstacle_lateral_m = 0.0;
  return o;
}

// Steers at the waypoint with the propeller; `avoid`: while the scanner sees
// something within 15 m ahead (sectors port, ahead, starboard), rudder hard to starboard.
StepResult run(WaypointEnv& env, const ResetOptions& o, bool avoid) {
  std::vector<float> obs(10), act(3);
  EnvInfo info;
  StepResult r;
  env.reset(1, o, obs.data(), info);
  do {
    testing::oracle_action(obs.data(), act.data(), true);
    const float near = 2.0f * 15.0f / 60.0f - 1.0f;
    if (avoid && std::min({obs[6], obs[7], obs[8]}) < near) act[1] = 1.0f;
    env.step(act.data(), obs.data(), r);
  } while (!r.terminated && !r.truncated);
  return r;
}

TEST(ObstacleTask, ShapesAndTheScannerSeesTheBox) {
  auto env = make_env("Eboat93-v0");
  EXPECT_EQ(env->observation_space().dim(), 10u);
  std::vector<float> obs(10);
  EnvInfo info;
  env->reset(0, box_ahead(40.0), obs.data(), info);
  ASSERT_EQ(env->obstacles().size(), 1);
  // bow scanner ~1.2 m ahead of the origin, box face 0.75 m before its centre: ~38 m
  const double seen = 0.5 * (obs[kAhead] + 1.0) * 60.0;
  EXPECT_NEAR(seen, 40.0 - 0.75 - 1.2, 0.5);
  EXPECT_EQ(obs[5], 1.0f);  // nothing in the outer sectors: max range
  EXPECT_EQ(obs[9], 1.0f);
}

TEST(ObstacleTask, ResetOptionsCanGiveAnyTaskItsObstacles) {
  ResetOptions o;
  o.heading_rad = 0.0;
  o.wind_speed_mps = 0.0;
  o.obstacles = std::vector<Obstacle>{{Circle{1.0}, {30.0, 0.0, 0.0}, Fixed{}, "buoy"},
                                      {Circle{1.0}, {20.0, -40.0, 0.0}, Fixed{}, "far"}};
  std::vector<float> obs(10);
  EnvInfo info;
  auto env = make_env("Eboat93-v0");
  env->reset(0, o, obs.data(), info);
  ASSERT_EQ(env->obstacles().size(), 2);  // instead of the task's box
  EXPECT_NEAR(0.5 * (obs[kAhead] + 1.0) * 60.0, 30.0 - 1.0 - 0.97, 0.1);  // buoy edge from the mount
  auto plain = make_env("Eboat63-v0");  // a task without obstacles: the contact check sees them
  plain->reset(0, o, obs.data(), info);
  EXPECT_EQ(plain->obstacles().size(), 2);
  std::vector<float> act{0.0f, 0.0f, 1.0f};  // full ahead, rudder amidships: into the buoy
  StepResult r;
  do plain->step(act.data(), obs.data(), r);
  while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.info.collided);
  o.obstacles.reset();
  o.obstacle_ahead_m = 40.0;
  env->reset(0, o, obs.data(), info);
  EXPECT_EQ(env->obstacles().size(), 1);  // the task's box again
}

// A start pose in contact ends the first step, even when the obstacle is
// clear of the hull after the first physics step (it moves away at 20 m/s).
TEST(ObstacleTask, AStartInContactEndsTheFirstStep) {
  ResetOptions o;
  o.heading_rad = 0.0;
  o.wind_speed_mps = 0.0;
  o.obstacles = std::vector<Obstacle>{
      {Circle{0.3}, {0.0, 0.6, 0.0}, ConstantVelocity{Vec2(0.0, 20.0)}, "jet ski"}};  // over the starboard side
  std::vector<float> obs(10);
  EnvInfo info;
  auto env = make_env("Eboat63-v0");
  env->reset(0, o, obs.data(), info);
  std::vector<float> act{0.0f, 0.0f, 0.0f};
  StepResult r;
  env->step(act.data(), obs.data(), r);
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.info.collided);
}

TEST(ObstacleTask, DrivingStraightCollidesAndEndsTheEpisode) {
  auto env = make_env("Eboat93-v0");
  const StepResult r = run(*env, box_ahead(40.0), false);
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.info.collided);
  EXPECT_FALSE(r.info.is_success);
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_NEAR(r.info.distance_m, 100.0 - 40.0 + 0.75 + 1.24, 1.5);  // stopped at the box
}

TEST(ObstacleTask, AnOracleThatSteersAroundAvoidsItAndArrives) {
  auto env = make_env("Eboat93-v0");
  const StepResult r = run(*env, box_ahead(40.0), true);
  EXPECT_FALSE(r.info.collided);
  EXPECT_TRUE(r.info.is_success);
}

TEST(ObstacleTask, TheBoxIsPlacedFromTheEnvRngOrLeftOut) {
  auto env = make_env("Eboat93-v0");
  std::vector<float> obs(10);
  EnvInfo info;
  int empty = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    env->reset(seed, {}, obs.data(), info);
    empty += env->obstacles().size() == 0;
  }
  EXPECT_GT(empty, 2);   // about 1 in 12
  EXPECT_LT(empty, 25);
  auto plain = make_env("Eboat63-v0");
  plain->reset(0, {}, obs.data(), info);
  EXPECT_EQ(plain->obstacles().size(), 0);
}

TEST(ObstacleTask, Eboat103EndsOnTheScannerRuleBeforeTheHullTouches) {
  auto env = make_env("Eboat103-v0");
  EXPECT_EQ(env->observation_space().dim(), 10u);
  EXPECT_EQ(env->action_space().dim(), 3u);
  std::vector<float> obs(10);
  EnvInfo info;
  StepResult r;
  env->reset(2, box_ahead(40.0), obs.data(), info);
  const float full_ahead[3] = {-1.0f, 0.0f, 1.0f};
  do env->step(full_ahead, obs.data(), r);
  while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_TRUE(r.info.collided);
  EXPECT_EQ(r.reward, -1.0);
  const double bow_to_box = 40.0 - 0.75 - 1.2447 - env->simulator().state().eta[0];
  EXPECT_GT(bow_to_box, 0.0);   // stopped by the rule, not by contact
  EXPECT_LT(bow_to_box, 5.5);   // within the inner sectors' 5 m
}

TEST(ObstacleTask, Eboat101SteersOnlyTrimsItselfAndKeepsToItsLane) {
  auto env = make_env("Eboat101-v0");
  EXPECT_EQ(env->action_space().dim(), 1u);
  std::vector<float> obs(10);
  EnvInfo info;
  StepResult r;
  ResetOptions o = box_ahead(80.0);
  o.wind_speed_mps = 4.0;
  o.wind_from_rad = kPi / 2;  // the starboard beam: AWA ~90 deg -> sheet ~45 deg
  env->reset(3, o, obs.data(), info);
  const float straight[1] = {0.0f};
  env->step(straight, obs.data(), r);
  env->step(straight, obs.data(), r);
  EXPECT_NEAR(rad2deg(env->simulator().state().sheet_limit_rad), 45.0, 6.0);
  const float hard_over[1] = {1.0f};
  do env->step(hard_over, obs.data(), r);
  while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);  // out of the 5 m lane
  EXPECT_FALSE(r.info.collided);
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_GT(std::abs(env->simulator().state().eta[1]), 5.0);  // off the (northward) line
}

}  // namespace
}  // namespace brisa::rl
