#include "agents/common/teacher_rollout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace brisa::agents {
namespace {

// obs = [step of the episode]; reward 1 per step; terminates after `length`
// steps. Records the actions it is stepped with.
struct CountingEnv final : TrainEnv {
  std::vector<float>* executed;
  int length, t = 0;
  explicit CountingEnv(std::vector<float>* e, int len = 5) : executed(e), length(len) {}
  int obs_dim() const override { return 1; }
  ActionSpace action_space() const override { return {false, 0, {-1.0f}, {1.0f}}; }
  void reset(std::uint64_t, float* obs) override { obs[0] = static_cast<float>(t = 0); }
  EnvStepOut step(const float* a, float* obs) override {
    executed->push_back(a[0]);
    obs[0] = static_cast<float>(++t);
    return {1.0f, t == length, false, true};
  }
};

// a = 0.1 x obs; records the env of each episode it is told about.
struct TenthTeacher final : Policy {
  std::vector<int> begun;
  std::string name() const override { return "tenth"; }
  void begin_episode(int env) override { begun.push_back(env); }
  void act(const float* obs, int n, float* a) override {
    for (int i = 0; i < n; ++i) a[i] = 0.1f * obs[i];
  }
};

// n CountingEnvs at their first step, the buffers a rollout steps them with, and the teacher.
struct Fixture {
  explicit Fixture(int n)
      : env([this] { return std::make_unique<CountingEnv>(&executed); }, n, 1), obs(n), starts(n, 1) {
    env.reset(3, obs.data());
  }
  std::vector<float> executed;
  TrainVecEnv env;
  std::vector<float> obs;
  std::vector<std::uint8_t> starts;
  TenthTeacher teacher;
};

TEST(TeacherRollout, LabelsEveryStateWithTheTeachersActionAndTheDiscountedReturn) {
  Fixture f(1);
  auto& [executed, env, obs, starts, teacher] = f;
  int sunk = 0;
  TeacherRollout r(env, teacher, 0.0, 1, 0.5, [&](const EpisodeEnd& e) { sunk += e.success; });
  r.collect(7, obs.data(), starts.data());
  EXPECT_EQ(r.steps(), 7);
  EXPECT_EQ(r.episodes(), 1);
  EXPECT_EQ(sunk, 1);
  EXPECT_EQ(teacher.begun, (std::vector<int>{0, 0}));  // the first episode and the second
  EXPECT_EQ(starts[0], 0);      // two steps into the second episode
  EXPECT_FLOAT_EQ(obs[0], 2.0f);
  r.close_open_episodes();
  ASSERT_EQ(r.rows(), 7);
  const float want_obs[] = {0, 1, 2, 3, 4, 0, 1};
  const float want_ret[] = {1.9375f, 1.875f, 1.75f, 1.5f, 1.0f, 1.5f, 1.0f};  // sum 0.5^k; the open one cut at 2 steps
  for (int i = 0; i < 7; ++i) {
    EXPECT_FLOAT_EQ(r.observations()[i], want_obs[i]) << i;
    EXPECT_FLOAT_EQ(r.teacher_actions()[i], 0.1f * want_obs[i]) << i;
    EXPECT_FLOAT_EQ(executed[static_cast<std::size_t>(i)], 0.1f * want_obs[i]) << i;  // no noise, no driver
    EXPECT_FLOAT_EQ(r.returns()[i], want_ret[i]) << i;
  }
}

TEST(TeacherRollout, EachEnvsEpisodesHaveTheirOwnReturnsAndTeacherMemory) {
  std::vector<float> executed;
  int made = 0;  // env 0 ends after 2 steps, env 1 after 3
  TrainVecEnv env([&] { return std::make_unique<CountingEnv>(&executed, 2 + made++); }, 2, 1);
  std::vector<float> obs(2);
  std::vector<std::uint8_t> starts(2, 1);
  env.reset(3, obs.data());
  TenthTeacher teacher;
  TeacherRollout r(env, teacher, 0.0, 1, 0.5, {});
  r.collect(12, obs.data(), starts.data());
  EXPECT_EQ(r.episodes(), 5);
  EXPECT_EQ(std::count(teacher.begun.begin(), teacher.begun.end(), 0), 4);  // at the start and after 3 ends
  EXPECT_EQ(std::count(teacher.begun.begin(), teacher.begun.end(), 1), 3);
  EXPECT_EQ(starts, (std::vector<std::uint8_t>{1, 1}));  // both ended at the last step
  r.close_open_episodes();
  ASSERT_EQ(r.rows(), 12);  // row 2t + i: env i at vector step t
  const float want_obs[2][6] = {{0, 1, 0, 1, 0, 1}, {0, 1, 2, 0, 1, 2}};
  const float want_ret[2][6] = {{1.5f, 1, 1.5f, 1, 1.5f, 1}, {1.75f, 1.5f, 1, 1.75f, 1.5f, 1}};
  for (int t = 0; t < 6; ++t)
    for (int i = 0; i < 2; ++i) {
      EXPECT_FLOAT_EQ(r.observations()[2 * t + i], want_obs[i][t]) << t << " " << i;
      EXPECT_FLOAT_EQ(r.returns()[2 * t + i], want_ret[i][t]) << t << " " << i;
    }
}

TEST(TeacherRollout, ADriverSailsTheTeacherStillLabelsAndNoiseIsClippedToTheBox) {
  Fixture f(2);
  auto& [executed, env, obs, starts, teacher] = f;
  TeacherRollout r(env, teacher, 0.0, 1, 0.9, {});
  r.collect(4, obs.data(), starts.data(), [](const float*, int n, float* a) {
    for (int i = 0; i < n; ++i) a[i] = -0.5f;
  });
  EXPECT_EQ(r.steps(), 4);  // two vector steps of two envs
  for (float a : executed) EXPECT_FLOAT_EQ(a, -0.5f);
  for (int i = 0; i < r.rows(); ++i) EXPECT_FLOAT_EQ(r.teacher_actions()[i], 0.1f * r.observations()[i]);

  executed.clear();
  TeacherRollout noisy(env, teacher, 10.0, 2, 0.9, {});
  noisy.collect(200, obs.data(), starts.data());
  int at_bounds = 0;
  for (float a : executed) {
    EXPECT_LE(std::abs(a), 1.0f);
    at_bounds += std::abs(a) == 1.0f;
  }
  EXPECT_GT(at_bounds, 150);  // sigma 10: nearly all clipped
}

TEST(TeacherRollout, MakeTeacherKnowsThePidAndTheTasksItSails) {
  EXPECT_EQ(make_teacher("pid", "Eboat62-v0", "", 4)->name(), "pid");
  EXPECT_THROW(make_teacher("pid", "CartPole-v1", "", 1), std::invalid_argument);
  EXPECT_THROW(make_teacher("expert", "Eboat62-v0", "", 1), std::invalid_argument);
}

}  // namespace
}  // namespace brisa::agents
