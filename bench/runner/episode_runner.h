// EpisodeRunner: one closed-loop episode = Episode (sim/tasks) + Scheduler + Policy on the
// virtual clock of policy/schedulers/latency.h, producing an EpisodeRecord (bench/records).
//
// The loop is the thin one of scheduler.h: per control step one LazyObservation::BeginStep and
// one Scheduler::Step; the camera images are rendered only when the scheduler asks for the full
// observation AND the policy reads images (PolicyEntry::needs_images); otherwise only the
// proprio is read. A runner belongs to one thread; it keeps the compiled scenes (one per task
// and init state, since fixture poses are baked into the model) and their Env / GL context in
// a small cache so consecutive episodes of the same start reuse them.
//
// Deterministic: the same (task, init, method, scheduler config, Delta, Delta_ae, theta, seed)
// gives an identical record except wall_time_s.
#ifndef FORESIGHT_BENCH_RUNNER_EPISODE_RUNNER_H_
#define FORESIGHT_BENCH_RUNNER_EPISODE_RUNNER_H_

#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bench/records/episode_record.h"
#include "bench/runner/policy_batcher.h"
#include "bench/runner/policy_factory.h"
#include "bench/runner/policy_pool.h"
#include "policy/schedulers/scheduler.h"
#include "sim/tasks/episode.h"
#include "sim/tasks/task_spec.h"

namespace foresight {

// One sweep point.
struct EpisodeSpec {
  std::string task_id;          // sim::TaskSpec::id, e.g. "libero_goal/07_turn_on_stove"
  int init_index = 0;           // evaluation init state
  std::string method;           // scheduler registry name
  YAML::Node scheduler_config;  // the method's YAML section (undefined = defaults)
  LatencyModel latency;         // Delta, Delta_ae in control steps
  std::optional<double> theta;  // foresight_sched's threshold (overrides the config's)
  std::uint64_t seed = 0;       // episode seed (scheduler noise seeds derive from it)
};

struct RunnerOptions {
  double control_hz = 20.0;     // environment control frequency (LIBERO: 20 Hz)
  sim::EpisodeOptions episode;  // settle steps, image size, backend
  int scene_cache_size = 2;     // compiled (task, init) scenes kept per runner
  bool force_render = false;    // render on Full() even if the policy ignores images
  // Stop after this many policy steps (0 = the task's own limit); a capped episode is
  // unsuccessful with failure_reason "step_cap". For smoke runs and tests.
  int max_policy_steps = 0;
  // Per-method policies (method name -> spec) used instead of the runner's default policy,
  // e.g. VLASH's state-conditioned model or foresight's correction checkpoint; built on first
  // use, so methods a runner never sees cost nothing.
  std::map<std::string, PolicySpec> method_policies;
};

// Counters for throughput accounting.
struct RunnerCounters {
  std::int64_t episodes = 0;
  std::int64_t steps = 0;    // policy steps (settle steps excluded)
  std::int64_t renders = 0;  // full observations rendered
  std::int64_t scene_builds = 0;
};

// Called after each step of DriveEpisode with the step index, how long Scheduler::Step took
// (ms) and whether the step issued a request; returning false ends the loop.
using StepHook = std::function<bool(std::int64_t step, double step_ms, bool requested)>;

// A task scene + episode kept across episodes of the same start.
struct CachedStart {
  std::string key;  // task id + "#" + init index
  std::unique_ptr<sim::Episode> episode;
};

class EpisodeRunner {
 public:
  EpisodeRunner(PolicySpec policy, RunnerOptions options = {});
  // A runner on a shared pool (options.method_policies is then unused: the pool has them),
  // optionally as member `member` of `batcher`, whose calls it then routes through the batcher.
  EpisodeRunner(std::shared_ptr<PolicyPool> pool, RunnerOptions options,
                PolicyBatcher* batcher = nullptr, int member = 0);
  ~EpisodeRunner();

  // Runs one episode. Throws foresight::Error for bad specs (unknown task or method, a latency
  // the scheduler rejects); a physics failure or timeout is a normal, unsuccessful record.
  // `after_step` sees every step (e.g. to render it: StartFor(task, init) before Run gives the
  // episode Run drives); returning false ends the episode there, as max_policy_steps would.
  EpisodeRecord Run(const EpisodeSpec& spec, const StepHook& after_step = {});

  // The scene + episode of (task, init), built or taken from the cache (exposed for the
  // real-time executor, which drives the same episodes).
  sim::Episode& StartFor(const sim::TaskSpec& task, int init_index);
  // The policy for the next episode of `method` (its method_policies entry, else the default;
  // a fresh one when the entry is not reusable); valid until the next call. Not routed through
  // the batcher.
  Policy& PolicyForEpisode(const std::string& method = "");
  // Scheduler for `spec` on the current policy, Reset for the episode; sets `ctx`.
  std::unique_ptr<Scheduler> MakeScheduler(const EpisodeSpec& spec, const std::string& prompt,
                                           Policy& policy);
  // Fills identity fields of a record from a spec.
  static void FillIdentity(const EpisodeSpec& spec, const sim::TaskSpec& task, EpisodeRecord& rec);

  const RunnerCounters& counters() const { return counters_; }
  const RunnerOptions& options() const { return options_; }
  bool renders_images() const { return render_images_; }

 private:
  RunnerOptions options_;
  bool render_images_ = true;
  std::shared_ptr<PolicyPool> pool_;
  std::shared_ptr<Policy> current_;  // the policy of the latest episode
  PolicyBatcher* batcher_ = nullptr;
  int member_ = 0;
  std::list<CachedStart> cache_;  // most recently used first
  RunnerCounters counters_;
};

struct DriveResult {
  std::int64_t steps = 0;    // policy steps taken
  std::int64_t renders = 0;  // full observations rendered
};

// The closed loop on the virtual clock, from the episode's reset state: per step one
// LazyObservation::BeginStep, one Scheduler::Step and one Episode::Step, until the episode is
// done, `max_steps` steps were taken (< 0: no cap) or `after_step` returns false. The one loop
// both EpisodeRunner::Run and the real-time calibration's dry run drive, so the calibration
// times requests exactly as episodes make them. Steps are timed only when a hook is given.
DriveResult DriveEpisode(sim::Episode& episode, Scheduler& sched, bool render,
                         std::int64_t max_steps, const StepHook& after_step = {});

// The YAML section for `spec`'s scheduler with theta applied (foresight_sched only).
YAML::Node SchedulerConfigFor(const EpisodeSpec& spec);

// "timeout", "physics: <reason>", or "" on success.
std::string FailureReason(const sim::Episode& episode);

// The outcome fields of `rec` from a driven episode: success, failure_reason ("step_cap" when
// the episode is still running) and the goal atoms.
void FillOutcome(const sim::Episode& episode, EpisodeRecord& rec);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_EPISODE_RUNNER_H_
