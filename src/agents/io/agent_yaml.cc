#include "agents/io/agent_yaml.h"

#include <filesystem>

#include "sim/io/boat_yaml.h"
#include "sim/io/yaml_reader.h"

namespace brisa::agents {

AgentConfig parse_agent_config(const std::string& text, const std::string& file) {
  AgentConfig c;
  c.file = file;
  YamlDiagnostics d(file);
  YAML::Node root;
  if (parse_yaml(text, d, root) && check_root_map(root, d)) {
    try {
      YamlMap m(d, root, "", 1, /*required=*/false);
      int version = 1;
      m("version", version, Rule::range(1, 1));
      m("description", c.description);
      visit(m, c);
      m.finish();
    } catch (const YAML::Exception& e) {
      d.add(0, "", "", std::string("invalid YAML: ") + e.what());
    }
  }
  if (!c.algo.empty() && c.algo != "ppo" && c.algo != "sac")
    d.add(d.line_of("algo"), "algo", c.algo, "must be ppo or sac");
  if (c.net.activation != "" && c.net.activation != "tanh" && c.net.activation != "relu")
    d.add(d.line_of("net.activation"), "net.activation", c.net.activation, "must be tanh or relu");
  c.warm_start.line = d.line_of("warm_start");
  const WarmStartConfig& w = c.warm_start;
  if (!w.teacher.empty() && w.teacher != "pid")
    d.add(d.line_of("warm_start.teacher"), "warm_start.teacher", w.teacher, "must be pid");
  if (w.enabled() && c.algo == "sac")
    d.add(d.line_of("warm_start"), "warm_start", w.teacher, "only PPO has a warm start");
  if (w.enabled() && w.steps < w.rounds)
    d.add(d.line_of("warm_start.steps"), "warm_start.steps", std::to_string(w.steps),
          "must be at least warm_start.rounds (" + std::to_string(w.rounds) + ")");
  d.throw_if_any();
  return c;
}

AgentConfig load_agent_config(const std::string& path_or_name) {
  std::string path = path_or_name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const auto shipped = std::filesystem::path(brisa_data_dir()) / "agents" / (path_or_name + ".yaml");
    if (std::filesystem::is_regular_file(shipped, ec)) path = shipped.string();
  }
  YamlDiagnostics d(path);
  std::string text;
  if (!read_text_file(path, text, d)) d.throw_if_any();
  return parse_agent_config(text, path);
}

}  // namespace brisa::agents
