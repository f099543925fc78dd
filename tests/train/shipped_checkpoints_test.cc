// The checkpoints the default sweep runs (checkpoints/) load with today's model code and infer:
// a model or loader change that breaks them fails here, not in a user's main job.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "core/paths.h"
#include "policy/train/checkpoint.h"
#include "tests/train/fixture.h"

namespace foresight::train {
namespace {

Observation TestObservation() {
  Observation o;
  o.agentview = testing::SquareImage(128, 0.3, -0.2, 0);
  o.wrist = testing::SquareImage(128, -0.1, 0.4, 1);
  o.proprio = {0.0, 0.0, 1.0, 3.1, 0.0, 0.0, 0.04, -0.04};
  return o;
}

void ExpectSaneChunk(const ActionChunk& chunk, int chunk_len, const std::string& what) {
  ASSERT_EQ(static_cast<int>(chunk.size()), chunk_len) << what;
  for (const Action& a : chunk) {
    for (double v : a) {
      EXPECT_TRUE(std::isfinite(v)) << what;
      EXPECT_LE(std::abs(v), 5.0) << what;  // denormalised LIBERO actions live in [-1, 1]
    }
  }
}

const char* kPrompt =
    "pick up the black bowl between the plate and the ramekin and place it on the plate";

TEST(ShippedCheckpoints, BaseLoadsAndInfers) {
  auto policy = LoadTrainedPolicy(RepoPath("checkpoints/base_small"));
  const PolicyCapabilities caps = policy->capabilities();
  EXPECT_FALSE(caps.state_conditioning);
  EXPECT_FALSE(caps.future_correction);
  auto prefix = policy->EncodePrefix(TestObservation(), kPrompt);
  DenoiseRequest req;
  req.noise_seed = 7;
  const ActionChunk a = policy->Denoise(*prefix, req);
  ExpectSaneChunk(a, caps.chunk_len, "base");
  EXPECT_EQ(a, policy->Denoise(*prefix, req)) << "same seed, same prefix: same actions";
}

// Sweep shards read one checkpoint at the same moment. Its model config once went through a
// temporary file named by content alone, and concurrent readers renamed each other's file
// away ("cannot rename", "cannot read YAML" on the device's 12-shard sweep).
TEST(ShippedCheckpoints, ConcurrentReadersOfOneCheckpoint) {
  constexpr int kThreads = 8;
  std::vector<std::string> errors(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([i, &errors] {
      try {
        for (int k = 0; k < 5; ++k) ReadCheckpointInfo(RepoPath("checkpoints/base_small"));
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    });
  }
  for (auto& t : threads) t.join();
  for (const std::string& e : errors) EXPECT_EQ(e, "");
}

TEST(ShippedCheckpoints, VlashTakesAState) {
  auto policy = LoadTrainedPolicy(RepoPath("checkpoints/vlash_small"));
  ASSERT_TRUE(policy->capabilities().state_conditioning);
  const Observation o = TestObservation();
  auto prefix = policy->EncodePrefix(o, kPrompt);
  DenoiseRequest req;
  req.state = &o.proprio;
  ExpectSaneChunk(policy->Denoise(*prefix, req), policy->capabilities().chunk_len, "vlash");
}

// The correction module's prediction for the state three committed actions after `o`.
FuturePrediction PredictThreeStepsAhead(Policy& policy, const PrefixState& prefix,
                                        const Observation& o) {
  const ActionChunk committed(3, Action{0.1, 0.0, -0.1, 0.0, 0.0, 0.0, -1.0});
  return policy.PredictFuture(prefix, o.proprio, committed);
}

TEST(ShippedCheckpoints, ForesightDeltaLoadsOnItsBaseAndPredicts) {
  auto policy = LoadTrainedPolicy(RepoPath("checkpoints/foresight_small"));
  const PolicyCapabilities caps = policy->capabilities();
  ASSERT_TRUE(caps.future_correction);
  const Observation o = TestObservation();
  auto prefix = policy->EncodePrefix(o, kPrompt);
  FuturePrediction f = PredictThreeStepsAhead(*policy, *prefix, o);
  ASSERT_NE(f.tokens, nullptr);
  EXPECT_TRUE(std::isfinite(f.confidence));
  DenoiseRequest req;
  req.future = f.tokens.get();
  ExpectSaneChunk(policy->Denoise(*prefix, req), caps.chunk_len, "foresight");
}

}  // namespace
}  // namespace foresight::train
