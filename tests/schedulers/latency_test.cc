// The latency model and the virtual clock of sync / naive_async.
#include <gtest/gtest.h>

#include "tests/schedulers/test_world.h"

namespace foresight::testing {
namespace {

TEST(Latency, DefaultExpertLatencyIsCeilThird) {
  const int expected[] = {0, 1, 1, 1, 2, 2, 2, 3, 3, 3};
  for (int d = 0; d <= 9; ++d) EXPECT_EQ(DefaultExpertLatencySteps(d), expected[d]) << d;
  EXPECT_EQ(MakeLatencyModel(5).expert_latency_steps, 2);
  EXPECT_EQ(MakeLatencyModel(5, 4).expert_latency_steps, 4);
  EXPECT_THROW(MakeLatencyModel(-1), Error);
}

TEST(Latency, ProfileToStepsByCeiling) {
  // pi0.5 on Orin-50W (paper Table): ViT+LLM 783.3 ms, expert 536.8 ms; 10 Hz control.
  LatencyModel m = LatencyFromProfile({783.3, 536.8, 0.0}, 10.0);
  EXPECT_EQ(m.latency_steps, 14);                     // 1320.1 ms -> 13.2 steps -> 14
  EXPECT_EQ(m.expert_latency_steps, 6);               // 536.8 ms -> 5.4 -> 6
  m = LatencyFromProfile({200.0, 90.0, 10.0}, 10.0);  // exact multiples do not round up
  EXPECT_EQ(m.latency_steps, 3);
  EXPECT_EQ(m.expert_latency_steps, 1);
  EXPECT_THROW(LatencyFromProfile({1, 1, 1}, 0.0), Error);
  EXPECT_THROW(LatencyFromProfile({-1, 1, 1}, 10.0), Error);
}

TEST(VirtualClock, SyncPausesDeltaStepsPerChunk) {
  // the timing diagram of sync.h: H = 10, replan 5, Delta = 2
  const Trace tr = RunEpisode("sync", "{replan_steps: 5}", MakeLatencyModel(2), 21, 1);
  std::vector<std::int64_t> issues, releases;
  for (const auto& r : tr.stats.requests) {
    issues.push_back(r.issue_step);
    releases.push_back(r.release_step);
  }
  EXPECT_EQ(issues, (std::vector<std::int64_t>{0, 7, 14}));
  EXPECT_EQ(releases, (std::vector<std::int64_t>{2, 9, 16}));
  EXPECT_EQ(tr.stats.pause_steps, 6);
  // executed: hold hold c0[0..4] hold hold c1[0..4] ...
  const auto& c0 =
      ScriptedPolicy::ChunkFor(0.0, tr.calls[0].proprio, tr.calls[0].noise_seed, 10, 0.01);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(tr.actions[2 + i], c0[i]);
  EXPECT_EQ(tr.actions[0], HoldAction(nullptr));
  EXPECT_EQ(tr.actions[7][6], c0[4][6]);  // a hold keeps the gripper command
  EXPECT_EQ(tr.stats.step_obs_age[2], 2);
  EXPECT_EQ(tr.stats.step_obs_age[6], 6);
  EXPECT_EQ(tr.stats.step_obs_age[7], -1);
}

TEST(VirtualClock, NaiveAsyncDropsStaleActions) {
  // naive_async.h diagram: H = 10, Delta = 3, s = 7
  const Trace tr = RunEpisode("naive_async", "", MakeLatencyModel(3), 30, 2);
  std::vector<std::int64_t> issues;
  for (const auto& r : tr.stats.requests) issues.push_back(r.issue_step);
  EXPECT_EQ(issues, (std::vector<std::int64_t>{0, 7, 14, 21, 28}));
  EXPECT_EQ(tr.stats.pause_steps, 3);  // only the first, blocking request
  // the chunk requested at 7 (observation tag 7) lands at 10 with index 3
  const auto& call = tr.calls[1];
  EXPECT_EQ(call.tag, 7.0);
  const ActionChunk c1 = ScriptedPolicy::ChunkFor(7.0, call.proprio, call.noise_seed, 10, 0.01);
  for (int i = 3; i < 10; ++i) EXPECT_EQ(tr.actions[7 + i], c1[i]) << i;
  EXPECT_EQ(tr.stats.step_obs_age[10], 3);
  EXPECT_EQ(tr.stats.step_obs_age[16], 9);
}

TEST(VirtualClock, NaiveAsyncPausesWhenDeltaExceedsHalfChunk) {
  // Delta = 7 > H - Delta = 3: a chunk lasts 3 steps, the next lands 7 after the request
  const Trace tr = RunEpisode("naive_async", "", MakeLatencyModel(7), 40, 2);
  EXPECT_EQ(tr.stats.requests[1].issue_step, 7);  // right at landing
  EXPECT_EQ(tr.stats.requests[2].issue_step, 14);
  // first wait (0..6), then 4 per cycle (10..13, 17..20, 24..27, 31..34) and 38..39
  EXPECT_EQ(tr.stats.pause_steps, 7 + 4 * 4 + 2);
}

TEST(VirtualClock, BadLatencyForChunkIsAnError) {
  ScriptedPolicy policy;
  auto s = CreateScheduler("naive_async", YAML::Node(), policy);
  EpisodeContext ctx;
  ctx.latency = MakeLatencyModel(10);
  EXPECT_THROW(s->Reset(ctx), Error);
  TestWorld w;
  EXPECT_THROW(s->Step(0, w), Error);  // never reset successfully
}

TEST(VirtualClock, StepsMustBeConsecutive) {
  ScriptedPolicy policy;
  auto s = CreateScheduler("sync", YAML::Node(), policy);
  s->Reset(EpisodeContext{});
  TestWorld w;
  s->Step(0, w);
  EXPECT_THROW(s->Step(2, w), Error);
}

}  // namespace
}  // namespace foresight::testing
