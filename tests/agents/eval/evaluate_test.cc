// evaluate(): episode j seeded with seed + j, so the figures do not depend
// on how many envs and threads run them; the metrics and the wind sectors.
#include "agents/eval/evaluate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "agents/pid/pid_policy.h"
#include "core/units.h"
#include "rl/registry.h"
#include "rl/waypoint_env.h"

namespace brisa::agents {
namespace {

// Full rudder and sheet out, forever: a policy that never arrives.
class Circler : public Policy {
 public:
  explicit Circler(int act_dim) : act_dim_(act_dim) {}
  std::string name() const override { return "circler"; }
  void act(const float*, int n, float* actions) override {
    for (int i = 0; i < n * act_dim_; ++i) actions[i] = 1.0f;
  }

 private:
  int act_dim_;
};

void expect_same(const EvalResult& a, const EvalResult& b) {
  EXPECT_EQ(a.success_rate, b.success_rate);
  EXPECT_EQ(a.mean_return, b.mean_return);
  EXPECT_EQ(a.mean_length, b.mean_length);
  EXPECT_EQ(a.median_length, b.median_length);
  EXPECT_EQ(a.propeller_usage, b.propeller_usage);
  ASSERT_EQ(a.per_episode.size(), b.per_episode.size());
  for (std::size_t j = 0; j < a.per_episode.size(); ++j) {
    EXPECT_EQ(a.per_episode[j].episode_return, b.per_episode[j].episode_return) << j;
    EXPECT_EQ(a.per_episode[j].length, b.per_episode[j].length) << j;
  }
  for (int s = 0; s < kWindSectors; ++s) {
    EXPECT_EQ(a.sectors[s].episodes, b.sectors[s].episodes);
    EXPECT_EQ(a.sectors[s].successes, b.sectors[s].successes);
  }
}

TEST(Evaluate, SameSeedSameFiguresForAnyNumberOfThreadsAndEnvs) {
  const auto task = rl::load_task_spec("Eboat63-v0");
  PidPolicy p1(*task), p2(*task), p3(*task);
  const EvalResult a = evaluate(task, p1, EvalOptions{12, 42, 1, 1});
  const EvalResult b = evaluate(task, p2, EvalOptions{12, 42, 2, 5});
  const EvalResult c = evaluate(task, p3, EvalOptions{12, 42, 3, 0});
  expect_same(a, b);
  expect_same(a, c);
  EXPECT_EQ(a.episodes, 12);
  EXPECT_EQ(a.seed, 42u);
  EXPECT_EQ(a.env, "Eboat63-v0");
  EXPECT_EQ(a.policy, "pid");
  EXPECT_EQ(b.num_envs, 5);
  EXPECT_EQ(b.num_threads, 2);
  // another seed: other episodes
  PidPolicy p4(*task);
  const EvalResult d = evaluate(task, p4, 12, 43, 2);
  EXPECT_NE(a.mean_return, d.mean_return);
  EXPECT_EQ(d.per_episode[0].seed, 43u);
}

TEST(Evaluate, EpisodeJIsTheEnvResetWithSeedPlusJ) {
  const auto task = rl::load_task_spec("Eboat62-v0");
  Circler circler(2);
  const EvalResult r = evaluate(task, circler, EvalOptions{5, 1000, 2, 2});
  rl::WaypointEnv env(task, rl::task_boat(*task));
  std::vector<float> obs(5);
  for (int j = 0; j < 5; ++j) {
    rl::EnvInfo info;
    env.reset(1000 + j, rl::ResetOptions{}, obs.data(), info);
    const EpisodeResult& e = r.per_episode[j];
    EXPECT_EQ(e.seed, 1000u + j);
    EXPECT_EQ(e.wind_from_rad, info.wind_from_rad);
    EXPECT_EQ(e.wind_speed_mps, info.wind_speed_mps);
    EXPECT_EQ(e.heading0_rad, info.heading0_rad);
    // the waypoint is due north of the start: the sector angle is |wind from|
    EXPECT_NEAR(e.wind_off_waypoint_rad, std::abs(wrap_pi(info.wind_from_rad)), 1e-12);
    EXPECT_EQ(e.sector, wind_sector(e.wind_off_waypoint_rad));
    EXPECT_FALSE(e.success);
  }
}

TEST(Evaluate, MetricsOfAPolicyThatNeverArrives) {
  const auto task = rl::load_task_spec("Eboat63-v0");
  Circler circler(3);  // propeller at +5 all the time
  const EvalResult r = evaluate(task, circler, EvalOptions{4, 7, 1, 0});
  EXPECT_EQ(r.success_rate, 0.0);
  EXPECT_EQ(r.propeller_usage, 1.0);
  int episodes = 0;
  double sum_len = 0.0;
  for (const auto& s : r.sectors) episodes += s.episodes;
  for (const auto& e : r.per_episode) {
    sum_len += e.length;
    EXPECT_EQ(e.propeller_steps, e.length);
    EXPECT_LE(e.length, task->max_episode_steps);
  }
  EXPECT_EQ(episodes, 4);
  EXPECT_DOUBLE_EQ(r.mean_length, sum_len / 4);
}

TEST(Evaluate, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  const auto task = rl::load_task_spec("Eboat62-v0");
  PidPolicy pid(*task);
  const EvalResult r = evaluate(task, pid, EvalOptions{4, 1000000, 1, 0});
  std::vector<int> l;
  for (const auto& e : r.per_episode) l.push_back(e.length);
  std::sort(l.begin(), l.end());
  EXPECT_DOUBLE_EQ(r.median_length, 0.5 * (l[1] + l[2]));
}

TEST(Evaluate, WindSectorsSplitTheAngleOffTheWaypoint) {
  const struct {
    double deg;
    WindSector s;
  } cases[] = {{0, WindSector::upwind},   {44.99, WindSector::upwind},  {45, WindSector::close},
               {79.99, WindSector::close}, {80, WindSector::beam},       {109.99, WindSector::beam},
               {110, WindSector::broad},   {149.99, WindSector::broad},  {150, WindSector::downwind},
               {180, WindSector::downwind}, {-30, WindSector::upwind},   {-120, WindSector::broad}};
  for (const auto& c : cases) EXPECT_EQ(wind_sector(deg2rad(c.deg)), c.s) << c.deg;
  // a boundary reached by subtraction, as evaluate() gets it: the wind from 090
  // and a waypoint placed at bearing -60 deg are 150 deg apart (downwind)
  const double bearing = std::atan2(100.0 * std::sin(deg2rad(-60.0)), 100.0 * std::cos(deg2rad(-60.0)));
  const double off = std::abs(wrap_pi(deg2rad(90.0) - bearing));
  EXPECT_NE(rad2deg(off), 150.0);  // rounding puts it off the boundary
  EXPECT_EQ(wind_sector(off), WindSector::downwind);
  EXPECT_EQ(wind_sector(deg2rad(150.0) - 1e-15), WindSector::downwind);
  EXPECT_EQ(wind_sector(deg2rad(149.999)), WindSector::broad);
  EXPECT_EQ(wind_sector(2.0 * kPi), WindSector::upwind);  // wrapped: 360 deg is 0
  EXPECT_EQ(wind_sector(deg2rad(-240.0)), WindSector::broad);  // 120 deg the other way
  EXPECT_STREQ(sector_name(WindSector::upwind), "upwind");
  EXPECT_STREQ(sector_name(WindSector::downwind), "downwind");
}

TEST(Evaluate, RejectsNoEpisodesAndNonFiniteActions) {
  const auto task = rl::load_task_spec("Eboat62-v0");
  PidPolicy pid(*task);
  EXPECT_THROW(evaluate(task, pid, EvalOptions{0, 1, 1, 0}), std::invalid_argument);
  class Nan : public Policy {
   public:
    std::string name() const override { return "nan"; }
    void act(const float*, int n, float* a) override {
      for (int i = 0; i < 2 * n; ++i) a[i] = std::nanf("");
    }
  } nan;
  EXPECT_THROW(evaluate(task, nan, EvalOptions{2, 1, 1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace brisa::agents
