#include "agents/torch/nets.h"

#include <dlfcn.h>

#include <cmath>
#include <numbers>

namespace brisa::agents {

void use_one_compute_thread() {
  torch::set_num_threads(1);
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(1);
}

torch::nn::Sequential mlp_body(int in, const std::vector<int>& hidden, const std::string& activation) {
  torch::nn::Sequential s;
  int n = in;
  for (int h : hidden) {
    s->push_back(torch::nn::Linear(n, h));
    if (activation == "relu") s->push_back(torch::nn::ReLU());
    else s->push_back(torch::nn::Tanh());
    n = h;
  }
  return s;
}

std::vector<int> hidden_layers(const std::vector<double>& widths, std::vector<int> fallback) {
  if (widths.empty()) return fallback;
  return std::vector<int>(widths.begin(), widths.end());
}

double parameter_fingerprint(const std::vector<torch::Tensor>& params) {
  torch::NoGradGuard g;
  double s = 0.0;
  for (const auto& p : params) {
    const auto index = torch::arange(p.numel(), torch::kDouble).view(p.sizes());
    s += (p.to(torch::kDouble) * (index + 1.0).cos()).sum().item<double>();
  }
  return s;
}

std::vector<torch::nn::Linear> linear_layers(const torch::nn::Sequential& body) {
  std::vector<torch::nn::Linear> out;
  for (const auto& m : body->children())
    if (auto l = std::dynamic_pointer_cast<torch::nn::LinearImpl>(m)) out.emplace_back(l);
  return out;
}

namespace {

int out_width(int in, const std::vector<int>& hidden) { return hidden.empty() ? in : hidden.back(); }

void orthogonal(torch::nn::Linear& l, double gain) {
  torch::NoGradGuard g;
  torch::nn::init::orthogonal_(l->weight, gain);
  l->bias.zero_();
}

}  // namespace

torch::Tensor gaussian_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std, const torch::Tensor& a) {
  const auto z = (a - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - 0.5 * std::log(2.0 * std::numbers::pi)).sum(-1);
}

torch::Tensor gaussian_entropy(const torch::Tensor& log_std, std::int64_t batch) {
  const auto h = (0.5 + 0.5 * std::log(2.0 * std::numbers::pi) + log_std).sum(-1);
  return h.expand({batch});
}

torch::Tensor categorical_log_prob(const torch::Tensor& logits, const torch::Tensor& a) {
  return torch::log_softmax(logits, -1).gather(-1, a.to(torch::kLong).view({-1, 1})).squeeze(-1);
}

torch::Tensor categorical_entropy(const torch::Tensor& logits) {
  const auto logp = torch::log_softmax(logits, -1);
  return -(logp.exp() * logp).sum(-1);
}

torch::Tensor squashed_log_prob(const torch::Tensor& mean, const torch::Tensor& log_std, const torch::Tensor& u) {
  const auto t = torch::tanh(u);
  return gaussian_log_prob(mean, log_std, u) - torch::log(1.0 - t * t + 1e-6).sum(-1);
}

ActorCriticImpl::ActorCriticImpl(int obs_dim, const ActionSpace& space, const std::vector<int>& pi,
                                 const std::vector<int>& vf, const std::string& activation, double log_std_init)
    : discrete(space.discrete) {
  pi_body = register_module("pi_body", mlp_body(obs_dim, pi, activation));
  vf_body = register_module("vf_body", mlp_body(obs_dim, vf, activation));
  const int k = discrete ? space.n : space.dim();
  action_net = register_module("action_net", torch::nn::Linear(out_width(obs_dim, pi), k));
  value_net = register_module("value_net", torch::nn::Linear(out_width(obs_dim, vf), 1));
  if (!discrete) log_std = register_parameter("log_std", torch::full({k}, log_std_init));
  for (auto& l : linear_layers(pi_body)) orthogonal(l, std::sqrt(2.0));
  for (auto& l : linear_layers(vf_body)) orthogonal(l, std::sqrt(2.0));
  orthogonal(action_net, 0.01);
  orthogonal(value_net, 1.0);
}

torch::Tensor ActorCriticImpl::action_head(const torch::Tensor& obs) { return action_net(pi_body->forward(obs)); }

torch::Tensor ActorCriticImpl::value(const torch::Tensor& obs) { return value_net(vf_body->forward(obs)).squeeze(-1); }

std::pair<torch::Tensor, torch::Tensor> ActorCriticImpl::sample(const torch::Tensor& obs, torch::Generator& gen) {
  const auto head = action_head(obs);
  if (discrete) {
    const auto a = torch::multinomial(torch::softmax(head, -1), 1, false, gen).to(torch::kFloat);
    return {a, categorical_log_prob(head, a)};
  }
  const auto a = head + torch::exp(log_std) * torch::randn(head.sizes(), gen, head.options());
  return {a, gaussian_log_prob(head, log_std, a)};
}

std::pair<torch::Tensor, torch::Tensor> ActorCriticImpl::evaluate(const torch::Tensor& obs,
                                                                  const torch::Tensor& actions) {
  const auto head = action_head(obs);
  if (discrete) return {categorical_log_prob(head, actions), categorical_entropy(head)};
  return {gaussian_log_prob(head, log_std, actions), gaussian_entropy(log_std, obs.size(0))};
}

SquashedActorImpl::SquashedActorImpl(int obs_dim, int act_dim, const std::vector<int>& hidden,
                                     const std::string& activation) {
  body = register_module("body", mlp_body(obs_dim, hidden, activation));
  mu = register_module("mu", torch::nn::Linear(out_width(obs_dim, hidden), act_dim));
  log_std = register_module("log_std", torch::nn::Linear(out_width(obs_dim, hidden), act_dim));
}

std::pair<torch::Tensor, torch::Tensor> SquashedActorImpl::mean_log_std(const torch::Tensor& obs) {
  const auto h = body->forward(obs);
  return {mu(h), torch::clamp(log_std(h), -20.0, 2.0)};
}

std::pair<torch::Tensor, torch::Tensor> SquashedActorImpl::sample(const torch::Tensor& obs, torch::Generator& gen) {
  const auto [m, ls] = mean_log_std(obs);
  const auto u = m + torch::exp(ls) * torch::randn(m.sizes(), gen, m.options());
  return {torch::tanh(u), squashed_log_prob(m, ls, u)};
}

QNetImpl::QNetImpl(int obs_dim, int act_dim, const std::vector<int>& hidden, const std::string& activation) {
  body = register_module("body", mlp_body(obs_dim + act_dim, hidden, activation));
  head = register_module("head", torch::nn::Linear(out_width(obs_dim + act_dim, hidden), 1));
}

torch::Tensor QNetImpl::forward(const torch::Tensor& obs, const torch::Tensor& action) {
  return head(body->forward(torch::cat({obs, action}, -1))).squeeze(-1);
}

torch::Tensor view_rows(const float* data, std::int64_t rows, std::int64_t cols) {
  return torch::from_blob(const_cast<float*>(data), {rows, cols}, torch::kFloat);
}

void copy_out(const torch::Tensor& t, float* out) {
  const auto c = t.contiguous().to(torch::kFloat);
  std::memcpy(out, c.data_ptr<float>(), static_cast<std::size_t>(c.numel()) * sizeof(float));
}

}  // namespace brisa::agents
