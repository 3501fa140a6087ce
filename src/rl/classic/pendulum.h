// Pendulum-v1 with Gymnasium's equations, constants and limits (Gymnasium
// classic_control/pendulum.py): swing a pendulum up with torque in [-2, 2]
// N m; 200 steps of 0.05 s, never terminated. Used to validate SAC.
#pragma once

#include <cstdint>

#include "core/rng.h"

namespace brisa::rl {

class Pendulum {
 public:
  static constexpr int kObsDim = 3;  ///< [cos theta, sin theta, theta_dot]
  static constexpr int kMaxEpisodeSteps = 200;
  static constexpr double kMaxSpeed = 8.0, kMaxTorque = 2.0, kDt = 0.05;
  static constexpr double kGravity = 10.0, kMass = 1.0, kLength = 1.0;

  /// theta ~ U[-pi, pi), theta_dot ~ U[-1, 1).
  void reset(std::uint64_t seed, float* obs);
  void reset(float* obs);
  /// reward = -(theta^2 + 0.1 theta_dot^2 + 0.001 u^2), theta wrapped to [-pi, pi).
  void step(float torque, float* obs, float& reward, bool& terminated, bool& truncated);

  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }

 private:
  void write(float* obs) const;
  double theta_ = 0.0, theta_dot_ = 0.0;
  Rng rng_;
  int steps_ = 0;
};

}  // namespace brisa::rl
