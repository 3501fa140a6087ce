// Policies saved to a file (TorchScript policy.pt, ARCHITECTURE.md §8), for
// `brisa eval --policy PATH`. This build has only the stub
// (policy_file_stub.cc): it throws; the libtorch build replaces it.
#pragma once

#include <memory>
#include <string>

#include "agents/policy.h"
#include "rl/task.h"

namespace brisa::agents {

/// Loads the policy in `path` for `task` (its observation and action
/// layout). Throws std::runtime_error when it cannot (the stub: always).
std::unique_ptr<Policy> load_policy_file(const std::string& path, const rl::TaskSpec& task);

}  // namespace brisa::agents
