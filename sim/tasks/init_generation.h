// Making initial states (sampler + scene + settling) and loading the stored evaluation set.
#ifndef FORESIGHT_SIM_TASKS_INIT_GENERATION_H_
#define FORESIGHT_SIM_TASKS_INIT_GENERATION_H_

#include <mujoco/mujoco.h>

#include <memory>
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

// Draws initial states of one task. Compiles the task's scene once; each attempt moves the
// fixtures in a private copy of the model (as LIBERO moves them in model.body_pos at reset)
// instead of recompiling, with the poses rounded exactly as the asset MJCF writes them.
class InitStateGenerator {
 public:
  explicit InitStateGenerator(const TaskSpec& task, InitGenerationOptions options = {});
  ~InitStateGenerator();
  InitStateGenerator(const InitStateGenerator&) = delete;
  InitStateGenerator& operator=(const InitStateGenerator&) = delete;

  // State `i` of `stream`: tries attempt 0, 1, ... (each with its own seed) until one passes
  // the settle checks. Deterministic: the same (task, stream, i) always gives the same state.
  // Throws Error with the last rejection reason after max_attempts. `attempts_out`, if given,
  // receives the number of attempts used.
  InitState Generate(SeedStream stream, int i, int* attempts_out = nullptr);

  // The model shape every generated state has.
  InitStateShape shape() const { return scene_->shape(); }

 private:
  void MoveFixtures(const std::vector<FixturePose>& fixtures);

  TaskSpec task_;
  InitGenerationOptions options_;
  std::shared_ptr<const TaskScene> scene_;
  mjModel* model_ = nullptr;  // copy whose fixture poses are edited per attempt
  mjData* data_ = nullptr;
};

// One-off convenience (compiles the scene per call).
InitState GenerateInitState(const TaskSpec& task, SeedStream stream, int i,
                            const InitGenerationOptions& options = {});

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
