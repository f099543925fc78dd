// The Scheduler interface: decides, one control step at a time, which action the robot executes
// and when to ask the policy for a new chunk, on the virtual clock of latency.h.
//
// The harness (bench/) is a thin loop:
//
//   scheduler->Reset(ctx);
//   for (int64_t t = 0; t < max_steps && !done; ++t) {
//     LazyObservation obs(env);               // renders only if the scheduler asks
//     env.Step(scheduler->Step(t, obs));
//   }
//   record.FillFrom(scheduler->stats());
//
// Schedulers see only the Policy interface (policy/policy.h) and core types: no torch, no
// MuJoCo. Every scheduler returns exactly one action per step, never changes an action it has
// committed to (the actions executed while a request is in flight), and is deterministic given
// EpisodeContext::seed.
#ifndef FORESIGHT_POLICY_SCHEDULERS_SCHEDULER_H_
#define FORESIGHT_POLICY_SCHEDULERS_SCHEDULER_H_

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "policy/policy.h"
#include "policy/schedulers/latency.h"

namespace foresight {

// Provides the observation of the current control step on demand. Rendering is expensive, so
// the harness renders only when a scheduler calls Full(); Proprio() must be cheap.
class ObservationSource {
 public:
  virtual ~ObservationSource() = default;
  // The full observation (images + proprio) at the current step. Valid until the next Step().
  virtual const Observation& Full() = 0;
  // The proprio at the current step, without rendering.
  virtual Proprio CurrentProprio() = 0;
};

// What a scheduler needs to know about one episode.
struct EpisodeContext {
  std::string prompt;      // the task's language instruction
  std::uint64_t seed = 0;  // episode seed; request k uses noise seed SeedFor({seed, k})
  LatencyModel latency;    // Delta and Delta_ae in control steps
};

// Kind of a policy request.
enum class RequestKind {
  kFull,        // EncodePrefix on a fresh observation (+ PredictFuture) + Denoise; Delta steps
  kExpertOnly,  // PredictFuture on the previous prefix + Denoise; Delta_ae steps
};

// One policy request, for tests, plots (VLM calls over time) and records.
struct RequestRecord {
  std::int64_t issue_step = 0;    // the observation / decision step t
  std::int64_t release_step = 0;  // t + latency: the first step the chunk may be used
  std::int64_t obs_step = 0;      // step of the camera observation behind the chunk
  RequestKind kind = RequestKind::kFull;
  double confidence = 0.0;  // kappa of its PredictFuture; 0 without a correction call
  ActionChunk committed;    // actions the robot executes at steps [issue, release)
};

// Counters a scheduler keeps per episode. Per-step vectors have one entry per Step() call.
struct SchedulerStats {
  int vlm_calls = 0;         // EncodePrefix calls
  int expert_calls = 0;      // Denoise calls
  int correction_calls = 0;  // PredictFuture calls
  int pause_steps = 0;       // steps with no chunk action available: a hold action was sent
  int chunk_switches = 0;    // chunks that landed and took over execution
  std::vector<double> step_confidence;  // kappa of the chunk in use (0 if none / no correction)
  // Age in steps of the camera observation behind the executed action (step - obs_step);
  // -1 on pause steps.
  std::vector<int> step_obs_age;
  // Age in steps of the request behind the executed action (step - issue_step): equals
  // step_obs_age except for expert-only requests, which re-predict from an older observation.
  // -1 on pause steps.
  std::vector<int> step_request_age;
  std::vector<RequestRecord> requests;

  // Mean of step_obs_age over non-pause steps (0 when there are none).
  double MeanObsAgeSteps() const;
  double MeanRequestAgeSteps() const;
  // Mean of step_confidence over all steps (0 when empty).
  double MeanConfidence() const;
};

class Scheduler {
 public:
  virtual ~Scheduler() = default;
  // Starts an episode; clears all state and stats. Throws foresight::Error if the latency does
  // not fit the scheduler's configuration (e.g. Delta >= chunk length).
  virtual void Reset(const EpisodeContext& ctx) = 0;
  // The action to execute at control step `step`. Steps must be 0, 1, 2, ... after Reset.
  virtual Action Step(std::int64_t step, ObservationSource& obs) = 0;
  virtual const SchedulerStats& stats() const = 0;
  // The registry name ("sync", "rtc", ...).
  virtual std::string name() const = 0;

  // Called when a request is issued at `step`, BEFORE the policy runs, with the committed band
  // (the actions the robot executes at step .. step + latency - 1, never changed afterwards).
  // A real-time executor (bench/runner) uses it to keep the robot moving while the policy
  // computes; the virtual-clock harness leaves it unset.
  using CommitHook = std::function<void(std::int64_t step, const ActionChunk& committed)>;
  void set_commit_hook(CommitHook hook) { commit_hook_ = std::move(hook); }

 protected:
  CommitHook commit_hook_;
};

// The action sent when no chunk action is available (the robot pauses): zero arm motion, the
// gripper command of the previous action (open, -1, before the first).
Action HoldAction(const Action* previous);

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_SCHEDULER_H_
