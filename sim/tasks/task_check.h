// A smoke check of one task start, shared by `foresight tasks check` and the all-tasks test:
// build the scene of an init state, reset to it, and read the goal at the start and after the
// settle steps (it must be false both times: a task solved by doing nothing is broken).
#ifndef FORESIGHT_SIM_TASKS_TASK_CHECK_H_
#define FORESIGHT_SIM_TASKS_TASK_CHECK_H_

#include <string>
#include <vector>

#include "sim/tasks/init_state.h"
#include "sim/tasks/task_spec.h"

namespace foresight::sim {

struct TaskStartCheck {
  bool ok = false;               // built, physics fine, goal false at both points
  bool goal_at_start = false;    // right after Reset
  bool goal_after_wait = false;  // after the 10 no-op steps
  std::vector<bool> atoms_after_wait;
  int nq = 0, nv = 0;
  double build_s = 0;   // scene build + compile time
  std::string problem;  // why !ok
};

TaskStartCheck CheckTaskStart(const TaskSpec& task, const InitState& init);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_TASK_CHECK_H_
