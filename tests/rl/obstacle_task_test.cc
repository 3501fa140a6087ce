// Eboat93-v0: the box between start and waypoint, the ray-scanner sectors in
// the observation, and collisions ending the episode (docs/tasks.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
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
  // 5 m to one side, 15 m ahead: in that side's sector only (sectors port to starboard)
  for (const double lateral : {5.0, -5.0}) {
    ResetOptions o = box_ahead(15.0);
    o.obstacle_lateral_m = lateral;
    env->reset(0, o, obs.data(), info);
    const std::size_t near_side = lateral > 0 ? 8 : 6, far_side = lateral > 0 ? 6 : 8;
    EXPECT_LT(obs[near_side], 0.0f) << lateral;  // within 30 m
    EXPECT_EQ(obs[far_side], 1.0f) << lateral;
  }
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

// The box's (ahead, lateral) in the start -> waypoint frame (+ lateral: to the
// right facing the waypoint), or nothing.
std::optional<Vec2> box_along_and_across(const WaypointEnv& env) {
  if (env.obstacles().size() == 0) return std::nullopt;
  const Pose2& p = env.obstacles().obstacle(0).pose;
  const Vec2 w = env.waypoint_ne().normalized();
  return Vec2(p.north_m * w.x() + p.east_m * w.y(), -p.north_m * w.y() + p.east_m * w.x());
}

TEST(ObstacleTask, TheBoxIsPlacedFromTheEnvRngOrLeftOut) {
  auto env = make_env("Eboat93-v0");
  std::vector<float> obs(10);
  EnvInfo info;
  int empty = 0;
  double ahead_lo = 1e9, ahead_hi = -1e9, lateral_lo = 1e9, lateral_hi = -1e9;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    env->reset(seed, {}, obs.data(), info);
    const auto box = box_along_and_across(*env);
    if (!box) {
      ++empty;
      continue;
    }
    ahead_lo = std::min(ahead_lo, box->x()), ahead_hi = std::max(ahead_hi, box->x());
    lateral_lo = std::min(lateral_lo, box->y()), lateral_hi = std::max(lateral_hi, box->y());
    env->reset(seed, {}, obs.data(), info);  // the same seed, the same place
    EXPECT_EQ(box_along_and_across(*env), box) << seed;
  }
  EXPECT_GT(empty, 2);   // about 1 in 12
  EXPECT_LT(empty, 25);
  // uniform over 40-80 m along the line and -5..5 m across it (docs/tasks.md)
  EXPECT_GE(ahead_lo, 40.0 - 1e-9);
  EXPECT_LT(ahead_lo, 45.0);
  EXPECT_LE(ahead_hi, 80.0 + 1e-9);
  EXPECT_GT(ahead_hi, 75.0);
  EXPECT_GE(lateral_lo, -5.0 - 1e-9);
  EXPECT_LT(lateral_lo, -4.0);
  EXPECT_LE(lateral_hi, 5.0 + 1e-9);
  EXPECT_GT(lateral_hi, 4.0);
  auto plain = make_env("Eboat63-v0");
  plain->reset(0, {}, obs.data(), info);
  EXPECT_EQ(plain->obstacles().size(), 0);
}

TEST(ObstacleTask, OneBoxOptionPlacesItAndLeavesTheOtherCoordinateDrawn) {
  auto env = make_env("Eboat93-v0");
  std::vector<float> obs(10);
  EnvInfo info;
  ResetOptions across, along;
  across.obstacle_lateral_m = 3.0;
  along.obstacle_ahead_m = 50.0;
  double drawn_lo = 1e9, drawn_hi = -1e9;
  for (std::uint64_t seed = 0; seed < 48; ++seed) {  // empty draws among them (about 1 in 12)
    env->reset(seed, across, obs.data(), info);
    const auto a = box_along_and_across(*env);
    ASSERT_TRUE(a) << seed;  // always there
    EXPECT_NEAR(a->y(), 3.0, 1e-9);
    env->reset(seed, along, obs.data(), info);
    const auto b = box_along_and_across(*env);
    ASSERT_TRUE(b) << seed;
    EXPECT_NEAR(b->x(), 50.0, 1e-9);
    drawn_lo = std::min(drawn_lo, b->y()), drawn_hi = std::max(drawn_hi, b->y());
    env->reset(seed, {}, obs.data(), info);  // and what the draw alone gives
    if (const auto c = box_along_and_across(*env)) {
      EXPECT_NEAR(a->x(), c->x(), 1e-9);  // the drawn coordinate is the draw's
      EXPECT_NEAR(b->y(), c->y(), 1e-9);
    }
  }
  EXPECT_LT(drawn_lo, -3.0);  // drawn, not 0
  EXPECT_GT(drawn_hi, 3.0);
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
