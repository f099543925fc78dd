#include "sim/tasks/episode.h"

#include "core/error.h"

namespace foresight::sim {

const char* EpisodeStatusName(EpisodeStatus s) {
  switch (s) {
    case EpisodeStatus::kRunning:
      return "running";
    case EpisodeStatus::kSuccess:
      return "success";
    case EpisodeStatus::kTimeout:
      return "timeout";
    case EpisodeStatus::kFailed:
      return "failed";
  }
  return "?";
}

Episode::Episode(std::shared_ptr<const TaskScene> scene, InitState init, EpisodeOptions options)
    : scene_(std::move(scene)),
      init_(std::move(init)),
      options_(options),
      env_(scene_->model(), options_.env) {
  FS_CHECK(options_.num_wait_steps >= 0, "num_wait_steps must be >= 0");
  scene_->MakeSimState(init_);  // validates sizes and fixture poses
}

EpisodeStatus Episode::Reset() {
  env_.Reset(scene_->MakeSimState(init_));
  scene_->UpdateVisuals(env_.mutable_data());
  total_steps_ = 0;
  status_ = EpisodeStatus::kRunning;
  failure_reason_.clear();
  goal_atoms_.clear();
  goal_atoms_first_step_.clear();
  if (env_.failed()) {
    status_ = EpisodeStatus::kFailed;
    failure_reason_ = env_.failure_reason();
    return status_;
  }
  for (int i = 0; i < options_.num_wait_steps; ++i) {
    const StepResult r = env_.Step(kWaitAction);
    scene_->UpdateVisuals(env_.mutable_data());
    ++total_steps_;
    if (!r.ok) {
      status_ = EpisodeStatus::kFailed;
      failure_reason_ = r.failure_reason;
      return status_;
    }
  }
  return status_;
}

EpisodeStatus Episode::Step(const Action& action) {
  FS_CHECK(status_ == EpisodeStatus::kRunning, scene_->task().id,
           ": Step after the episode ended (", EpisodeStatusName(status_), ")");
  const StepResult r = env_.Step(action);
  scene_->UpdateVisuals(env_.mutable_data());
  ++total_steps_;
  if (!r.ok) {
    status_ = EpisodeStatus::kFailed;
    failure_reason_ = r.failure_reason;
    return status_;
  }
  // Every atom, not the conjunction's short cut: the record keeps how far a failure got.
  goal_atoms_ = scene_->goal().AtomValues(scene_->model()->raw(), env_.data());
  if (goal_atoms_first_step_.empty()) goal_atoms_first_step_.assign(goal_atoms_.size(), -1);
  bool all = true;
  for (size_t i = 0; i < goal_atoms_.size(); ++i) {
    if (goal_atoms_[i] && goal_atoms_first_step_[i] < 0) goal_atoms_first_step_[i] = policy_steps();
    all = all && goal_atoms_[i];
  }
  if (all) {
    status_ = EpisodeStatus::kSuccess;
  } else if (total_steps_ >= step_limit()) {
    status_ = EpisodeStatus::kTimeout;
  }
  return status_;
}

}  // namespace foresight::sim
