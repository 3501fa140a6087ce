#include "rl/classic/pendulum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brisa::rl {

namespace {

double angle_normalize(double x) {
  const double two_pi = 2.0 * std::numbers::pi;
  return x - two_pi * std::floor((x + std::numbers::pi) / two_pi);
}

}  // namespace

void Pendulum::reset(std::uint64_t seed, float* obs) {
  rng_.reseed(seed);
  reset(obs);
}

void Pendulum::reset(float* obs) {
  theta_ = rng_.uniform(-std::numbers::pi, std::numbers::pi);
  theta_dot_ = rng_.uniform(-1.0, 1.0);
  steps_ = 0;
  write(obs);
}

void Pendulum::step(float torque, float* obs, float& reward, bool& terminated, bool& truncated) {
  const double u = std::clamp(static_cast<double>(torque), -kMaxTorque, kMaxTorque);
  const double th = angle_normalize(theta_);
  const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  // Gymnasium's semi-implicit Euler: speed first, then angle with the new speed.
  double new_theta_dot = theta_dot_ + (3.0 * kGravity / (2.0 * kLength) * std::sin(theta_) +
                                       3.0 / (kMass * kLength * kLength) * u) * kDt;
  new_theta_dot = std::clamp(new_theta_dot, -kMaxSpeed, kMaxSpeed);
  theta_ += new_theta_dot * kDt;
  theta_dot_ = new_theta_dot;
  ++steps_;
  reward = static_cast<float>(-cost);
  terminated = false;
  truncated = steps_ >= kMaxEpisodeSteps;
  write(obs);
}

void Pendulum::write(float* obs) const {
  obs[0] = static_cast<float>(std::cos(theta_));
  obs[1] = static_cast<float>(std::sin(theta_));
  obs[2] = static_cast<float>(theta_dot_);
}

}  // namespace brisa::rl
