// RTC's soft mask and the alignment of its guidance targets.
#include "policy/schedulers/rtc/rtc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/schedulers/test_world.h"

namespace foresight::testing {
namespace {

TEST(RtcMask, MatchesWorkedExample) {
  // peers-and-perf.md 2.2: H = 50, s = 25, d = 5
  const auto w = RtcPrefixWeights(50, 5, 25, RtcSchedule::kExp);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(w[i], 1.0);
  const double expected[] = {0.882, 0.775, 0.677, 0.587, 0.507, 0.433};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(w[5 + k], expected[k], 1e-3) << k;
  EXPECT_NEAR(w[19], 0.055, 1e-3);
  EXPECT_NEAR(w[22], 0.013, 1e-3);
  EXPECT_NEAR(w[24], 0.001, 1e-3);
  for (int i = 25; i < 50; ++i) EXPECT_EQ(w[i], 0.0);
}

TEST(RtcMask, LinearHardAndDegenerateCases) {
  const auto lin = RtcPrefixWeights(10, 2, 5, RtcSchedule::kLinear);
  EXPECT_DOUBLE_EQ(lin[2], 0.75);
  EXPECT_DOUBLE_EQ(lin[4], 0.25);
  EXPECT_EQ(lin[5], 0.0);
  const auto hard = RtcPrefixWeights(10, 3, 5, RtcSchedule::kHard);
  EXPECT_EQ(hard, (std::vector<double>{1, 1, 1, 0, 0, 0, 0, 0, 0, 0}));
  // H - s < d: the start is pushed down to H - s
  const auto clipped = RtcPrefixWeights(10, 6, 7, RtcSchedule::kExp);
  EXPECT_EQ(clipped, (std::vector<double>{1, 1, 1, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_THROW(RtcPrefixWeights(10, 1, 11, RtcSchedule::kExp), Error);
}

TEST(RtcMask, GuidanceWeightClipsAtBeta) {
  // peers-and-perf.md 2.2: n = 10, beta = 5 at tau = 0, 0.1, ..., 0.9
  const double expected[] = {5, 5, 4.25, 2.76, 2.17, 2.00, 2.17, 2.76, 4.25, 5};
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(RtcGuidanceWeight(0.1 * k, 5.0), expected[k], 5e-3);
}

TEST(Rtc, GuidanceTargetsAreThePreviousChunkAtTheSameStep) {
  PlacedChunk prev;
  prev.start_step = 100;
  prev.usable_end = 110;
  for (int i = 0; i < 10; ++i) prev.actions.push_back(Action{0.01 * i, 0, 0, 0, 0, 0, 1});
  const ActionChunk committed = {prev.actions[5], prev.actions[6]};  // request at 105, d = 2
  RtcScheduler::Config cfg;
  const InpaintGuidance g = RtcScheduler::BuildGuidance(105, committed, &prev, 10, 2, cfg);
  EXPECT_EQ(g.max_weight, 5.0);
  // H - s = 8: indices 0..4 lie on the previous chunk (steps 105..109), 5..7 beyond it
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.target[i], prev.actions[5 + i]) << i;
  EXPECT_EQ(g.weights[0], 1.0);
  EXPECT_EQ(g.weights[1], 1.0);
  EXPECT_GT(g.weights[4], 0.0);
  for (int i = 5; i < 10; ++i) EXPECT_EQ(g.weights[i], 0.0) << i;
}

TEST(Rtc, ExecutedStreamMatchesGuidedChunks) {
  // s = 5, Delta = 2: requests every 5 steps, weights 1 1 .49 .19 .04 0 ...
  const Trace tr = RunEpisode("rtc", "{exec_horizon: 5}", MakeLatencyModel(2), 40, 9);
  ASSERT_GE(tr.calls.size(), 3u);
  // before the first chunk only the committed band (the robot's 2 hold steps) is guided
  ASSERT_TRUE(tr.calls[0].used_guidance);
  EXPECT_EQ(tr.calls[0].guidance_weights, (std::vector<double>{1, 1, 0, 0, 0, 0, 0, 0, 0, 0}));
  for (size_t k = 1; k < tr.calls.size(); ++k) {
    ASSERT_TRUE(tr.calls[k].used_guidance);
    EXPECT_EQ(tr.calls[k].guidance_weights, RtcPrefixWeights(10, 2, 5, RtcSchedule::kExp));
    EXPECT_EQ(tr.stats.requests[k].issue_step, tr.stats.requests[k - 1].issue_step + 5);
  }
  // the chunk from the request at step 5 is used from step 7 with index 2, and blends toward
  // the previous chunk's actions for steps 7..9 with weights .49 .19 .04
  const auto& call = tr.calls[1];
  const ActionChunk raw =
      ScriptedPolicy::ChunkFor(call.tag, call.proprio, call.noise_seed, 10, 0.01);
  const ActionChunk raw0 = ScriptedPolicy::ChunkFor(tr.calls[0].tag, tr.calls[0].proprio,
                                                    tr.calls[0].noise_seed, 10, 0.01);
  const double w2 = call.guidance_weights[2];
  for (int j = 0; j < kActionDim; ++j) {
    EXPECT_DOUBLE_EQ(tr.actions[7][j], (1 - w2) * raw[2][j] + w2 * raw0[7][j]) << j;
  }
  EXPECT_EQ(tr.actions[10], raw[5]);  // unguided beyond H - s
}

}  // namespace
}  // namespace foresight::testing
