// load_policy_file() for builds without libtorch: every policy file is refused.
#include <stdexcept>

#include "agents/policy_file.h"

namespace brisa::agents {

std::unique_ptr<Policy> load_policy_file(const std::string& path, const rl::TaskSpec&) {
  throw std::runtime_error("cannot load policy '" + path + "': policy files (TorchScript) are not supported by this build");
}

}  // namespace brisa::agents
