// load_policy_file(): a TorchScript policy (policy.pt of brisa train, or any
// file with its convention) for a task's observation and action layout.
#include "agents/policy_file.h"

#include "agents/torch/torchscript.h"

namespace brisa::agents {

std::unique_ptr<Policy> load_policy_file(const std::string& path, const rl::TaskSpec& task) {
  return load_torchscript_policy(path, static_cast<int>(task.observations.size()),
                                 static_cast<int>(task.actions.size()));
}

}  // namespace brisa::agents
