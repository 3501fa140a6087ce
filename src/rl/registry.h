// Task registry: ids of data/tasks/*.yaml -> envs. The boat model of a task
// is compiled once and shared (it is immutable) by every env made from it.
#pragma once

#include <memory>
#include <string>

#include "rl/task.h"
#include "rl/waypoint_env.h"

namespace brisa::rl {

/// Loads data/tasks/<id>.yaml, applies overrides (task-file format, "" for
/// none). Throws InputError for an unknown id or a bad file / override.
std::shared_ptr<const TaskSpec> load_task_spec(const std::string& id, const std::string& overrides = "");

/// The compiled boat of a task (cached by boat file).
std::shared_ptr<const BoatModel> task_boat(const TaskSpec& t);

/// A single env of a registered task.
std::unique_ptr<WaypointEnv> make_env(const std::string& id, const std::string& overrides = "");

}  // namespace brisa::rl
