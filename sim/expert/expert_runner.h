// Running the scripted expert under the exact LIBERO episode protocol (Episode class).
#ifndef FORESIGHT_SIM_EXPERT_EXPERT_RUNNER_H_
#define FORESIGHT_SIM_EXPERT_EXPERT_RUNNER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "sim/expert/expert.h"
#include "sim/tasks/episode.h"
#include "sim/tasks/task_scene.h"

namespace foresight::sim {

struct ExpertEpisodeResult {
  bool success = false;
  std::string status;           // EpisodeStatusName
  int policy_steps = 0;         // steps after the settle steps
  std::string last_phase;       // the expert segment running at the end
  std::vector<Action> actions;  // the policy-step actions, in order
};

// Called after every policy step with the episode (for recording observations).
using StepHook = std::function<void(const Episode& episode, const Action& action, int step)>;

// Resets `episode` (settle steps included), then lets the expert act until the episode ends.
// `before_step`, if set, runs before each policy step (e.g. to record the observation).
ExpertEpisodeResult RunExpertEpisode(Episode& episode, const ExpertOptions& options = {},
                                     const std::function<void(Episode&)>& before_step = {},
                                     const StepHook& after_step = {});

// Evaluates the expert on stored init states [0, num_inits) of `task` with `jobs` threads.
struct ExpertTaskStats {
  std::string task_id;
  int episodes = 0;
  int successes = 0;
  double mean_steps_success = 0;  // mean policy steps of successful episodes
  std::vector<int> failed_inits;
  std::vector<std::string> failed_phases;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_EXPERT_EXPERT_RUNNER_H_
