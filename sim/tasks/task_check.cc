#include "sim/tasks/task_check.h"

#include <chrono>

#include "core/error.h"
#include "sim/tasks/episode.h"
#include "sim/tasks/task_scene.h"

namespace foresight::sim {

TaskStartCheck CheckTaskStart(const TaskSpec& task, const InitState& init) {
  TaskStartCheck c;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const auto scene = TaskScene::Build(task, init.fixtures);
    c.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.nq = scene->shape().nq;
    c.nv = scene->shape().nv;
    EpisodeOptions opts;
    Episode episode(scene, init, opts);
    Env& env = episode.mutable_env();
    env.Reset(scene->MakeSimState(init));
    c.goal_at_start = scene->GoalHolds(env.data());
    if (episode.Reset() == EpisodeStatus::kFailed) {
      c.problem = "physics failed during the settle steps: " + episode.failure_reason();
      return c;
    }
    c.goal_after_wait = scene->GoalHolds(env.data());
    c.atoms_after_wait = scene->goal().AtomValues(scene->model()->raw(), env.data());
    if (c.goal_at_start) {
      c.problem = "goal holds at the start";
    } else if (c.goal_after_wait) {
      c.problem = "goal holds after the settle steps";
    }
    c.ok = c.problem.empty();
  } catch (const Error& e) {
    c.problem = e.what();
  }
  return c;
}

}  // namespace foresight::sim
