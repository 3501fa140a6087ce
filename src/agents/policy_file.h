// Policies saved to a file (TorchScript policy.pt, ARCHITECTURE.md §8), for
// `brisa eval --policy PATH`; implemented on libtorch (agents/torch/policy_file.cc).
#pragma once

#include <memory>
#include <string>

#include "agents/policy.h"
#include "rl/task.h"

namespace brisa::agents {

/// Loads the policy in `path` for `task` (its observation and action
/// layout). Throws std::runtime_error naming the file and the mismatch when it cannot.
std::unique_ptr<Policy> load_policy_file(const std::string& path, const rl::TaskSpec& task);

}  // namespace brisa::agents
