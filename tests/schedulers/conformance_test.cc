// Properties every registered scheduler must have, checked for each registry name.
#include <gtest/gtest.h>

#include "policy/schedulers/lazy_observation.h"
#include "tests/schedulers/test_world.h"

namespace foresight::testing {
namespace {

class Conformance : public ::testing::TestWithParam<std::string> {};

// Config that gives the scheduler the execution horizon `s` (sync: replan_steps).
std::string WithHorizon(const std::string& name, int s) {
  return name == "sync" ? "{replan_steps: " + std::to_string(s) + "}"
                        : "{exec_horizon: " + std::to_string(s) + "}";
}

TEST_P(Conformance, RunsOneShortEpisodeWithOneActionPerStep) {
  const Trace tr = RunEpisode(GetParam(), "", MakeLatencyModel(3), 60, 7);
  ASSERT_EQ(tr.actions.size(), 60u);
  EXPECT_EQ(tr.stats.step_confidence.size(), 60u);
  EXPECT_EQ(tr.stats.step_obs_age.size(), 60u);
  EXPECT_GE(tr.stats.vlm_calls, 1);
  EXPECT_GE(tr.stats.expert_calls, tr.stats.vlm_calls);
  EXPECT_EQ(tr.stats.expert_calls, static_cast<int>(tr.stats.requests.size()));
  EXPECT_EQ(tr.stats.vlm_calls, tr.renders);  // renders only for VLM calls
  for (const Action& a : tr.actions) {
    for (double v : a) EXPECT_TRUE(v >= -1.0 && v <= 1.0);
  }
}

// With zero latency and the same execution horizon, every scheduler issues the same requests
// on the same observations with the same seeds as sync, so the actions are identical: nothing
// is stale (no drop), the future state / future tokens equal the present ones, RTC has no
// overlap to guide (s = H) and foresight_sched never skips (skipping saves nothing).
TEST_P(Conformance, ZeroLatencyReproducesSyncFullHorizon) {
  const LatencyModel zero = MakeLatencyModel(0);
  const Trace sync = RunEpisode("sync", WithHorizon("sync", 10), zero, 57, 11);
  const Trace other = RunEpisode(GetParam(), WithHorizon(GetParam(), 10), zero, 57, 11);
  EXPECT_EQ(other.actions, sync.actions);
  EXPECT_EQ(other.stats.requests.size(), sync.stats.requests.size());
  EXPECT_EQ(other.stats.pause_steps, 0);
  EXPECT_EQ(sync.stats.pause_steps, 0);
}

// The same with s = 5 (openpi's replan_steps), except rtc: with s < H its soft mask guides the
// overlap with the previous chunk even at d = 0, by design.
TEST_P(Conformance, ZeroLatencyReproducesSyncHalfHorizon) {
  if (GetParam() == "rtc") GTEST_SKIP() << "rtc blends the overlap when s < H";
  const LatencyModel zero = MakeLatencyModel(0);
  const Trace sync = RunEpisode("sync", WithHorizon("sync", 5), zero, 43, 5);
  const Trace other = RunEpisode(GetParam(), WithHorizon(GetParam(), 5), zero, 43, 5);
  EXPECT_EQ(other.actions, sync.actions);
}

// Default configs at zero latency: every scheduler's default execution horizon becomes H
// (naive_async / rtc: H - Delta; foresight_sched: continuous falls back to H).
TEST_P(Conformance, ZeroLatencyDefaultsReproduceSyncWithReplanH) {
  if (GetParam() == "sync") GTEST_SKIP() << "sync's default replan_steps is openpi's 5";
  const LatencyModel zero = MakeLatencyModel(0);
  const Trace sync = RunEpisode("sync", WithHorizon("sync", 10), zero, 64, 13);
  const Trace other = RunEpisode(GetParam(), "", zero, 64, 13);
  EXPECT_EQ(other.actions, sync.actions);
}

TEST_P(Conformance, CommittedActionsAreNeverOverwritten) {
  for (int delta = 1; delta <= 9; ++delta) {
    const Trace tr = RunEpisode(GetParam(), "", MakeLatencyModel(delta), 80, 3);
    ASSERT_GE(tr.stats.requests.size(), 2u) << "delta " << delta;
    for (const RequestRecord& r : tr.stats.requests) {
      ASSERT_EQ(static_cast<std::int64_t>(r.committed.size()), r.release_step - r.issue_step);
      for (size_t k = 0; k < r.committed.size(); ++k) {
        const std::int64_t step = r.issue_step + static_cast<std::int64_t>(k);
        if (step >= 80) break;
        EXPECT_EQ(tr.actions[step], r.committed[k])
            << GetParam() << " delta " << delta << " step " << step;
      }
    }
  }
}

TEST_P(Conformance, SameSeedSameTraceOtherSeedOtherTrace) {
  const Trace a = RunEpisode(GetParam(), "", MakeLatencyModel(4), 70, 21);
  const Trace b = RunEpisode(GetParam(), "", MakeLatencyModel(4), 70, 21);
  const Trace c = RunEpisode(GetParam(), "", MakeLatencyModel(4), 70, 22);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.stats.step_obs_age, b.stats.step_obs_age);
  EXPECT_NE(a.actions, c.actions);
}

TEST_P(Conformance, RejectsUnknownConfigKeys) {
  ScriptedPolicy policy;
  EXPECT_THROW(CreateScheduler(GetParam(), YAML::Load("{no_such_field: 1}"), policy), Error);
}

INSTANTIATE_TEST_SUITE_P(AllSchedulers, Conformance, ::testing::ValuesIn(SchedulerNames()),
                         [](const auto& info) { return info.param; });

TEST(LazyObservation, RendersAtMostOncePerStep) {
  int renders = 0;
  LazyObservation obs(
      [&] {
        ++renders;
        Observation o;
        o.proprio[0] = 1.5;
        return o;
      },
      [] { return Proprio{2.5}; });
  EXPECT_EQ(obs.CurrentProprio()[0], 2.5);
  EXPECT_EQ(renders, 0);
  obs.Full();
  obs.Full();
  EXPECT_EQ(renders, 1);
  EXPECT_EQ(obs.CurrentProprio()[0], 1.5);
  obs.BeginStep();
  obs.Full();
  EXPECT_EQ(renders, 2);
  EXPECT_EQ(obs.renders(), 2);
}

TEST(Registry, UnknownNameListsKnownOnes) {
  ScriptedPolicy policy;
  try {
    CreateScheduler("nope", YAML::Node(), policy);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("foresight_sched"), std::string::npos);
  }
  EXPECT_EQ(SchedulerNames().front(), "sync");
}

TEST(Registry, MissingCapabilityIsAnError) {
  ScriptedPolicyConfig cfg;
  cfg.capabilities = PolicyCapabilities{10, false, false, false};
  ScriptedPolicy policy(cfg);
  EXPECT_NO_THROW(CreateScheduler("naive_async", YAML::Node(), policy));
  EXPECT_THROW(CreateScheduler("rtc", YAML::Node(), policy), Error);
  EXPECT_THROW(CreateScheduler("vlash", YAML::Node(), policy), Error);
  EXPECT_THROW(CreateScheduler("foresight", YAML::Node(), policy), Error);
  EXPECT_THROW(CreateScheduler("foresight_sched", YAML::Node(), policy), Error);
}

}  // namespace
}  // namespace foresight::testing
