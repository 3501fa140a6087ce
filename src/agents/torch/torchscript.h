// policy.pt: the deterministic actor as TorchScript, written from C++ with
// the normalisation and the action mapping baked in, so that C++
// (torch::jit::load) and Python torch (torch.jit.load) give the same
// actions. Convention: forward(obs [B x obs_dim] float32, raw env
// observations) -> actions [B x act_dim] float32 in the env's action space
// (a discrete action is its index as a float). Any TorchScript file with
// that convention can be evaluated (docs/agents.md).
#pragma once

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "agents/common/running_norm.h"
#include "agents/policy.h"

namespace brisa::agents {

struct PolicyExport {
  enum class Output { clip, tanh_scale, argmax };
  std::vector<torch::nn::Linear> layers;  ///< hidden layers then the head
  std::string activation;                 ///< between layers: "tanh" | "relu"
  Output output = Output::clip;           ///< clip to [low, high]; low + (tanh + 1) (high - low) / 2; argmax
  std::vector<float> low, high;           ///< action bounds (box outputs)
  const RunningNorm* norm = nullptr;      ///< applied first when set
  int obs_dim = 0, act_dim = 0;
  std::string env_id, algo;
};

void export_policy_torchscript(const PolicyExport& e, const std::string& path);

/// A TorchScript policy as a Policy. Checks the file against obs_dim /
/// act_dim by one forward on zeros; throws std::runtime_error naming the
/// file and the mismatch otherwise.
std::unique_ptr<Policy> load_torchscript_policy(const std::string& path, int obs_dim, int act_dim);

}  // namespace brisa::agents
