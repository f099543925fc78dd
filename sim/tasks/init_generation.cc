#include "sim/tasks/init_generation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "core/rng.h"

namespace foresight::sim {
namespace {

// The asset library writes MJCF numbers with "%.6g"; reproduce that rounding.
double AsWritten(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", std::abs(v) < 1e-12 ? 0.0 : v);
  return std::strtod(buf, nullptr);
}

ArenaFrame FrameFor(const TaskSpec& task) {
  const ArenaInfo info = GetArenaInfo(ParseArena(task.arena));
  return {info.workspace_offset, info.support_top_z};
}

// Region centres, yaw at the middle of the range: the poses the shared model is compiled at.
std::vector<FixturePose> NominalFixtures(const TaskSpec& task) {
  const ArenaFrame frame = FrameFor(task);
  std::vector<FixturePose> out;
  for (const auto& f : task.fixtures) {
    const TableRegion& r = *task.FindRegion(f.placement.target);
    FixturePose p;
    p.name = f.name;
    p.pos_m = {0.5 * (r.x_m[0] + r.x_m[1]) + frame.workspace_offset_m[0],
               0.5 * (r.y_m[0] + r.y_m[1]) + frame.workspace_offset_m[1], frame.support_top_z_m};
    p.yaw_rad = r.yaw_rad ? 0.5 * ((*r.yaw_rad)[0] + (*r.yaw_rad)[1]) : 0.0;
    out.push_back(p);
  }
  return out;
}

}  // namespace

InitStateGenerator::InitStateGenerator(const TaskSpec& task, InitGenerationOptions options)
    : task_(task), options_(options) {
  scene_ = TaskScene::Build(task_, NominalFixtures(task_));
  model_ = mj_copyModel(nullptr, scene_->model()->raw());
  FS_CHECK(model_ != nullptr, task_.id, ": mj_copyModel failed");
  data_ = mj_makeData(model_);
  FS_CHECK(data_ != nullptr, task_.id, ": mj_makeData failed");
}

InitStateGenerator::~InitStateGenerator() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

void InitStateGenerator::MoveFixtures(const std::vector<FixturePose>& fixtures) {
  for (const auto& f : fixtures) {
    const int b = scene_->index().Entity(f.name).body_id;
    for (int k = 0; k < 3; ++k) model_->body_pos[3 * b + k] = AsWritten(f.pos_m[k]);
    double q[4] = {AsWritten(std::cos(f.yaw_rad / 2)), 0, 0, AsWritten(std::sin(f.yaw_rad / 2))};
    if (f.yaw_rad == 0) q[0] = 1, q[3] = 0;
    mju_normalize4(q);
    for (int k = 0; k < 4; ++k) model_->body_quat[4 * b + k] = q[k];
  }
}

InitState InitStateGenerator::Generate(SeedStream stream, int i, int* attempts_out) {
  std::string last_reason;
  const auto home = RobotHomeJoints();
  const ArenaFrame frame = FrameFor(task_);
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    Rng rng(InitStateSeed(task_, stream, i, attempt));
    // Rounded first, so the stored poses are exactly the ones the state settled with.
    std::vector<FixturePose> fixtures = SampleFixturePoses(task_, frame, rng);
    for (auto& f : fixtures) {
      for (double& v : f.pos_m) v = RoundForStorage(v);
      f.yaw_rad = RoundForStorage(f.yaw_rad);
    }
    MoveFixtures(fixtures);
    mj_resetData(model_, data_);
    try {
      const auto placed = PlaceScene(task_, model_, data_, scene_->index(), frame,
                                     AssetPlacementGeometry, home, options_.sampler, rng);
      last_reason =
          SettleAndCheck(model_, data_, scene_->index(), scene_->goal(), placed, options_.sampler);
    } catch (const Error& e) {
      last_reason = e.what();
    }
    if (last_reason.empty()) {
      InitState s;
      s.fixtures = fixtures;
      s.qpos.assign(data_->qpos, data_->qpos + model_->nq);
      for (double& v : s.qpos) v = RoundForStorage(v);
      if (attempts_out != nullptr) *attempts_out = attempt + 1;
      return s;
    }
  }
  throw Error(StrCat(task_.id, ": no valid initial state ", i, " after ", options_.max_attempts,
                     " attempts; last rejection: ", last_reason));
}

InitState GenerateInitState(const TaskSpec& task, SeedStream stream, int i,
                            const InitGenerationOptions& options) {
  InitStateGenerator generator(task, options);
  return generator.Generate(stream, i);
}

std::vector<InitState> LoadEvalInitStates(const TaskSpec& task) {
  InitStateFile file = ReadInitStates(InitStatePath(task), task);
  FS_CHECK(!file.states.empty(), file.path, ": holds no states");
  const auto scene = TaskScene::Build(task, file.states[0].fixtures);
  CheckInitStateShape(file, task, scene->shape());
  return std::move(file.states);
}

}  // namespace foresight::sim
