// TaskScene: one task's compiled model (for one set of fixture poses) with its bound goal.
//
// Read-only and shareable across threads, like sim::Model. The mutable side of an episode is
// sim::Env (physics) plus Episode (episode.h: step counting and success).
//
// The MJCF is ComposeSceneXml(arena, robot) + one asset fragment per fixture and object
// (sim/assets) + a fragment of our own with
//   * one invisible box site per table region, "<table>/<region>" on the world body, centred
//     5 mm below the support top with half-height 7 mm (LIBERO's TargetZone sites), and
//   * per stove, a mocap-driven glow disc "<stove>/glow" laid over the asset's burner_glow geom:
//     a model is read-only, so the burner cannot change its rgba per episode; instead
//     UpdateVisuals() moves the disc onto the burner while the stove is on and 10 m under the
//     floor while it is off (mocap_pos lives in mjData, so the glow is per-episode state).
#ifndef FORESIGHT_SIM_TASKS_TASK_SCENE_H_
#define FORESIGHT_SIM_TASKS_TASK_SCENE_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/env.h"
#include "sim/model.h"
#include "sim/predicates/registry.h"
#include "sim/predicates/scene_index.h"
#include "sim/scene_xml.h"
#include "sim/sim_state.h"
#include "sim/tasks/init_sampler.h"
#include "sim/tasks/init_state.h"
#include "sim/tasks/task_spec.h"

namespace foresight::sim {

struct TaskSceneOptions {
  int offscreen_width = 256;   // px; must cover every image rendered from this model
  int offscreen_height = 256;  // px
};

class TaskScene {
 public:
  // Builds and compiles the scene. Throws Error naming the task for unknown assets, a fixture
  // pose list that does not match the task, or MJCF MuJoCo rejects.
  static std::shared_ptr<const TaskScene> Build(const TaskSpec& task,
                                                const std::vector<FixturePose>& fixtures,
                                                const TaskSceneOptions& options = {});
  // The MJCF text Build compiles.
  static std::string BuildXml(const TaskSpec& task, const std::vector<FixturePose>& fixtures,
                              const TaskSceneOptions& options = {});

  const TaskSpec& task() const { return task_; }
  const std::vector<FixturePose>& fixtures() const { return fixtures_; }
  const std::shared_ptr<const Model>& model() const { return model_; }
  const SceneIndex& index() const { return *index_; }
  const Conjunction& goal() const { return goal_; }
  const ArenaFrame& arena_frame() const { return arena_frame_; }
  InitStateShape shape() const { return {model_->raw()->nq, model_->raw()->nv}; }

  // The goal conjunction on the current data (call after Env::Step / Reset).
  bool GoalHolds(const mjData* d) const { return goal_.Holds(model_->raw(), d); }

  // Updates joint-dependent visuals (stove glow). Call after every Env::Reset and Env::Step;
  // it touches only mocap poses, never the physics state.
  void UpdateVisuals(mjData* d) const;

  // The episode start for a stored state: its qpos, zero velocities, gripper open, controller
  // at its defaults. Throws Error if the state's qpos
  // size or fixture poses do not match this scene.
  SimState MakeSimState(const InitState& init) const;

 private:
  TaskScene() = default;

  struct Glow {
    int knob_qpos_adr = -1;
    double on_at_least = 0;
    int mocap_id = -1;
    std::array<double, 3> burner_pos{};
  };

  TaskSpec task_;
  std::vector<FixturePose> fixtures_;
  std::shared_ptr<const Model> model_;
  std::unique_ptr<SceneIndex> index_;
  Conjunction goal_;
  ArenaFrame arena_frame_;
  std::vector<Glow> glows_;
};

// Placement facts from the asset library.
PlacementGeometry AssetPlacementGeometry(const std::string& category);

// The robot home joints used by the sampler: arm at kRobotStartJoints, fingers fully open.
std::map<std::string, double> RobotHomeJoints();

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_TASK_SCENE_H_
