// Making initial states (sampler + scene + settling) and loading the stored evaluation set.
#ifndef FORESIGHT_SIM_TASKS_INIT_GENERATION_H_
#define FORESIGHT_SIM_TASKS_INIT_GENERATION_H_

#include <string>
#include <vector>

#include "sim/tasks/init_sampler.h"
#include "sim/tasks/init_state.h"
#include "sim/tasks/task_scene.h"
#include "sim/tasks/task_spec.h"

namespace foresight::sim {

struct InitGenerationOptions {
  InitSamplerOptions sampler;
  int max_attempts = 100;  // redraws of one state before giving up
};

// State `i` of `stream`: draws attempt 0, 1, ... (each with its own seed) until one passes the
// settle checks. Deterministic: the same (task, stream, i) always gives the same state. Throws
// Error with the last rejection reason after max_attempts. `attempts_out`, if given, receives
// how many attempts it took.
InitState GenerateInitState(const TaskSpec& task, SeedStream stream, int i,
                            const InitGenerationOptions& options = {},
                            int* attempts_out = nullptr);

// A start for training demonstration `i`: the kTrain stream, never an evaluation state.
inline InitState TrainingInitState(const TaskSpec& task, int i) {
  return GenerateInitState(task, SeedStream::kTrain, i);
}

// The stored evaluation states of a task (InitStatePath), checked against the task's model
// (nq/nv) so a stale file fails clearly.
std::vector<InitState> LoadEvalInitStates(const TaskSpec& task);

// Builds the scene an init state belongs to.
inline std::shared_ptr<const TaskScene> SceneFor(const TaskSpec& task, const InitState& state) {
  return TaskScene::Build(task, state.fixtures);
}

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_INIT_GENERATION_H_
