#include "agents/torch/regression.h"

#include <gtest/gtest.h>

#include <ATen/CPUGeneratorImpl.h>

#include "agents/torch/nets.h"

namespace brisa::agents {
namespace {

// A teacher's actions as a function of the state, to be cloned by an MLP.
torch::Tensor teacher(const torch::Tensor& x) {
  return torch::stack({torch::clamp(1.5 * x.select(1, 0) - x.select(1, 1), -1.0, 1.0), 0.5 * torch::sin(3.0 * x.select(1, 1))}, 1);
}

TEST(FitMse, AnMlpClonesAFixedTeacherOnUnseenStates) {
  torch::manual_seed(3);
  auto gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const auto x = torch::rand({4000, 2}, gen) * 2.0 - 1.0;
  const auto held_out = torch::rand({500, 2}, gen) * 2.0 - 1.0;
  auto body = mlp_body(2, {32, 32}, "relu");
  torch::nn::Linear head(32, 2);
  const auto f = [&](const torch::Tensor& o) { return head(body->forward(o)); };
  std::vector<torch::Tensor> params = body->parameters();
  for (const auto& p : head->parameters()) params.push_back(p);
  double before;
  {
    torch::NoGradGuard g;
    before = torch::mse_loss(f(x), teacher(x)).item<double>();
  }
  const double after = fit_mse(params, f, x, teacher(x), {40, 128, 3e-3}, gen);
  EXPECT_LT(after, 2e-3);
  EXPECT_LT(after, before / 50);
  torch::NoGradGuard g;
  EXPECT_LT((f(held_out) - teacher(held_out)).abs().max().item<double>(), 0.15);
}

}  // namespace
}  // namespace brisa::agents
