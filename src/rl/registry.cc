#include "rl/registry.h"

#include <filesystem>
#include <map>
#include <mutex>

#include "core/error.h"
#include "rl/io/task_yaml.h"
#include "sim/io/boat_yaml.h"

namespace brisa::rl {

std::shared_ptr<const TaskSpec> load_task_spec(const std::string& id, const std::string& overrides) {
  const std::string path = task_path(id);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    std::string known;
    for (const auto& k : task_ids()) known += (known.empty() ? "" : ", ") + k;
    throw InputError({Diagnostic{path, 0, "id", id, "unknown task id; registered: " + known}});
  }
  TaskSpec t = load_task(path);
  if (!overrides.empty()) t = apply_task_overrides(t, overrides);
  return std::make_shared<const TaskSpec>(std::move(t));
}

std::shared_ptr<const BoatModel> task_boat(const TaskSpec& t) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const BoatModel>> cache;
  const std::lock_guard lock(mutex);
  auto& slot = cache[t.boat_file];
  if (!slot) slot = std::make_shared<const BoatModel>(load_boat(t.boat_file));
  return slot;
}

std::unique_ptr<WaypointEnv> make_env(const std::string& id, const std::string& overrides) {
  auto spec = load_task_spec(id, overrides);
  return std::make_unique<WaypointEnv>(spec, task_boat(*spec));
}

}  // namespace brisa::rl
