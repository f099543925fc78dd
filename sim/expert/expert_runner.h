// Running the scripted expert under the exact LIBERO episode protocol (Episode class).
#ifndef FORESIGHT_SIM_EXPERT_EXPERT_RUNNER_H_
#define FORESIGHT_SIM_EXPERT_EXPERT_RUNNER_H_

#include <cstdint>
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
  // One flag per action: 1 where the executed action was not actions[t] (ActionNoise on).
  // Empty when no noise was applied.
  std::vector<std::uint8_t> perturbed;
};

// DART-style noise injection (Laskey et al. 2017): the action executed is the expert's plus
// Gaussian noise on the six arm components (clipped to [-1, 1]; the gripper is left alone),
// while ExpertEpisodeResult::actions keeps the expert's own. A demo recorded this way visits
// states beside the expert's path, each labelled with the expert's correction there, which a
// policy that drifts off that path needs and clean demos never show. A draw is held for
// hold_steps steps, one action chunk by default, so the error builds up as a policy's does.
//
// With burst_gap > 0 the noise comes in bursts instead (perturb and recover): one draw held
// for hold_steps steps, then clean steps until the next burst, burst_gap steps apart on average
// (uniform in [burst_gap / 2, 3 * burst_gap / 2]). A large sigma then pushes the hand a visible
// distance off its path, and the clean steps after it are the expert's recovery from there.
// Training masks every action target that a perturbed step came before within its chunk
// (BatchMaker), so the recovery is learnt and the noise is not.
struct ActionNoise {
  double sigma = 0.0;      // standard deviation, action units (1 = 5 cm / 0.5 rad); 0 = off
  int hold_steps = 10;     // steps a draw is held (a burst's length), >= 1
  int burst_gap = 0;       // 0: noise on every step (DART); > 0: mean steps between bursts
  std::uint64_t seed = 0;  // the episode's noise stream
};

// Called after every policy step with the episode (for recording observations).
using StepHook = std::function<void(const Episode& episode, const Action& action, int step)>;

// Resets `episode` (settle steps included), then lets the expert act until the episode ends.
// `before_step`, if set, runs before each policy step (e.g. to record the observation).
ExpertEpisodeResult RunExpertEpisode(Episode& episode, const ExpertOptions& options = {},
                                     const std::function<void(Episode&)>& before_step = {},
                                     const StepHook& after_step = {},
                                     const ActionNoise& noise = {});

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
