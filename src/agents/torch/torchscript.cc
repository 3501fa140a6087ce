#include "agents/torch/torchscript.h"

#include <torch/script.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "agents/torch/nets.h"

namespace brisa::agents {

namespace {

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string script_source(const PolicyExport& e) {
  std::ostringstream s;
  s << "def forward(self, obs):\n    x = obs.float()\n";
  if (e.norm)
    s << "    x = torch.clamp((x - self.obs_mean) / torch.sqrt(self.obs_var + " << number(e.norm->epsilon) << "), "
      << number(-e.norm->clip) << ", " << number(e.norm->clip) << ")\n";
  const std::string act = e.activation == "relu" ? "torch.relu" : "torch.tanh";
  for (std::size_t i = 0; i < e.layers.size(); ++i) {
    const std::string lin = "torch.matmul(x, self.w" + std::to_string(i) + ".t()) + self.b" + std::to_string(i);
    s << "    x = " << (i + 1 < e.layers.size() ? act + "(" + lin + ")" : lin) << "\n";
  }
  switch (e.output) {
    case PolicyExport::Output::clip: s << "    return torch.max(torch.min(x, self.high), self.low)\n"; break;
    case PolicyExport::Output::tanh_scale:
      s << "    return self.low + (torch.tanh(x) + 1.0) * 0.5 * (self.high - self.low)\n";
      break;
    case PolicyExport::Output::argmax: s << "    return torch.argmax(x, dim=-1, keepdim=True).float()\n"; break;
  }
  return s.str();
}

class TorchScriptPolicy final : public Policy {
 public:
  TorchScriptPolicy(torch::jit::Module m, std::string name, int obs_dim, int act_dim)
      : module_(std::move(m)), name_(std::move(name)), obs_dim_(obs_dim), act_dim_(act_dim) {}
  std::string name() const override { return name_; }
  // Row by row: a matrix product's rounding depends on the batch's size and
  // a row's place in it, so a batched call would make an action depend on
  // the other envs (and `brisa eval`'s results on --threads and --episodes).
  void act(const float* obs, int n, float* actions) override {
    torch::NoGradGuard g;
    for (int i = 0; i < n; ++i) {
      const auto out = module_.forward({view_rows(obs + static_cast<std::ptrdiff_t>(i) * obs_dim_, 1, obs_dim_)});
      copy_out(out.toTensor(), actions + static_cast<std::ptrdiff_t>(i) * act_dim_);
    }
  }
  torch::jit::Module module_;

 private:
  std::string name_;
  int obs_dim_, act_dim_;
};

}  // namespace

void export_policy_torchscript(const PolicyExport& e, const std::string& path) {
  torch::NoGradGuard g;
  torch::jit::Module m("__torch__.brisa.Policy");
  for (std::size_t i = 0; i < e.layers.size(); ++i) {
    m.register_buffer("w" + std::to_string(i), e.layers[i]->weight.detach().clone());
    m.register_buffer("b" + std::to_string(i), e.layers[i]->bias.detach().clone());
  }
  if (e.norm) {
    m.register_buffer("obs_mean", torch::tensor(e.norm->mean, torch::kDouble).to(torch::kFloat));
    m.register_buffer("obs_var", torch::tensor(e.norm->var, torch::kDouble).to(torch::kFloat));
  }
  if (e.output != PolicyExport::Output::argmax) {
    m.register_buffer("low", torch::tensor(e.low, torch::kFloat));
    m.register_buffer("high", torch::tensor(e.high, torch::kFloat));
  }
  m.define(script_source(e));
  m.define("def obs_dim(self) -> int:\n    return " + std::to_string(e.obs_dim) + "\n");
  m.define("def act_dim(self) -> int:\n    return " + std::to_string(e.act_dim) + "\n");
  m.define("def env_id(self) -> str:\n    return \"" + e.env_id + "\"\n");
  m.define("def algo(self) -> str:\n    return \"" + e.algo + "\"\n");
  const std::string tmp = path + ".tmp";
  m.save(tmp);
  std::filesystem::rename(tmp, path);
}

std::unique_ptr<Policy> load_torchscript_policy(const std::string& path, int obs_dim, int act_dim) {
  torch::jit::Module m;
  try {
    m = torch::jit::load(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot load TorchScript policy " + path + ": " + e.what_without_backtrace());
  }
  m.eval();
  torch::Tensor out;
  try {
    torch::NoGradGuard g;
    out = m.forward({torch::zeros({2, obs_dim})}).toTensor();
  } catch (const std::exception& e) {
    throw std::runtime_error("policy " + path + " does not take observations [B x " + std::to_string(obs_dim) +
                             "]: " + e.what());
  }
  if (out.dim() != 2 || out.size(0) != 2 || out.size(1) != act_dim)
    throw std::runtime_error("policy " + path + " returns " + std::to_string(out.dim() == 2 ? out.size(1) : -1) +
                             " actions per observation, the env takes " + std::to_string(act_dim));
  return std::make_unique<TorchScriptPolicy>(std::move(m), std::filesystem::path(path).filename().string(), obs_dim,
                                             act_dim);
}

}  // namespace brisa::agents
