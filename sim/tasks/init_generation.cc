#include "sim/tasks/init_generation.h"

#include <memory>

#include "core/error.h"
#include "core/rng.h"

namespace foresight::sim {

InitState GenerateInitState(const TaskSpec& task, SeedStream stream, int i,
                            const InitGenerationOptions& options, int* attempts_out) {
  std::string last_reason;
  const auto home = RobotHomeJoints();
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    Rng rng(InitStateSeed(task, stream, i, attempt));
    ArenaFrame frame;
    {
      // The frame does not depend on the sample; take it from a scene-independent source.
      const ArenaInfo info = GetArenaInfo(ParseArena(task.arena));
      frame = {info.workspace_offset, info.support_top_z};
    }
    // Rounded before building, so the stored poses are exactly the ones the state settled in.
    std::vector<FixturePose> fixtures = SampleFixturePoses(task, frame, rng);
    for (auto& f : fixtures) {
      for (double& v : f.pos_m) v = RoundForStorage(v);
      f.yaw_rad = RoundForStorage(f.yaw_rad);
    }
    const auto scene = TaskScene::Build(task, fixtures);
    const mjModel* m = scene->model()->raw();
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
    FS_CHECK(d != nullptr, task.id, ": mj_makeData failed");
    try {
      const auto placed = PlaceScene(task, m, d.get(), scene->index(), frame,
                                     AssetPlacementGeometry, home, options.sampler, rng);
      last_reason = SettleAndCheck(m, d.get(), scene->index(), scene->goal(), placed,
                                   options.sampler);
    } catch (const Error& e) {
      last_reason = e.what();
    }
    if (last_reason.empty()) {
      InitState s;
      s.fixtures = fixtures;
      s.qpos.assign(d->qpos, d->qpos + m->nq);
      for (double& v : s.qpos) v = RoundForStorage(v);
      if (attempts_out != nullptr) *attempts_out = attempt + 1;
      return s;
    }
  }
  throw Error(StrCat(task.id, ": no valid initial state ", i, " after ", options.max_attempts,
                     " attempts; last rejection: ", last_reason));
}

std::vector<InitState> LoadEvalInitStates(const TaskSpec& task) {
  InitStateFile file = ReadInitStates(InitStatePath(task), task);
  FS_CHECK(!file.states.empty(), file.path, ": holds no states");
  const auto scene = TaskScene::Build(task, file.states[0].fixtures);
  CheckInitStateShape(file, task, scene->shape());
  return std::move(file.states);
}

}  // namespace foresight::sim
