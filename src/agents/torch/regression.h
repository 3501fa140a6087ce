// The supervised fits of PPO's warm start (docs/training.md): minibatch
// Adam on the mean squared error between a network's output and targets.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <vector>

namespace brisa::agents {

struct FitOptions {
  int epochs = 10;
  int batch_size = 256;
  double learning_rate = 1e-3;
};

/// Fits f(x) to y ([rows x k] both, or [rows] both) by minibatch Adam over
/// `params` (a fresh optimiser), rows shuffled by `gen` each epoch. Returns
/// the MSE over all rows after the last epoch.
double fit_mse(const std::vector<torch::Tensor>& params, const std::function<torch::Tensor(const torch::Tensor&)>& f,
               const torch::Tensor& x, const torch::Tensor& y, const FitOptions& o, torch::Generator& gen);

}  // namespace brisa::agents
