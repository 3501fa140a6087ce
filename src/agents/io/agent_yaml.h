// Agent presets (data/agents/*.yaml, docs/agents.md): the only place where
// they are parsed; every problem is reported with file:line in one InputError.
#pragma once

#include <string>

#include "agents/config.h"

namespace brisa::agents {

AgentConfig parse_agent_config(const std::string& yaml_text, const std::string& file_name);
/// A path, or the name of a shipped preset (data/agents/<name>.yaml).
AgentConfig load_agent_config(const std::string& path_or_name);

}  // namespace brisa::agents
