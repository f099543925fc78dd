// foresight and foresight_sched: which observation, horizon and latency each request uses.
#include <gtest/gtest.h>

#include "policy/schedulers/foresight_sched/foresight_sched.h"
#include "tests/schedulers/test_world.h"

namespace foresight::testing {
namespace {

TEST(Foresight, ChunkIsPredictedForItsStartStep) {
  const Trace tr = RunEpisode("foresight", "", MakeLatencyModel(3), 50, 8);
  for (size_t k = 0; k < tr.calls.size(); ++k) {
    const auto& r = tr.stats.requests[k];
    EXPECT_TRUE(tr.calls[k].used_future);
    EXPECT_EQ(r.kind, RequestKind::kFull);
    EXPECT_EQ(r.release_step - r.issue_step, 3);
    EXPECT_EQ(tr.calls[k].tag, static_cast<double>(r.release_step));  // o_t + 3 committed
    EXPECT_DOUBLE_EQ(r.confidence, -0.3);                             // fake: -0.1 * horizon
  }
  EXPECT_EQ(tr.stats.vlm_calls, tr.stats.correction_calls);
  EXPECT_DOUBLE_EQ(tr.stats.step_confidence[20], -0.3);
}

ScriptedPolicyConfig WithConfidence(std::vector<double> kappas) {
  ScriptedPolicyConfig cfg;
  cfg.confidence = [kappas](int call, int) { return kappas[call % kappas.size()]; };
  return cfg;
}

TEST(ForesightSched, SkipsTheVlmExactlyWhenConfidenceExceedsTheta) {
  const std::vector<double> kappas = {-0.2, -0.9, -0.1, -0.6, -0.4, -1.5, -0.5, 0.3};
  const LatencyModel lat = MakeLatencyModel(6);  // Delta_ae = 2
  const Trace tr =
      RunEpisode("foresight_sched", "{theta: -0.5}", lat, 120, 3, WithConfidence(kappas));
  const auto& req = tr.stats.requests;
  ASSERT_GE(req.size(), 10u);
  EXPECT_EQ(req[0].kind, RequestKind::kFull);
  // Algorithm 1: the first decision uses the initial confidence 0.0 > theta
  EXPECT_EQ(req[1].kind, RequestKind::kExpertOnly);
  int skips = 0;
  for (size_t k = 1; k < req.size(); ++k) {
    const double c = k == 1 ? 0.0 : kappas[(k - 1) % kappas.size()];
    const RequestKind want = c > -0.5 ? RequestKind::kExpertOnly : RequestKind::kFull;
    EXPECT_EQ(req[k].kind, want) << "request " << k << " after kappa " << c;
    EXPECT_EQ(req[k].release_step - req[k].issue_step, want == RequestKind::kFull ? 6 : 2);
    // continuous: each request is issued when the previous lands
    EXPECT_EQ(req[k].issue_step, req[k - 1].release_step);
    skips += want == RequestKind::kExpertOnly;
  }
  EXPECT_EQ(tr.stats.vlm_calls, static_cast<int>(req.size()) - skips);
  EXPECT_EQ(tr.stats.correction_calls, static_cast<int>(req.size()));
  EXPECT_EQ(tr.renders, tr.stats.vlm_calls);
}

TEST(ForesightSched, ExpertOnlyPredictsFromTheLastPrefixOverTheWholeHistory) {
  const Trace tr = RunEpisode("foresight_sched", "{theta: -100}", MakeLatencyModel(6), 60, 5);
  const auto& req = tr.stats.requests;
  ASSERT_GE(req.size(), 4u);
  for (size_t k = 1; k < req.size(); ++k) {
    EXPECT_EQ(req[k].kind, RequestKind::kExpertOnly);
    EXPECT_EQ(req[k].obs_step, 0);  // the prefix stays the first observation
    // the fake's tag is prefix tag + history length = the chunk's start step
    EXPECT_EQ(tr.calls[k].tag, static_cast<double>(req[k].release_step));
  }
  EXPECT_EQ(tr.stats.vlm_calls, 1);
  // reaction: the camera observation ages, the request age stays below Delta_ae + chunk use
  EXPECT_GT(tr.stats.step_obs_age.back(), 40);
  EXPECT_LE(tr.stats.step_request_age.back(), 4);
}

// A correction module trained for Delta <= 10 bounds the history an expert-only request may
// predict over: confident or not, the VLM runs again before the history outgrows it.
TEST(ForesightSched, RefreshesThePrefixBeforeTheCorrectionHorizon) {
  ScriptedPolicyConfig pcfg;
  pcfg.capabilities.max_future_steps = 10;
  const Trace tr = RunEpisode("foresight_sched", "{theta: -100}", MakeLatencyModel(6), 80, 5, pcfg);
  const auto& req = tr.stats.requests;
  ASSERT_GE(req.size(), 8u);
  for (const auto& r : req) {
    if (r.kind == RequestKind::kExpertOnly) {
      EXPECT_LE(r.release_step - r.obs_step, 10) << r.issue_step;
    }
  }
  EXPECT_GT(tr.stats.vlm_calls, 3);
  EXPECT_LT(tr.stats.vlm_calls, static_cast<int>(req.size()));
  // Delta beyond the horizon is a configuration error, named at Reset.
  pcfg.capabilities.max_future_steps = 4;
  EXPECT_THROW(RunEpisode("foresight_sched", "{}", MakeLatencyModel(6), 5, 1, pcfg), Error);
  EXPECT_THROW(RunEpisode("foresight", "{}", MakeLatencyModel(6), 5, 1, pcfg), Error);
  EXPECT_NO_THROW(RunEpisode("foresight", "{}", MakeLatencyModel(4), 5, 1, pcfg));
}

TEST(ForesightSched, RelativeModeAndRoundCap) {
  const std::vector<double> kappas = {-1.0, -1.2, -1.5, -0.2};
  const Trace tr = RunEpisode("foresight_sched", "{threshold_mode: relative, kappa_delta: 0.4}",
                              MakeLatencyModel(6), 80, 3, WithConfidence(kappas));
  const auto& req = tr.stats.requests;
  // kappa0 = -1.0 (full); -1.2 >= -1.4 skip; -1.5 < -1.4 -> full (kappa0 = -0.2)...
  ASSERT_GE(req.size(), 4u);
  EXPECT_EQ(req[1].kind, RequestKind::kExpertOnly);
  EXPECT_EQ(req[2].kind, RequestKind::kExpertOnly);
  EXPECT_EQ(req[3].kind, RequestKind::kFull);
  const Trace capped = RunEpisode("foresight_sched", "{theta: -100, max_expert_rounds: 2}",
                                  MakeLatencyModel(6), 80, 3);
  for (size_t k = 0; k < capped.stats.requests.size(); ++k) {
    EXPECT_EQ(capped.stats.requests[k].kind,
              k % 3 == 0 ? RequestKind::kFull : RequestKind::kExpertOnly)
        << k;
  }
}

TEST(ForesightSched, ZeroExpertLatencyMixesWithFullRequests) {
  // Delta_ae = 0: an expert-only chunk lands at once and may be followed in the same step by a
  // full request; committed actions still hold (the engine checks every step)
  const Trace tr = RunEpisode("foresight_sched", "{theta: -0.5}", MakeLatencyModel(3, 0), 90, 2,
                              WithConfidence({-0.1, -0.9, -0.2, -0.3}));
  int expert = 0, full = 0;
  for (const auto& r : tr.stats.requests) {
    (r.kind == RequestKind::kExpertOnly ? expert : full) += 1;
    EXPECT_EQ(r.release_step - r.issue_step, r.kind == RequestKind::kFull ? 3 : 0);
  }
  EXPECT_GT(expert, 0);
  EXPECT_GT(full, 1);
}

TEST(ForesightSched, NeverSkipsWhenExpertIsNotFaster) {
  const Trace tr = RunEpisode("foresight_sched", "{theta: -100}", MakeLatencyModel(1), 40, 5);
  for (const auto& r : tr.stats.requests) EXPECT_EQ(r.kind, RequestKind::kFull);
  EXPECT_EQ(tr.stats.pause_steps, 1);
}

TEST(ForesightSched, ConfidentIsStrictlyAboveTheta) {
  ForesightSchedScheduler::Config cfg;
  cfg.theta = -0.5;
  EXPECT_TRUE(ForesightSchedScheduler::Confident(cfg, -0.49, 0));
  EXPECT_FALSE(ForesightSchedScheduler::Confident(cfg, -0.5, 0));
}

// The world's proprio before each executed action of `tr` (the test world integrates position
// only).
std::vector<Proprio> WorldStates(const Trace& tr) {
  TestWorld replay;
  std::vector<Proprio> q;
  for (const Action& a : tr.actions) {
    q.push_back(replay.CurrentProprio());
    replay.Apply(a);
  }
  return q;
}

// future_state: the expert also gets the state estimate at its chunk's start (the test world
// moves exactly as the estimate with pos_scale_m 0.05), next to the future tokens.
TEST(Foresight, FutureStateGivesTheExpertTheStateAtChunkStart) {
  const int steps = 50;
  const Trace off = RunEpisode("foresight", "", MakeLatencyModel(4), steps, 8);
  for (const auto& call : off.calls) EXPECT_FALSE(call.used_state);
  const Trace tr = RunEpisode("foresight", "{future_state: true, pos_scale_m: 0.05}",
                              MakeLatencyModel(4), steps, 8);
  const std::vector<Proprio> world = WorldStates(tr);
  ASSERT_GE(tr.calls.size(), 3u);
  for (size_t k = 0; k < tr.calls.size(); ++k) {
    const auto& r = tr.stats.requests[k];
    EXPECT_TRUE(tr.calls[k].used_state);
    EXPECT_TRUE(tr.calls[k].used_future);
    if (r.release_step >= steps) continue;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(tr.calls[k].proprio[j], world[r.release_step][j], 1e-12);
  }
}

TEST(ForesightSched, FutureStateFollowsTheWholeHistory) {
  const int steps = 60;
  const Trace tr =
      RunEpisode("foresight_sched", "{theta: -100, future_state: true, pos_scale_m: 0.05}",
                 MakeLatencyModel(6), steps, 5);
  const std::vector<Proprio> world = WorldStates(tr);
  ASSERT_GE(tr.stats.requests.size(), 4u);
  int expert_only = 0;
  for (size_t k = 0; k < tr.calls.size(); ++k) {
    const auto& r = tr.stats.requests[k];
    EXPECT_TRUE(tr.calls[k].used_state);
    expert_only += r.kind == RequestKind::kExpertOnly;
    if (r.release_step >= steps) continue;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(tr.calls[k].proprio[j], world[r.release_step][j], 1e-12);
  }
  EXPECT_GE(expert_only, 3);
}

TEST(Foresight, FutureStateNeedsAStateConditionedPolicy) {
  ScriptedPolicyConfig cfg;
  cfg.capabilities.state_conditioning = false;
  for (const char* name : {"foresight", "foresight_sched"}) {
    ScriptedPolicy policy(cfg);
    try {
      CreateScheduler(name, YAML::Load("{future_state: true}"), policy);
      ADD_FAILURE() << name << " accepted future_state without a state input";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("future_state"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(CreateScheduler(name, YAML::Load("{future_state: false}"), policy));
  }
}

}  // namespace
}  // namespace foresight::testing
