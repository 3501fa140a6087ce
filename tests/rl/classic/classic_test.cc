#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rl/classic/cartpole.h"
#include "rl/classic/pendulum.h"

namespace brisa::rl {
namespace {

TEST(CartPole, OneStepFollowsGymnasiumsEquations) {
  CartPole env;
  float obs[4];
  env.reset(3, obs);
  const auto s = env.state();
  float r;
  bool term, trunc;
  env.step(1, obs, r, term, trunc);
  // By hand from Gymnasium's cartpole.py with force +10 N.
  const double total = 1.1, pml = 0.05, c = std::cos(s[2]), sn = std::sin(s[2]);
  const double temp = (10.0 + pml * s[3] * s[3] * sn) / total;
  const double th_acc = (9.8 * sn - c * temp) / (0.5 * (4.0 / 3.0 - 0.1 * c * c / total));
  const double x_acc = temp - pml * th_acc * c / total;
  EXPECT_NEAR(obs[0], s[0] + 0.02 * s[1], 1e-6);
  EXPECT_NEAR(obs[1], s[1] + 0.02 * x_acc, 1e-6);
  EXPECT_NEAR(obs[2], s[2] + 0.02 * s[3], 1e-6);
  EXPECT_NEAR(obs[3], s[3] + 0.02 * th_acc, 1e-6);
  EXPECT_FLOAT_EQ(r, 1.0f);
  EXPECT_FALSE(term);
  for (double v : s) EXPECT_LE(std::abs(v), 0.05);
}

TEST(CartPole, FallsOverAndTerminatesOrTruncatesAt500) {
  CartPole env;
  float obs[4], r;
  bool term = false, trunc = false;
  env.reset(1, obs);
  int steps = 0;
  while (!term && !trunc) env.step(1, obs, r, term, trunc), ++steps;  // always push right: falls
  EXPECT_TRUE(term);
  EXPECT_LT(steps, 100);
  EXPECT_TRUE(std::abs(obs[2]) > CartPole::kThetaLimit || std::abs(obs[0]) > CartPole::kXLimit);
  // A hand-made balancing rule keeps it up to the time limit.
  env.reset(2, obs);
  term = trunc = false;
  steps = 0;
  while (!term && !trunc) env.step(obs[2] + 0.5 * obs[3] + 0.01 * obs[0] + 0.1 * obs[1] > 0 ? 1 : 0, obs, r, term, trunc), ++steps;
  EXPECT_TRUE(trunc);
  EXPECT_FALSE(term);
  EXPECT_EQ(steps, CartPole::kMaxEpisodeSteps);
}

TEST(Pendulum, OneStepFollowsGymnasiumsEquations) {
  Pendulum env;
  float obs[3], r;
  bool term, trunc;
  env.reset(5, obs);
  const double th = env.theta(), thd = env.theta_dot();
  EXPECT_NEAR(obs[0], std::cos(th), 1e-6);
  env.step(3.0f, obs, r, term, trunc);  // clipped to 2
  const double new_thd = thd + (3.0 * 10.0 / 2.0 * std::sin(th) + 3.0 * 2.0) * 0.05;
  double th_n = std::fmod(th + std::numbers::pi, 2 * std::numbers::pi);
  if (th_n < 0) th_n += 2 * std::numbers::pi;
  th_n -= std::numbers::pi;
  EXPECT_NEAR(env.theta_dot(), std::clamp(new_thd, -8.0, 8.0), 1e-12);
  EXPECT_NEAR(env.theta(), th + std::clamp(new_thd, -8.0, 8.0) * 0.05, 1e-12);
  EXPECT_NEAR(r, -(th_n * th_n + 0.1 * thd * thd + 0.001 * 4.0), 1e-5);
  EXPECT_FALSE(term);
  int steps = 1;
  while (!trunc) env.step(0.0f, obs, r, term, trunc), ++steps;
  EXPECT_EQ(steps, Pendulum::kMaxEpisodeSteps);
  EXPECT_FALSE(term);
}

}  // namespace
}  // namespace brisa::rl
