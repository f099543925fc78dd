#include "bench/runner/episode_runner.h"

#include <chrono>

#include "bench/runner/init_store.h"
#include "core/error.h"
#include "policy/schedulers/lazy_observation.h"
#include "policy/schedulers/registry.h"
#include "sim/tasks/task_registry.h"
#include "sim/tasks/task_scene.h"

namespace foresight {

YAML::Node SchedulerConfigFor(const EpisodeSpec& spec) {
  YAML::Node cfg = spec.scheduler_config.IsDefined() && !spec.scheduler_config.IsNull()
                       ? YAML::Clone(spec.scheduler_config)
                       : YAML::Node(YAML::NodeType::Map);
  if (spec.theta) {
    FS_CHECK(spec.method == "foresight_sched", "theta is set for method '", spec.method,
             "', but only foresight_sched has a confidence threshold");
    cfg["theta"] = *spec.theta;
  }
  return cfg;
}

std::string FailureReason(const sim::Episode& episode) {
  switch (episode.status()) {
    case sim::EpisodeStatus::kSuccess:
      return "";
    case sim::EpisodeStatus::kTimeout:
      return "timeout";
    case sim::EpisodeStatus::kFailed:
      return "physics: " + episode.failure_reason();
    case sim::EpisodeStatus::kRunning:
      return "not finished";
  }
  return "?";
}

void FillOutcome(const sim::Episode& episode, EpisodeRecord& rec) {
  rec.success = episode.success();
  rec.failure_reason = episode.done() ? FailureReason(episode) : "step_cap";
  rec.goal_atoms_final = episode.goal_atoms();
  rec.goal_atoms_first_step = episode.goal_atoms_first_step();
}

EpisodeRunner::EpisodeRunner(PolicySpec policy, RunnerOptions options)
    : EpisodeRunner(std::make_shared<PolicyPool>(std::move(policy), options.method_policies),
                    options) {}

EpisodeRunner::EpisodeRunner(std::shared_ptr<PolicyPool> pool, RunnerOptions options,
                             PolicyBatcher* batcher, int member)
    : options_(std::move(options)), pool_(std::move(pool)), batcher_(batcher), member_(member) {
  FS_CHECK(options_.control_hz > 0, "control_hz must be > 0, got ", options_.control_hz);
  FS_CHECK(options_.scene_cache_size >= 1, "scene_cache_size must be >= 1");
  FS_CHECK(pool_ != nullptr, "EpisodeRunner: no policy pool");
  render_images_ = pool_->needs_images() || options_.force_render;
}

EpisodeRunner::~EpisodeRunner() = default;

sim::Episode& EpisodeRunner::StartFor(const sim::TaskSpec& task, int init_index) {
  const std::string key = task.id + "#" + std::to_string(init_index);
  for (auto it = cache_.begin(); it != cache_.end(); ++it) {
    if (it->key == key) {
      cache_.splice(cache_.begin(), cache_, it);
      return *cache_.front().episode;
    }
  }
  sim::InitState init = SharedInitStateStore().Get(task, init_index);
  auto scene = sim::TaskScene::Build(task, init.fixtures);
  ++counters_.scene_builds;
  CachedStart entry{key, std::make_unique<sim::Episode>(scene, std::move(init), options_.episode)};
  cache_.push_front(std::move(entry));
  while (static_cast<int>(cache_.size()) > options_.scene_cache_size) cache_.pop_back();
  return *cache_.front().episode;
}

Policy& EpisodeRunner::PolicyForEpisode(const std::string& method) {
  current_ = pool_->ForEpisode(method);
  return *current_;
}

std::unique_ptr<Scheduler> EpisodeRunner::MakeScheduler(const EpisodeSpec& spec,
                                                        const std::string& prompt, Policy& policy) {
  auto sched = CreateScheduler(spec.method, SchedulerConfigFor(spec), policy,
                               StrCat("scheduler '", spec.method, "'"));
  EpisodeContext ctx;
  ctx.prompt = prompt;
  ctx.seed = spec.seed;
  ctx.latency = spec.latency;
  sched->Reset(ctx);
  return sched;
}

void EpisodeRunner::FillIdentity(const EpisodeSpec& spec, const sim::TaskSpec& task,
                                 EpisodeRecord& rec) {
  rec.suite = task.suite;
  rec.task = task.id;
  rec.init_index = spec.init_index;
  rec.method = spec.method;
  rec.latency_steps = spec.latency.latency_steps;
  rec.expert_latency_steps = spec.latency.expert_latency_steps;
  rec.theta = spec.theta;
  rec.seed = spec.seed;
}

EpisodeRecord EpisodeRunner::Run(const EpisodeSpec& spec, const StepHook& after_step) {
  const auto t0 = std::chrono::steady_clock::now();
  const sim::TaskSpec& task = sim::FindTask(spec.task_id);
  EpisodeRecord rec;
  FillIdentity(spec, task, rec);

  sim::Episode& episode = StartFor(task, spec.init_index);
  Policy& target = PolicyForEpisode(spec.method);
  std::unique_ptr<Policy> routed = batcher_ ? batcher_->Wrap(member_, target) : nullptr;
  Policy& policy = routed ? *routed : target;
  std::unique_ptr<Scheduler> sched = MakeScheduler(spec, task.instruction, policy);

  episode.Reset();
  const std::int64_t cap = options_.max_policy_steps > 0 ? options_.max_policy_steps : -1;
  const DriveResult drive = DriveEpisode(episode, *sched, render_images_, cap, after_step);
  FillFromStats(sched->stats(), options_.control_hz, rec);
  FillOutcome(episode, rec);
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++counters_.episodes;
  counters_.steps += drive.steps;
  counters_.renders += drive.renders;
  return rec;
}

DriveResult DriveEpisode(sim::Episode& episode, Scheduler& sched, bool render,
                         std::int64_t max_steps, const StepHook& after_step) {
  LazyObservation obs([&episode, render] { return episode.Observe(render); },
                      [&episode] { return episode.Observe(false).proprio; });
  std::int64_t t = 0;
  while (!episode.done() && t != max_steps) {
    obs.BeginStep();
    const size_t before = sched.stats().requests.size();
    const auto t0 = std::chrono::steady_clock::now();
    const Action a = sched.Step(t, obs);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    episode.Step(a);
    const bool requested = sched.stats().requests.size() > before;
    const bool go_on = !after_step || after_step(t, ms, requested);
    ++t;
    if (!go_on) break;
  }
  return {t, render ? obs.renders() : 0};
}

}  // namespace foresight
