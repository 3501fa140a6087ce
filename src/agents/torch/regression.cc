#include "agents/torch/regression.h"

#include <algorithm>

namespace brisa::agents {

double fit_mse(const std::vector<torch::Tensor>& params, const std::function<torch::Tensor(const torch::Tensor&)>& f,
               const torch::Tensor& x, const torch::Tensor& y, const FitOptions& o, torch::Generator& gen) {
  torch::optim::Adam opt(params, torch::optim::AdamOptions(o.learning_rate));
  const std::int64_t rows = x.size(0);
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    const auto perm = torch::randperm(rows, gen, torch::kLong);
    for (std::int64_t start = 0; start < rows; start += o.batch_size) {
      const auto idx = perm.slice(0, start, std::min(rows, start + o.batch_size));
      const auto loss = torch::mse_loss(f(x.index_select(0, idx)), y.index_select(0, idx));
      opt.zero_grad();
      loss.backward();
      opt.step();
    }
  }
  torch::NoGradGuard g;
  return torch::mse_loss(f(x), y).item<double>();
}

}  // namespace brisa::agents
