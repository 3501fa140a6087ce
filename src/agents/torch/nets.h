// Networks and action distributions of the trainers (libtorch), shaped like
// Stable-Baselines3's MlpPolicy: MLP bodies, PPO's actor-critic (diagonal
// Gaussian with a state-independent log std, or categorical), SAC's
// squashed-Gaussian actor and twin Q critics. Only agents/ includes torch.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "agents/common/train_env.h"

namespace brisa::agents {

/// One intra-op thread for torch and for OpenBLAS (found at run time, when
/// libblas is OpenBLAS): at these sizes more threads only spin (docs/performance.md).
void use_one_compute_thread();

/// Hidden layer widths of a preset (`net.pi` / `net.critic`), or `fallback` when none are given.
std::vector<int> hidden_layers(const std::vector<double>& widths, std::vector<int> fallback);

/// A fingerprint of parameter values (sum of each value times cos of its
/// index + 1): equal for bit-identical parameters (tests of resume).
double parameter_fingerprint(const std::vector<torch::Tensor>& params);

/// Linear layers with an activation after each (hidden layers only).
torch::nn::Sequential mlp_body(int in, const std::vector<int>& hidden, const std::string& activation);

/// The Linear layers of a body, in order (for export and init).
std::vector<torch::nn::Linear> linear_layers(const torch::nn::Sequential& body);

// Diagonal Gaussian: log N(a; mu, sigma) summed over dims, and its entropy.
torch::Tensor gaussian_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std, const torch::Tensor& a);
torch::Tensor gaussian_entropy(const torch::Tensor& log_std, std::int64_t batch);
// Categorical over logits: log p(a) (a = indices as float [B, 1]) and entropy.
torch::Tensor categorical_log_prob(const torch::Tensor& logits, const torch::Tensor& a);
torch::Tensor categorical_entropy(const torch::Tensor& logits);
/// Squashed Gaussian (Haarnoja et al. 2018, App. C): a = tanh(u), u ~ N(mu,
/// sigma); log pi(a) = log N(u) - sum log(1 - tanh(u)^2 + 1e-6).
torch::Tensor squashed_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std, const torch::Tensor& u);

/// PPO's policy: separate actor and critic bodies (SB3 net_arch {pi, vf}),
/// orthogonal init (gain sqrt 2 hidden, 0.01 action head, 1 value head).
struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int obs_dim, const ActionSpace& space, const std::vector<int>& pi, const std::vector<int>& vf,
                  const std::string& activation, double log_std_init);
  /// Gaussian mean or categorical logits [B x k].
  torch::Tensor action_head(const torch::Tensor& obs);
  torch::Tensor value(const torch::Tensor& obs);  ///< [B]
  /// Samples actions [B x dim] with their log-probs [B].
  std::pair<torch::Tensor, torch::Tensor> sample(const torch::Tensor& obs, torch::Generator& gen);
  /// log-probs [B] and entropies [B] of given actions.
  std::pair<torch::Tensor, torch::Tensor> evaluate(const torch::Tensor& obs, const torch::Tensor& actions);

  bool discrete;
  torch::nn::Sequential pi_body{nullptr}, vf_body{nullptr};
  torch::nn::Linear action_net{nullptr}, value_net{nullptr};
  torch::Tensor log_std;  ///< Gaussian only
};
TORCH_MODULE(ActorCritic);

/// SAC's actor: body -> (mu, log std clamped to [-20, 2]), a = tanh(u).
struct SquashedActorImpl : torch::nn::Module {
  SquashedActorImpl(int obs_dim, int act_dim, const std::vector<int>& hidden, const std::string& activation);
  std::pair<torch::Tensor, torch::Tensor> mean_log_std(const torch::Tensor& obs);
  /// Actions in [-1, 1] [B x dim] and log-probs [B].
  std::pair<torch::Tensor, torch::Tensor> sample(const torch::Tensor& obs, torch::Generator& gen);
  torch::nn::Sequential body{nullptr};
  torch::nn::Linear mu{nullptr}, log_std{nullptr};
};
TORCH_MODULE(SquashedActor);

/// One Q network: body over [obs, action] -> 1.
struct QNetImpl : torch::nn::Module {
  QNetImpl(int obs_dim, int act_dim, const std::vector<int>& hidden, const std::string& activation);
  torch::Tensor forward(const torch::Tensor& obs, const torch::Tensor& action);  ///< [B]
  torch::nn::Sequential body{nullptr};
  torch::nn::Linear head{nullptr};
};
TORCH_MODULE(QNet);

/// A float32 [rows x cols] tensor viewing `data` (no copy; keep data alive).
torch::Tensor view_rows(const float* data, std::int64_t rows, std::int64_t cols);
/// Copies a tensor's float32 values into out.
void copy_out(const torch::Tensor& t, float* out);

}  // namespace brisa::agents
