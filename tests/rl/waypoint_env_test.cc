// The waypoint task through the Env API (docs/tasks.md): shapes, bounds,
// seeding, reward, terminations and truncation, bad actions, solvability.
#include "rl/waypoint_env.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/units.h"
#include "rl/registry.h"
#include "rl/reward.h"
#include "support/oracle.h"

namespace brisa::rl {
namespace {

struct Episode {
  std::vector<float> obs;  // every observation, reset first
  std::vector<double> rewards;
  StepResult last;
};

// Runs one episode with actions from `policy(obs, action)`.
template <class Policy>
Episode run_episode(WaypointEnv& env, std::optional<std::uint64_t> seed, Policy policy,
                    const ResetOptions& o = {}) {
  Episode ep;
  std::vector<float> obs(env.observation_space().dim()), act(env.action_space().dim());
  EnvInfo info;
  env.reset(seed, o, obs.data(), info);
  ep.obs = obs;
  do {
    policy(obs.data(), act.data());
    env.step(act.data(), obs.data(), ep.last);
    ep.obs.insert(ep.obs.end(), obs.begin(), obs.end());
    ep.rewards.push_back(ep.last.reward);
  } while (!ep.last.terminated && !ep.last.truncated);
  return ep;
}

auto random_policy(std::uint64_t seed) {
  return [rng = Rng(seed)](const float*, float* a) mutable {
    for (int i = 0; i < 3; ++i) a[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  };
}

TEST(WaypointEnv, SpacesHaveTheTaskShapes) {
  const auto e63 = make_env("Eboat63-v0");
  EXPECT_EQ(e63->observation_space().dim(), 5u);
  EXPECT_EQ(e63->action_space().dim(), 3u);
  EXPECT_EQ(e63->action_space().low[0], -1.0f);
  EXPECT_EQ(e63->observation_space().high[4], 1.0f);
  const auto e62 = make_env("Eboat62-v0");
  EXPECT_EQ(e62->observation_space().dim(), 5u);
  EXPECT_EQ(e62->action_space().dim(), 2u);
  EXPECT_EQ(e63->substeps(), 200);  // 2 s of 0.01 s physics steps
}

TEST(WaypointEnv, ObservationsStayInBoundsOverTenThousandRandomSteps) {
  auto env = make_env("Eboat63-v0");
  auto policy = random_policy(3);
  int steps = 0, episodes = 0, rows = 0, saturated = 0;
  for (std::uint64_t seed = 0; steps < 10000; ++seed, ++episodes) {
    const Episode ep = run_episode(*env, seed, policy);
    for (std::size_t i = 0; i < ep.obs.size(); i += 5, ++rows) {
      ASSERT_TRUE(env->observation_space().contains(&ep.obs[i])) << "seed " << seed << " row " << i / 5;
      // the declared ranges cover what the boat does: surge and AWS are (almost) never clipped
      saturated += std::abs(ep.obs[i + 2]) == 1.0f || std::abs(ep.obs[i + 3]) == 1.0f;
    }
    steps += static_cast<int>(ep.rewards.size());
  }
  EXPECT_GT(episodes, 10);
  EXPECT_LT(saturated, rows / 100);
}

TEST(WaypointEnv, SameSeedSameEpisodeDifferentSeedsDiffer) {
  auto a = make_env("Eboat63-v0"), b = make_env("Eboat63-v0");
  const Episode x = run_episode(*a, 42, random_policy(1));
  const Episode y = run_episode(*b, 42, random_policy(1));
  ASSERT_EQ(x.obs.size(), y.obs.size());
  EXPECT_EQ(std::memcmp(x.obs.data(), y.obs.data(), x.obs.size() * sizeof(float)), 0);
  EXPECT_EQ(x.rewards, y.rewards);
  const Episode z = run_episode(*b, 43, random_policy(1));
  EXPECT_NE(x.obs[3], z.obs[3]);  // the first observation already differs (wind drawn)
}

TEST(WaypointEnv, ResetWithoutSeedContinuesTheStream) {
  auto a = make_env("Eboat63-v0"), b = make_env("Eboat63-v0");
  std::vector<float> o1(5), o2(5), o3(5);
  EnvInfo i1, i2, i3;
  a->reset(7, {}, o1.data(), i1);
  a->reset(std::nullopt, {}, o2.data(), i2);
  b->reset(7, {}, o3.data(), i3);
  EXPECT_NE(i1.wind_speed_mps, i2.wind_speed_mps);
  EXPECT_EQ(i1.wind_speed_mps, i3.wind_speed_mps);
}

TEST(WaypointEnv, ResetDrawsWithinThePaperRanges) {
  auto env = make_env("Eboat63-v0");
  std::vector<float> obs(5);
  EnvInfo info;
  double lo = 1e9, hi = -1e9;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    env->reset(seed, {}, obs.data(), info);
    EXPECT_GE(info.wind_speed_mps, 2.0);
    EXPECT_LT(info.wind_speed_mps, 6.0);
    EXPECT_GT(info.wind_from_rad, -kPi - 1e-12);
    EXPECT_LE(info.wind_from_rad, kPi);
    EXPECT_DOUBLE_EQ(info.distance_m, 100.0);
    lo = std::min(lo, info.heading0_rad), hi = std::max(hi, info.heading0_rad);
  }
  EXPECT_LT(lo, -kPi + 0.2);  // headings spread over the circle
  EXPECT_GT(hi, kPi - 0.2);
}

TEST(WaypointEnv, RewardIsAlgorithmTwoOfTheStepDistances) {
  auto env = make_env("Eboat63-v0");
  std::vector<float> obs(5), act(3);
  EnvInfo info;
  env->reset(5, {}, obs.data(), info);
  double d_prev = info.distance_m;
  Rng rng(2);
  StepResult r;
  for (int k = 0; k < 40; ++k) {
    for (auto& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    env->step(act.data(), obs.data(), r);
    const double level = env->simulator().state().propeller_level;
    EXPECT_EQ(r.reward, waypoint_reward(env->task().reward, d_prev, r.info.distance_m, 125.0, level).reward);
    // the observation carries the same distance: 2 d / D_max - 1
    EXPECT_NEAR(obs[0], std::min(1.0, 2.0 * r.info.distance_m / 125.0 - 1.0), 1e-6);
    d_prev = r.info.distance_m;
    if (r.terminated || r.truncated) break;
  }
}

TEST(WaypointEnv, TruncatedOnStepThreeHundredWhenNothingHappens) {
  auto env = make_env("Eboat63-v0");
  ResetOptions calm;
  calm.wind_speed_mps = 0.0;
  const Episode ep = run_episode(*env, 1, [](const float*, float* a) { a[0] = -1, a[1] = 0, a[2] = 0; }, calm);
  EXPECT_EQ(ep.rewards.size(), 300u);
  EXPECT_TRUE(ep.last.truncated);
  EXPECT_FALSE(ep.last.terminated);
  EXPECT_TRUE(ep.last.info.episode_end);
  EXPECT_EQ(ep.last.info.episode_length, 300);
  EXPECT_NEAR(ep.last.info.distance_m, 100.0, 0.5);
}

TEST(WaypointEnv, MotoringAwayEndsBeyondDmaxWithMinusOne) {
  auto env = make_env("Eboat63-v0");
  ResetOptions o;
  o.wind_speed_mps = 0.0;
  o.heading_rad = kPi;  // stern to the waypoint
  const Episode ep = run_episode(*env, 1, [](const float*, float* a) { a[0] = -1, a[1] = 0, a[2] = 1; }, o);
  EXPECT_TRUE(ep.last.terminated);
  EXPECT_FALSE(ep.last.truncated);
  EXPECT_EQ(ep.last.reward, -1.0);
  EXPECT_FALSE(ep.last.info.is_success);
  EXPECT_GT(ep.last.info.distance_m, 125.0);
  EXPECT_LT(ep.rewards.size(), 10u);  // 25 m at ~3.5 m/s
  double sum = 0.0;
  for (double r : ep.rewards) sum += r;
  EXPECT_DOUBLE_EQ(ep.last.info.episode_return, sum);
}

TEST(WaypointEnv, OracleReachesTheWaypointInMostEpisodes) {
  auto env = make_env("Eboat63-v0");
  int success = 0;
  double total = 0.0;
  const int n = 40;
  for (int seed = 0; seed < n; ++seed) {
    const Episode ep = run_episode(*env, seed, [](const float* o, float* a) { testing::oracle_action(o, a, true); });
    success += ep.last.info.is_success;
    if (ep.last.info.is_success) {
      EXPECT_EQ(ep.last.reward, 1.0);
      EXPECT_TRUE(ep.last.terminated);
    }
    total += ep.last.info.episode_return;
  }
  EXPECT_GE(success, n * 9 / 10);
  EXPECT_GT(total / n, 0.9);  // +1 at the goal plus (propeller-cut) progress: at most 1.076
}

TEST(WaypointEnv, BadActionsAreRejected) {
  auto env = make_env("Eboat63-v0");
  std::vector<float> obs(5);
  EnvInfo info;
  StepResult r;
  const float ok[3] = {0, 0, 0};
  EXPECT_THROW(env->step(ok, obs.data(), r), std::logic_error);  // before reset
  env->reset(0, {}, obs.data(), info);
  const float nan[3] = {0, std::nanf(""), 0};
  EXPECT_THROW(env->step(nan, obs.data(), r), std::invalid_argument);
  const float inf[3] = {INFINITY, 0, 0};
  EXPECT_THROW(env->step(inf, obs.data(), r), std::invalid_argument);
  EXPECT_EQ(env->steps(), 0);  // nothing moved
  env->step(ok, obs.data(), r);
  EXPECT_EQ(env->steps(), 1);
}

TEST(WaypointEnv, StepAfterTheEpisodeEndedNeedsAReset) {
  auto env = make_env("Eboat63-v0", "{max_episode_steps: 2}");
  std::vector<float> obs(5);
  EnvInfo info;
  StepResult r;
  const float a[3] = {0, 0, 0};
  env->reset(0, {}, obs.data(), info);
  env->step(a, obs.data(), r);
  env->step(a, obs.data(), r);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(env->running());
  EXPECT_THROW(env->step(a, obs.data(), r), std::logic_error);
}

// step_group batches the envs' physics four boats at a time; each env gets
// the bits it gets from step() alone, whatever its neighbours and episode
// phase (groups of 4 + 2, envs ending at different steps, then reset).
TEST(WaypointEnv, StepGroupGivesEachEnvTheBitsOfStepAlone) {
  constexpr int kEnvs = 6;
  std::vector<std::unique_ptr<WaypointEnv>> grouped, alone;
  for (int i = 0; i < kEnvs; ++i) {
    grouped.push_back(make_env("Eboat63-v0"));
    alone.push_back(make_env("Eboat63-v0"));
  }
  std::vector<float> og(kEnvs * 5), oa(kEnvs * 5), act(kEnvs * 3);
  EnvInfo info;
  for (int i = 0; i < kEnvs; ++i) {
    grouped[i]->reset(100 + i, {}, og.data() + 5 * i, info);
    alone[i]->reset(100 + i, {}, oa.data() + 5 * i, info);
  }
  Rng rng(5);
  int ends = 0;
  for (int k = 0; k < 80; ++k) {
    for (float& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    std::vector<WaypointEnv*> envs;
    std::vector<const float*> acts;
    std::vector<float*> obs;
    for (int i = 0; i < kEnvs; ++i) {
      if (!grouped[i]->running()) {  // ended: both restart from their streams
        grouped[i]->reset(std::nullopt, {}, og.data() + 5 * i, info);
        alone[i]->reset(std::nullopt, {}, oa.data() + 5 * i, info);
      }
      envs.push_back(grouped[i].get());
      acts.push_back(act.data() + 3 * i);
      obs.push_back(og.data() + 5 * i);
    }
    std::vector<StepResult> rg(kEnvs);
    WaypointEnv::step_group(envs, acts.data(), obs.data(), rg.data());
    for (int i = 0; i < kEnvs; ++i) {
      StepResult ra;
      alone[i]->step(act.data() + 3 * i, oa.data() + 5 * i, ra);
      ASSERT_EQ(rg[i].reward, ra.reward) << "env " << i << " step " << k;
      ASSERT_EQ(rg[i].terminated, ra.terminated);
      ASSERT_EQ(rg[i].truncated, ra.truncated);
      ends += rg[i].terminated || rg[i].truncated;
      const BoatState& a = grouped[i]->simulator().state();
      const BoatState& b = alone[i]->simulator().state();
      ASSERT_EQ(a.eta, b.eta) << "env " << i << " step " << k;
      ASSERT_EQ(a.nu, b.nu);
      ASSERT_EQ(a.boom_rad, b.boom_rad);
    }
    ASSERT_EQ(std::memcmp(og.data(), oa.data(), og.size() * sizeof(float)), 0) << "step " << k;
  }
  EXPECT_GE(ends, 3);  // episodes ended and restarted along the way
}

// A hurricane (1000 m/s) blows the physics apart: the core flags the state,
// the env ends the episode with -1 and a zero observation, and a reset sails
// again. In a step group, the neighbours of the diverged boat are not touched.
TEST(WaypointEnv, ADivergedPhysicsEndsTheEpisodeWithMinusOne) {
  ResetOptions storm;
  storm.wind_speed_mps = 1000.0;
  auto env = make_env("Eboat63-v0");
  const Episode ep = run_episode(*env, 3, [](const float*, float* a) { a[0] = a[1] = a[2] = 0.0f; }, storm);
  EXPECT_TRUE(ep.last.terminated);
  EXPECT_FALSE(ep.last.truncated);
  EXPECT_TRUE(ep.last.info.physics_diverged);
  EXPECT_FALSE(ep.last.info.is_success);
  EXPECT_EQ(ep.last.reward, -1.0);
  EXPECT_LT(ep.rewards.size(), 5u);
  const std::size_t od = env->observation_space().dim();
  for (std::size_t i = ep.obs.size() - od; i < ep.obs.size(); ++i) EXPECT_EQ(ep.obs[i], 0.0f) << i;
  EXPECT_TRUE(env->simulator().state().diverged);
  const Episode calm = run_episode(*env, 3, random_policy(1));  // the same env, reset
  EXPECT_FALSE(calm.last.info.physics_diverged);
  EXPECT_GT(calm.rewards.size(), 5u);
  for (float x : calm.obs) EXPECT_TRUE(std::isfinite(x));

  constexpr int kEnvs = 4;  // one batched physics step; env 1 in the storm
  std::vector<std::unique_ptr<WaypointEnv>> grouped, alone;
  std::vector<float> og(kEnvs * od), oa(kEnvs * od), act(kEnvs * 3, 0.0f);
  EnvInfo info;
  for (int i = 0; i < kEnvs; ++i) {
    grouped.push_back(make_env("Eboat63-v0"));
    alone.push_back(make_env("Eboat63-v0"));
    grouped[i]->reset(10 + i, i == 1 ? storm : ResetOptions{}, og.data() + od * i, info);
    alone[i]->reset(10 + i, i == 1 ? storm : ResetOptions{}, oa.data() + od * i, info);
  }
  bool diverged = false;
  for (int k = 0; k < 5 && !diverged; ++k) {
    std::vector<WaypointEnv*> envs;
    std::vector<const float*> acts;
    std::vector<float*> obs;
    for (int i = 0; i < kEnvs; ++i) {
      envs.push_back(grouped[i].get());
      acts.push_back(act.data() + 3 * i);
      obs.push_back(og.data() + od * i);
    }
    std::vector<StepResult> rg(kEnvs);
    WaypointEnv::step_group(envs, acts.data(), obs.data(), rg.data());
    for (int i = 0; i < kEnvs; ++i) {
      StepResult ra;
      alone[i]->step(act.data() + 3 * i, oa.data() + od * i, ra);
      ASSERT_EQ(rg[i].reward, ra.reward) << "env " << i << " step " << k;
      ASSERT_EQ(rg[i].info.physics_diverged, ra.info.physics_diverged);
      ASSERT_EQ(grouped[i]->simulator().state().eta, alone[i]->simulator().state().eta);
      if (i != 1) {
        ASSERT_FALSE(rg[i].terminated || rg[i].info.physics_diverged) << "env " << i;
      }
    }
    ASSERT_EQ(std::memcmp(og.data(), oa.data(), og.size() * sizeof(float)), 0) << "step " << k;
    diverged = rg[1].info.physics_diverged;
  }
  EXPECT_TRUE(diverged);
}

TEST(WaypointEnv, Eboat53StartsHeadingAtTheWaypoint) {
  auto env = make_env("Eboat53-v0");
  std::vector<float> obs(5);
  EnvInfo info;
  env->reset(3, {}, obs.data(), info);
  EXPECT_EQ(info.heading0_rad, 0.0);
  EXPECT_NEAR(obs[0], 2.0 * 100.0 / 120.0 - 1.0, 1e-6);  // D_max = 1.2 D_0
  EXPECT_NEAR(obs[1], 0.0, 1e-6);
}

}  // namespace
}  // namespace brisa::rl
