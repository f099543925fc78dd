// The episode runner on real short episodes: every registered scheduler, determinism, and the
// policy factory / device profiles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <vector>

#include "bench/runner/device_profile.h"
#include "bench/runner/policy_factory.h"
#include "core/error.h"
#include "core/paths.h"
#include "policy/schedulers/registry.h"
#include "sim/tasks/task_registry.h"
#include "tests/runner/test_util.h"

namespace foresight {
namespace {

using testing::kTask;

EpisodeSpec Spec(const std::string& method, int delta, std::uint64_t seed = 7) {
  EpisodeSpec s;
  s.task_id = sim::FindTask(kTask).id;
  s.init_index = 0;
  s.method = method;
  s.latency = MakeLatencyModel(delta);
  if (method == "foresight_sched") s.theta = -0.3;
  s.seed = seed;
  return s;
}

nlohmann::json NoWall(const EpisodeRecord& r) {
  nlohmann::json j = ToJson(r);
  j.erase("wall_time_s");
  return j;
}

RunnerOptions ShortEpisodes(int steps) {
  RunnerOptions o;
  o.max_policy_steps = steps;
  return o;
}

TEST(EpisodeRunner, EverySchedulerRunsAShortRealEpisode) {
  EpisodeRunner runner(testing::ScriptedSpec(), ShortEpisodes(40));
  for (const std::string& name : SchedulerNames()) {
    SCOPED_TRACE(name);
    const EpisodeRecord r = runner.Run(Spec(name, 3));
    EXPECT_EQ(r.method, name);
    EXPECT_EQ(r.steps, 40);
    EXPECT_EQ(r.failure_reason, "step_cap");
    EXPECT_FALSE(r.success);
    EXPECT_GT(r.vlm_calls, 0);
    EXPECT_GE(r.expert_calls, r.vlm_calls);
    EXPECT_GT(r.chunk_switches, 0);
    EXPECT_EQ(r.step_confidence.size(), 40u);
    ASSERT_FALSE(r.vlm_call_steps.empty());
    EXPECT_EQ(r.vlm_call_steps.front(), 0);
    EXPECT_EQ(r.control_hz, 20.0);
    EXPECT_NEAR(r.reaction_ms, r.reaction_steps * 50.0, 1e-9);
    EXPECT_GT(r.reaction_steps, 0.0);  // actions come from observations at least 1 step old
    EXPECT_EQ(r.suite, "libero_spatial");
    EXPECT_EQ(r.latency_steps, 3);
    EXPECT_EQ(r.expert_latency_steps, 1);
  }
  // the scripted policy reads no images: nothing was rendered
  EXPECT_EQ(runner.counters().renders, 0);
  EXPECT_EQ(runner.counters().scene_builds, 1);
}

TEST(EpisodeRunner, SyncWaitsAndPausesWhileInferring) {
  EpisodeRunner runner(testing::ScriptedSpec(), ShortEpisodes(30));
  const EpisodeRecord r = runner.Run(Spec("sync", 4));
  // replan_steps 5 per chunk, 4 waiting steps per request: 30 steps = 3 requests + 3 pauses...
  EXPECT_GT(r.pause_steps, 0);
  const EpisodeRecord r0 = runner.Run(Spec("sync", 0));
  EXPECT_EQ(r0.pause_steps, 0);
}

TEST(EpisodeRunner, DeterministicAcrossRunsAndRunners) {
  EpisodeRunner a(testing::ScriptedSpec(), ShortEpisodes(60));
  const EpisodeRecord first = a.Run(Spec("foresight_sched", 5));
  a.Run(Spec("rtc", 2, 99));  // other episode in between on the same cached Env
  const EpisodeRecord again = a.Run(Spec("foresight_sched", 5));
  EXPECT_EQ(NoWall(first), NoWall(again));
  EpisodeRunner b(testing::ScriptedSpec(), ShortEpisodes(60));
  EXPECT_EQ(NoWall(first), NoWall(b.Run(Spec("foresight_sched", 5))));
  // a different seed changes the actions, hence (in general) the record
  const EpisodeRecord other = b.Run(Spec("foresight_sched", 5, 8));
  EXPECT_EQ(other.seed, 8u);
}

TEST(EpisodeRunner, ForcedRenderingRendersOnlyOnVlmCalls) {
  RunnerOptions o = ShortEpisodes(20);
  o.force_render = true;
  EpisodeRunner runner(testing::ScriptedSpec(), o);
  const EpisodeRecord r = runner.Run(Spec("foresight", 3));
  EXPECT_EQ(runner.counters().renders, r.vlm_calls);
  EXPECT_LT(r.vlm_calls, 20);
}

// The hooked loop (the real-time calibration's dry run) takes the same steps as Run's: its
// requests land where Run's record puts them, and the hook can end it early.
TEST(DriveEpisode, HookSeesEveryStepAndRequestAndCanStop) {
  EpisodeRunner runner(testing::ScriptedSpec(), ShortEpisodes(50));
  const EpisodeSpec spec = Spec("rtc", 3);
  const EpisodeRecord rec = runner.Run(spec);
  const sim::TaskSpec& task = sim::FindTask(spec.task_id);
  sim::Episode& episode = runner.StartFor(task, spec.init_index);
  Policy& policy = runner.PolicyForEpisode(spec.method);
  auto sched = runner.MakeScheduler(spec, task.instruction, policy);
  episode.Reset();
  std::vector<std::int64_t> request_steps;
  std::int64_t seen = 0;
  const DriveResult full =
      DriveEpisode(episode, *sched, false, 50, [&](std::int64_t step, double ms, bool requested) {
        EXPECT_EQ(step, seen++);
        EXPECT_GE(ms, 0.0);
        if (requested) request_steps.push_back(step);
        return true;
      });
  EXPECT_EQ(full.steps, 50);
  EXPECT_EQ(full.renders, 0);
  EXPECT_EQ(seen, 50);
  EXPECT_EQ(static_cast<int>(request_steps.size()), rec.expert_calls);
  ASSERT_FALSE(request_steps.empty());
  EXPECT_EQ(request_steps.front(), 0);

  auto again = runner.MakeScheduler(spec, task.instruction, policy);
  episode.Reset();
  const DriveResult cut = DriveEpisode(episode, *again, false, 50,
                                       [](std::int64_t step, double, bool) { return step < 6; });
  EXPECT_EQ(cut.steps, 7);  // the hook ends the loop after the step it returned false for
}

// `foresight render --sweep` draws every step from Run's hook: rendering there leaves the
// episode as it was, and a hook that stops ends it as a step cap does.
TEST(EpisodeRunner, RunsHookRendersWithoutChangingTheEpisode) {
  EpisodeRunner runner(testing::ScriptedSpec(), ShortEpisodes(40));
  const EpisodeSpec spec = Spec("foresight_sched", 3);
  const EpisodeRecord plain = runner.Run(spec);
  sim::Episode& episode = runner.StartFor(sim::FindTask(spec.task_id), spec.init_index);
  int frames = 0;
  const EpisodeRecord drawn = runner.Run(spec, [&](std::int64_t, double, bool) {
    frames += episode.Observe(true).agentview.empty() ? 0 : 1;
    return true;
  });
  EXPECT_EQ(frames, 40);
  EXPECT_EQ(NoWall(plain), NoWall(drawn));
  const EpisodeRecord cut =
      runner.Run(spec, [](std::int64_t step, double, bool) { return step < 9; });
  EXPECT_EQ(cut.steps, 10);
  EXPECT_EQ(cut.failure_reason, "step_cap");
}

TEST(EpisodeRunner, BadSpecsThrow) {
  EpisodeRunner runner(testing::ScriptedSpec(), ShortEpisodes(5));
  EpisodeSpec s = Spec("nope", 1);
  EXPECT_THROW(runner.Run(s), Error);
  s = Spec("naive_async", 12);  // Delta >= chunk length
  EXPECT_THROW(runner.Run(s), Error);
  s = Spec("rtc", 1);
  s.theta = -0.5;  // theta only for foresight_sched
  EXPECT_THROW(runner.Run(s), Error);
}

TEST(PolicyFactory, RegistryAndErrors) {
  EXPECT_EQ(PolicyNames().front(), "scripted");
  EXPECT_THROW(FindPolicy("nope"), Error);
  PolicyEntry e{"test_dummy",
                "x",
                true,
                true,
                [](const YamlFields&) {
                  return std::unique_ptr<Policy>(CreatePolicy(testing::ScriptedSpec()));
                },
                /*fingerprint=*/{}};
  RegisterPolicy(e);
  EXPECT_THROW(RegisterPolicy(e), Error);
  EXPECT_TRUE(FindPolicy("test_dummy").needs_images);
  YAML::Node n = YAML::Load("{name: scripted, config: {chunk_len: 0}}");
  try {
    CreatePolicy(ParsePolicySpec(YamlFields(n, "p.yaml")));
    FAIL() << "expected an error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("chunk_len"), std::string::npos) << err.what();
  }
  n = YAML::Load("{name: scripted, emulate_latency_ms: {vlm_ms: 10}}");
  const PolicySpec s = ParsePolicySpec(YamlFields(n, "p.yaml"));
  EXPECT_EQ(s.emulate_vlm_ms, 10.0);
}

TEST(DeviceProfile, OrinAt20HzGivesPaperLatencies) {
  const DeviceProfile p = LoadDeviceProfile(RepoPath("configs/devices/orin_30w.yaml"));
  EXPECT_EQ(p.device, "orin_30w");
  const LatencyModel m = DeviceLatency(p, "naive", 20.0);
  EXPECT_EQ(m.latency_steps, 46);         // ceil(2289.4 ms * 20 Hz)
  EXPECT_EQ(m.expert_latency_steps, 23);  // ceil(1102.2 ms * 20 Hz)
  EXPECT_THROW(DeviceLatency(p, "optimized", 20.0), Error);
  const std::string dir = testing::TempDir("device");
  const std::string bad = testing::WriteFile(
      dir + "/bad.yaml", "device: x\npaths:\n  naive: {vit_ms: -1, llm_ms: 1, expert_ms: 1}\n");
  try {
    LoadDeviceProfile(bad);
    FAIL() << "expected an error";
  } catch (const Error& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("bad.yaml:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("vit_ms"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace foresight
