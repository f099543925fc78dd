// The seeded sampler behind the fixed initial states (libero-spec.md section 2.4).
//
// One sample:
//   1. fixtures: uniform in their table region (no shrink), yaw uniform in the region's range;
//      the poses are baked into the task's model (see init_state.h for why we store them);
//   2. robot: home joint angles + uniform noise of +-robot_joint_noise_rad on every arm hinge;
//   3. articulations: "Open" drawers / doors and "TurnOn" knobs uniform in the rule's range;
//   4. objects on table regions: uniform xy in the region, shrunk on each side by the sampling
//      radius when the task asks for it (LIBERO's TableRegionSampler, numpy semantics: a region
//      narrower than twice the radius gives the inverted window of width 2r - range), rejected
//      and redrawn (up to 5000 times) while its sampling circle overlaps one already placed;
//   5. stacked objects: On an object -> at the support's xy; On / In a region site -> uniform
//      in the site's box shrunk by the object's radius; the spawn height comes from ray casts
//      down onto whatever is below the object's footprint;
//   6. every object spawns drop_height_m above its support, and the scene is settled by
//      simulation with the robot and the fixture joints held fixed; a sample whose objects
//      moved, tipped or kept moving, or whose goal already holds, is redrawn (next attempt).
// The sampling radius is the asset's horizontal radius clamped to [0.02, 0.025] m: LIBERO's
// assets declare ~0.025 m (their horizontal_radius_site), not their true size, and it is that
// value that sets LIBERO's spreads (+-1.5 cm for bowls and plates in 2 cm regions, items in the
// 5 cm LIBERO-Object slots almost fixed).
#ifndef FORESIGHT_SIM_TASKS_INIT_SAMPLER_H_
#define FORESIGHT_SIM_TASKS_INIT_SAMPLER_H_

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/rng.h"
#include "sim/predicates/registry.h"
#include "sim/predicates/scene_index.h"
#include "sim/tasks/init_state.h"
#include "sim/tasks/task_spec.h"

namespace foresight::sim {

// Sampler settings; defaults reproduce the spreads of libero-spec.md 2.4.
struct InitSamplerOptions {
  double robot_joint_noise_rad = 0.05;  // uniform +- on each arm joint
  double drop_height_m = 0.01;          // spawn gap above the support (LIBERO: 0.01)
  double min_sampling_radius_m = 0.02;  // clamp of the asset radius used for table regions
  double max_sampling_radius_m = 0.025;
  int placement_tries = 5000;  // LIBERO's rejection-sampling budget
  double settle_time_s = 0.4;  // physics time to let objects come to rest
  // Acceptance after settling.
  double max_settle_xy_shift_m = 0.03;
  double max_settle_drop_m = 0.04;  // below the spawn height minus the drop gap
  double min_upright_cos = 0.94;    // cos 20 deg between body z and world z
  // Over the last drift_window_s of settling no object origin may move more than this.
  // (A drift test, not a velocity test: round-bottomed objects keep a harmless contact
  // jitter of ~1 rad/s at sub-millimetre amplitude.)
  double drift_window_s = 0.15;
  double max_final_drift_m = 0.003;
};

// Size facts of an asset category used for placement.
struct PlacementGeometry {
  double horizontal_radius_m = 0.025;
  double height_m = 0.05;
};
using GeometryLookup = std::function<PlacementGeometry(const std::string& category)>;

// Where the arena puts table-frame coordinates.
struct ArenaFrame {
  std::array<double, 2> workspace_offset_m{};  // added to table-frame xy
  double support_top_z_m = 0;                  // table top (or floor) height
};

// Step 1: fixture poses, in TaskSpec::fixtures order.
std::vector<FixturePose> SampleFixturePoses(const TaskSpec& task, const ArenaFrame& arena,
                                            Rng& rng);

// Steps 2-5 on a model built for `fixtures`. Writes d->qpos (robot, articulations, objects)
// and zeroes d->qvel. `robot_home` maps robot joint names to home angles (others: qpos0).
// Throws Error if an object cannot be placed.
struct PlacedObject {
  std::string name;
  std::array<double, 3> spawn_pos_m{};
  double support_z_m = 0;  // height of the support surface below it at spawn
};
std::vector<PlacedObject> PlaceScene(const TaskSpec& task, const mjModel* m, mjData* d,
                                     const SceneIndex& index, const ArenaFrame& arena,
                                     const GeometryLookup& geometry,
                                     const std::map<std::string, double>& robot_home,
                                     const InitSamplerOptions& options, Rng& rng);

// Step 6: steps physics with every joint outside the task's objects held at its current
// value, then zeroes velocities. Returns "" if the settled scene passes the checks, else why
// not ("akita_black_bowl_1 tipped over (cos 0.31)"). `m` may be a copy of the index's model
// with edited fixture poses (same element ids).
std::string SettleAndCheck(const mjModel* m, mjData* d, const SceneIndex& index,
                           const Conjunction& goal, const std::vector<PlacedObject>& placed,
                           const InitSamplerOptions& options);

// The qpos addresses of joints that belong to no task instance (the robot's), in model order.
std::vector<int> RobotJointIds(const mjModel* m, const TaskSpec& task);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_INIT_SAMPLER_H_
