// Episode: the LIBERO evaluation protocol on one task scene (libero-spec.md section 2.2).
//
//   Reset():   env.Reset(init state i); then num_wait_steps (10) no-op steps [0,0,0,0,0,0,-1]
//              so objects settle; success is NOT checked during them, but they count against
//              the step limit (openpi: the loop runs while t < max_steps + 10).
//   Step(a):   one 20 Hz control step, stove glow update, goal check; the episode ends at the
//              first step whose goal holds (success), when t reaches max_steps + 10 (timeout),
//              or when the physics fails.
// The TaskScene stays read-only; everything mutable lives here and in the Env.
#ifndef FORESIGHT_SIM_TASKS_EPISODE_H_
#define FORESIGHT_SIM_TASKS_EPISODE_H_

#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "sim/env.h"
#include "sim/tasks/init_state.h"
#include "sim/tasks/task_scene.h"

namespace foresight::sim {

struct EpisodeOptions {
  int num_wait_steps = 10;  // openpi/OpenVLA num_steps_wait
  EnvOptions env;
};

enum class EpisodeStatus { kRunning, kSuccess, kTimeout, kFailed };
const char* EpisodeStatusName(EpisodeStatus s);

// The no-op action of the settle steps: zero motion, gripper open.
inline constexpr Action kWaitAction = {0, 0, 0, 0, 0, 0, -1};

class Episode {
 public:
  // `init` must be a state of `scene` (same fixture poses); throws Error otherwise.
  Episode(std::shared_ptr<const TaskScene> scene, InitState init, EpisodeOptions options = {});

  // Restarts from the init state and runs the settle steps. Returns the status afterwards
  // (kRunning, or kFailed if the physics failed during the settle steps).
  EpisodeStatus Reset();

  // One policy step. Throws Error if the episode is over (status() != kRunning).
  EpisodeStatus Step(const Action& action);

  EpisodeStatus status() const { return status_; }
  bool done() const { return status_ != EpisodeStatus::kRunning; }
  bool success() const { return status_ == EpisodeStatus::kSuccess; }
  // Control steps since Reset, settle steps included (openpi's t).
  int total_steps() const { return total_steps_; }
  // Policy steps since the settle steps.
  int policy_steps() const { return total_steps_ - options_.num_wait_steps; }
  // The step limit on total_steps(): max_steps + num_wait_steps.
  int step_limit() const { return scene_->task().max_steps + options_.num_wait_steps; }
  const std::string& failure_reason() const { return failure_reason_; }
  // Each goal atom's value after the last policy step, and the policy step (1 = the first
  // after the settle steps) after which it first held, -1 if never (both empty before the first
  // step): how far a failed episode got, atom by atom, and when. A step whose physics fails
  // leaves them as the last good step set them.
  const std::vector<bool>& goal_atoms() const { return goal_atoms_; }
  const std::vector<int>& goal_atoms_first_step() const { return goal_atoms_first_step_; }

  Observation Observe(bool render_images) { return env_.Observe(render_images); }
  const Env& env() const { return env_; }
  // For privileged users (scripted expert, tests): the physics is not re-checked until Step.
  Env& mutable_env() { return env_; }
  const TaskScene& scene() const { return *scene_; }

 private:
  std::shared_ptr<const TaskScene> scene_;
  InitState init_;
  EpisodeOptions options_;
  Env env_;
  EpisodeStatus status_ = EpisodeStatus::kRunning;
  int total_steps_ = 0;
  std::string failure_reason_;
  std::vector<bool> goal_atoms_;
  std::vector<int> goal_atoms_first_step_;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_EPISODE_H_
