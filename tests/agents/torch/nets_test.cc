#include "agents/torch/nets.h"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace brisa::agents {
namespace {

// log N(u; m, s) - log(1 - tanh(u)^2 + 1e-6), written out in double.
double squashed_by_hand(double m, double log_s, double u) {
  const double s = std::exp(log_s), z = (u - m) / s;
  const double t = std::tanh(u);
  return -0.5 * z * z - log_s - 0.5 * std::log(2 * std::numbers::pi) - std::log(1 - t * t + 1e-6);
}

TEST(Distributions, SquashedGaussianLogProbIsTheChangeOfVariables) {
  const auto mean = torch::tensor({{0.3, -1.2}, {0.0, 2.0}}, torch::kDouble);
  const auto log_std = torch::tensor({{-0.5, 0.1}, {0.0, -2.0}}, torch::kDouble);
  const auto u = torch::tensor({{0.1, -0.7}, {1.5, 2.1}}, torch::kDouble);
  const auto lp = squashed_log_prob(mean, log_std, u);
  for (int b = 0; b < 2; ++b) {
    double expected = 0.0;
    for (int k = 0; k < 2; ++k)
      expected += squashed_by_hand(mean[b][k].item<double>(), log_std[b][k].item<double>(), u[b][k].item<double>());
    EXPECT_NEAR(lp[b].item<double>(), expected, 1e-10);
  }
}

TEST(Distributions, SquashedDensityIntegratesToOneOverTheActionInterval) {
  // p(a) = N(atanh a) / (1 - a^2) on (-1, 1): the log-prob must integrate to ~1.
  const double m = 0.4, log_s = -0.3;
  double integral = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = -1.0 + (i + 0.5) * 2.0 / n;
    const double u = std::atanh(a);
    const auto lp = squashed_log_prob(torch::tensor({{m}}, torch::kDouble), torch::tensor({{log_s}}, torch::kDouble),
                                      torch::tensor({{u}}, torch::kDouble));
    integral += std::exp(lp.item<double>()) * 2.0 / n;
  }
  EXPECT_NEAR(integral, 1.0, 2e-3);
}

TEST(Distributions, GaussianAndCategoricalAgreeWithTheirFormulas) {
  const auto m = torch::tensor({{1.0, -1.0}}, torch::kDouble), ls = torch::tensor({0.2, -0.4}, torch::kDouble);
  const auto a = torch::tensor({{0.5, 0.0}}, torch::kDouble);
  double expected = 0.0;
  for (int k = 0; k < 2; ++k) {
    const double s = std::exp(ls[k].item<double>()), z = (a[0][k].item<double>() - m[0][k].item<double>()) / s;
    expected += -0.5 * z * z - std::log(s) - 0.5 * std::log(2 * std::numbers::pi);
  }
  EXPECT_NEAR(gaussian_log_prob(m, ls, a).item<double>(), expected, 1e-12);
  EXPECT_NEAR(gaussian_entropy(ls, 1).item<double>(), 1.0 + std::log(2 * std::numbers::pi) - 0.2, 1e-12);

  const auto logits = torch::tensor({{0.0, std::log(3.0)}}, torch::kDouble);  // p = 1/4, 3/4
  EXPECT_NEAR(categorical_log_prob(logits, torch::tensor({{1.0}})).item<double>(), std::log(0.75), 1e-12);
  EXPECT_NEAR(categorical_entropy(logits).item<double>(), -(0.25 * std::log(0.25) + 0.75 * std::log(0.75)), 1e-12);
}

TEST(ActorCritic, UsesOrthogonalInitAndTheRequestedShapes) {
  torch::manual_seed(0);
  ActionSpace box{false, 0, {-1, -1, -1}, {1, 1, 1}};
  ActorCritic net(5, box, std::vector<int>{32, 32}, std::vector<int>{16}, std::string("relu"), -0.5);
  const auto layers = linear_layers(net->pi_body);
  ASSERT_EQ(layers.size(), 2u);
  const auto w = layers[0]->weight;  // 32 x 5, orthogonal rows x gain sqrt 2: W^T W = 2 I (5 x 5)
  EXPECT_TRUE(torch::allclose(w.t().mm(w), 2.0 * torch::eye(5), 1e-4, 1e-4));
  EXPECT_EQ(net->value(torch::zeros({4, 5})).sizes(), (std::vector<std::int64_t>{4}));
  EXPECT_NEAR(net->log_std[0].item<double>(), -0.5, 1e-12);
  auto gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const auto [act, logp] = net->sample(torch::zeros({4, 5}), gen);
  EXPECT_EQ(act.sizes(), (std::vector<std::int64_t>{4, 3}));
  EXPECT_TRUE(torch::allclose(logp, net->evaluate(torch::zeros({4, 5}), act).first));
}

}  // namespace
}  // namespace brisa::agents
