#include "sim/tasks/task_registry.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <tuple>

#include "core/error.h"
#include "core/paths.h"
#include "sim/assets/asset_library.h"

namespace foresight::sim {

CategoryCatalog AssetCategoryCatalog() {
  CategoryCatalog c;
  c.has_category = [](const std::string& category) { return HasCategory(category); };
  c.is_fixture = [](const std::string& category) { return GetAssetInfo(category).fixture; };
  c.has_region = [](const std::string& category, const std::string& region) {
    const auto& regions = GetAssetInfo(category).regions;
    return std::find(regions.begin(), regions.end(), region) != regions.end();
  };
  return c;
}

const std::vector<TaskSpec>& AllTasks() {
  static std::once_flag once;
  static std::vector<TaskSpec> tasks;
  std::call_once(
      once, [] { tasks = LoadTaskDirectory(RepoPath("scenes/tasks"), AssetCategoryCatalog()); });
  return tasks;
}

std::vector<const TaskSpec*> SuiteTasks(const std::string& suite) {
  std::vector<const TaskSpec*> out;
  for (const auto& t : AllTasks()) {
    if (t.suite == suite) out.push_back(&t);
  }
  return out;
}

const TaskSpec& FindTask(const std::string& key) {
  for (const auto& t : AllTasks()) {
    if (t.id == key || t.instruction == key || t.suite + "/" + std::to_string(t.index) == key) {
      return t;
    }
  }
  throw Error(StrCat("unknown task '", key,
                     "' (use <suite>/<index>, e.g. libero_goal/7; `foresight tasks list`)"));
}

}  // namespace foresight::sim
