// Box space: a float32 vector with per-component bounds (Gymnasium's Box).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace brisa::rl {

struct Box {
  std::vector<float> low, high;

  Box() = default;
  Box(std::size_t dim, float lo, float hi) : low(dim, lo), high(dim, hi) {}
  std::size_t dim() const { return low.size(); }
  /// Every component finite and within its bounds.
  bool contains(const float* x) const {
    for (std::size_t i = 0; i < dim(); ++i)
      if (!std::isfinite(x[i]) || x[i] < low[i] || x[i] > high[i]) return false;
    return true;
  }
};

}  // namespace brisa::rl
