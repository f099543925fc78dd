// InitStateStore: the evaluation init states of each task, shared by all worker threads.
//
// Loads scenes/init_states/<suite>/<task>.json when present; otherwise generates the needed
// states with InitStateGenerator on the kEval stream, which is deterministic and gives exactly
// the states `foresight tasks make-init-states` would store (so results do not depend on
// whether the files were committed yet). Thread-safe.
#ifndef FORESIGHT_BENCH_RUNNER_INIT_STORE_H_
#define FORESIGHT_BENCH_RUNNER_INIT_STORE_H_

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "sim/tasks/init_state.h"
#include "sim/tasks/task_spec.h"

namespace foresight {

class InitStateStore {
 public:
  // State `index` of `task` (0-based); throws Error if index is out of [0, stored count) for a
  // stored file, or negative.
  sim::InitState Get(const sim::TaskSpec& task, int index);
  // Whether the task's states come from the stored file (false: generated).
  bool Stored(const sim::TaskSpec& task);

 private:
  struct PerTask;
  PerTask& Entry(const sim::TaskSpec& task);

  std::mutex mu_;
  std::map<std::string, std::shared_ptr<PerTask>> tasks_;
};

// One store for the process (sweeps, eval and tests share generated states).
InitStateStore& SharedInitStateStore();

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_INIT_STORE_H_
