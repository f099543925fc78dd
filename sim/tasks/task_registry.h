// The registry of tasks: every scenes/tasks/<suite>/*.yaml file, ordered by suite then index.
//
// Adding a task is adding one file; nothing else registers it. Suites are ordered
// libero_spatial, libero_object, libero_goal, libero_10, then any other suite by name.
#ifndef FORESIGHT_SIM_TASKS_TASK_REGISTRY_H_
#define FORESIGHT_SIM_TASKS_TASK_REGISTRY_H_

#include <string>
#include <vector>

#include "sim/tasks/task_spec.h"

namespace foresight::sim {

// The asset library's view of categories (sim/assets/asset_library.h).
CategoryCatalog AssetCategoryCatalog();

// The tasks of RepoPath("scenes/tasks"), loaded once (thread-safe) with the asset catalog.
const std::vector<TaskSpec>& AllTasks();

// Tasks of one suite, in index order (empty for an unknown suite).
std::vector<const TaskSpec*> SuiteTasks(const std::string& suite);

// Looks a task up by "<suite>/<index>" ("libero_goal/7"), by its id
// ("libero_goal/07_turn_on_stove"), or by its instruction. Throws Error if none matches.
const TaskSpec& FindTask(const std::string& key);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_TASK_REGISTRY_H_
