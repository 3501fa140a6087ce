// Task files (data/tasks/<id>.yaml, docs/tasks.md): the only place where
// they are parsed. Every problem is collected and thrown in one InputError.
#pragma once

#include <string>
#include <vector>

#include "rl/task.h"

namespace brisa::rl {

/// Parses a task file's text (file_name is used in messages and to resolve the boat).
TaskSpec parse_task(const std::string& yaml_text, const std::string& file_name);
TaskSpec load_task(const std::string& path);

/// Applies overrides written in the task-file format (a YAML / JSON map of
/// the same keys, e.g. {"max_episode_steps": 500, "reset": {"wind_speed_mps": 4}})
/// on top of `spec`; `source` names them in messages.
TaskSpec apply_task_overrides(const TaskSpec& spec, const std::string& yaml_text,
                              const std::string& source = "overrides");

/// Path of a shipped task: <data>/tasks/<id>.yaml.
std::string task_path(const std::string& id);
/// Ids of the shipped tasks, sorted.
std::vector<std::string> task_ids();

}  // namespace brisa::rl
