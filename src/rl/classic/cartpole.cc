#include "rl/classic/cartpole.h"

#include <cmath>

namespace brisa::rl {

void CartPole::reset(std::uint64_t seed, float* obs) {
  rng_.reseed(seed);
  reset(obs);
}

void CartPole::reset(float* obs) {
  for (double& v : x_) v = rng_.uniform(-0.05, 0.05);
  steps_ = 0;
  write(obs);
}

void CartPole::step(int action, float* obs, float& reward, bool& terminated, bool& truncated) {
  constexpr double total_mass = kMassCart + kMassPole;
  constexpr double polemass_length = kMassPole * kHalfLength;
  auto& [x, x_dot, theta, theta_dot] = x_;
  const double force = action == 1 ? kForceMag : -kForceMag;
  const double c = std::cos(theta), s = std::sin(theta);
  // The cart-pole equations of Barto et al. (1983) as Gymnasium writes them.
  const double temp = (force + polemass_length * theta_dot * theta_dot * s) / total_mass;
  const double theta_acc =
      (kGravity * s - c * temp) / (kHalfLength * (4.0 / 3.0 - kMassPole * c * c / total_mass));
  const double x_acc = temp - polemass_length * theta_acc * c / total_mass;
  x += kTau * x_dot;  // explicit Euler, Gymnasium's default "euler" integrator
  x_dot += kTau * x_acc;
  theta += kTau * theta_dot;
  theta_dot += kTau * theta_acc;
  ++steps_;
  terminated = x < -kXLimit || x > kXLimit || theta < -kThetaLimit || theta > kThetaLimit;
  truncated = !terminated && steps_ >= kMaxEpisodeSteps;
  reward = 1.0f;
  write(obs);
}

void CartPole::write(float* obs) const {
  for (int i = 0; i < kObsDim; ++i) obs[i] = static_cast<float>(x_[static_cast<std::size_t>(i)]);
}

}  // namespace brisa::rl
