// Observation normalisation (Stable-Baselines3's VecNormalize for
// observations): running mean and variance over every observation seen
// (Chan et al. 1979 parallel update), x -> clip((x - mean) / sqrt(var + eps),
// -clip, clip). Baked into the exported policy.
#pragma once

#include <vector>

namespace brisa::agents {

struct RunningNorm {
  std::vector<double> mean, var;
  double count = 1e-4;
  double clip = 10.0, epsilon = 1e-8;

  RunningNorm() = default;
  explicit RunningNorm(int dim) : mean(static_cast<std::size_t>(dim), 0.0), var(static_cast<std::size_t>(dim), 1.0) {}
  int dim() const { return static_cast<int>(mean.size()); }
  /// Adds n rows of x [n x dim].
  void update(const float* x, int n);
  /// out = normalised x, n rows (out may equal x).
  void apply(const float* x, int n, float* out) const;
};

}  // namespace brisa::agents
