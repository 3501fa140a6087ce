// CartPole-v1 with Gymnasium's equations, constants and limits (Barto,
// Sutton & Anderson 1983; Gymnasium classic_control/cartpole.py): a pole on
// a cart, force +-10 N, explicit Euler at tau = 0.02 s. Used to validate the
// trainers against published Stable-Baselines3 results (docs/agents.md).
#pragma once

#include <array>
#include <cstdint>

#include "core/rng.h"

namespace brisa::rl {

class CartPole {
 public:
  static constexpr int kObsDim = 4;           ///< [x, x_dot, theta, theta_dot]
  static constexpr int kActions = 2;          ///< 0 = push left, 1 = push right
  static constexpr int kMaxEpisodeSteps = 500;
  static constexpr double kGravity = 9.8, kMassCart = 1.0, kMassPole = 0.1, kHalfLength = 0.5;
  static constexpr double kForceMag = 10.0, kTau = 0.02;
  static constexpr double kThetaLimit = 12.0 * 2.0 * 3.14159265358979323846 / 360.0;  ///< [rad]
  static constexpr double kXLimit = 2.4;  ///< [m]

  /// State drawn uniformly in [-0.05, 0.05]^4.
  void reset(std::uint64_t seed, float* obs);
  void reset(float* obs);  ///< continues the RNG
  /// Reward 1 on every step, including the terminating one.
  void step(int action, float* obs, float& reward, bool& terminated, bool& truncated);

  const std::array<double, 4>& state() const { return x_; }

 private:
  void write(float* obs) const;
  std::array<double, 4> x_{};
  Rng rng_;
  int steps_ = 0;
};

}  // namespace brisa::rl
