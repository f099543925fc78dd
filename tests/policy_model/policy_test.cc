#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "policy/pi05/pi05_policy.h"
#include "tests/policy_model/test_util.h"

namespace foresight::pi05 {
namespace {

Observation Obs(int seed = 1) { return testing::RandomObservation(seed); }

std::unique_ptr<Pi05Policy> TinyPolicy(bool state = false) {
  Pi05Config cfg = testing::TinyConfig();
  cfg.state_conditioning = state;
  auto p = MakeRandomPi05Policy(cfg, 3);
  // Random (non-faithful) weights so time, future tokens and state all matter.
  p->model()->InitParameters({3, false});
  return p;
}

TEST(Pi05PolicyTest, SameSeedSameActionsBitForBit) {
  auto policy = TinyPolicy();
  EXPECT_EQ(policy->capabilities().chunk_len, 6);
  EXPECT_TRUE(policy->capabilities().future_correction);
  auto prefix = policy->EncodePrefix(Obs(), "pick up the bowl");
  DenoiseRequest req;
  req.noise_seed = 42;
  ActionChunk a = policy->Denoise(*prefix, req);
  ActionChunk b = policy->Denoise(*prefix, req);
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a, b);
  auto prefix2 = policy->EncodePrefix(Obs(), "pick up the bowl");
  EXPECT_EQ(policy->Denoise(*prefix2, req), a);
  req.noise_seed = 43;
  EXPECT_NE(policy->Denoise(*prefix, req), a);
  EXPECT_NE(policy->Denoise(*policy->EncodePrefix(Obs(), "open the drawer"), DenoiseRequest{}),
            policy->Denoise(*prefix, DenoiseRequest{}));
}

TEST(Pi05PolicyTest, MissingCameraIsMasked) {
  auto policy = TinyPolicy();
  Observation o = Obs();
  o.wrist = ImageU8{};
  PrefixInputs in = policy->MakePrefixInputs(o, "x");
  EXPECT_TRUE(in.image_masks[0][0].item<bool>());
  EXPECT_FALSE(in.image_masks[0][1].item<bool>());
  EXPECT_EQ(in.tokens[0][0].item<int64_t>(), 2);  // BOS
  EXPECT_TRUE(in.token_mask[0][1].item<bool>());
  EXPECT_FALSE(in.token_mask[0][2].item<bool>());
  EXPECT_LE(in.images.max().item<float>(), 1.f);
  EXPECT_GE(in.images.min().item<float>(), -1.f);
}

TEST(Pi05PolicyTest, FutureTokensAndGuidance) {
  auto policy = TinyPolicy();
  auto prefix = policy->EncodePrefix(Obs(), "pick");
  ActionChunk committed(3, NoOpAction());
  FuturePrediction fp = policy->PredictFuture(*prefix, Obs().proprio, committed);
  ASSERT_NE(fp.tokens, nullptr);
  EXPECT_TRUE(std::isfinite(fp.confidence));
  DenoiseRequest req;
  ActionChunk plain = policy->Denoise(*prefix, req);
  req.future = fp.tokens.get();
  ActionChunk with_future = policy->Denoise(*prefix, req);
  EXPECT_NE(plain, with_future);
  // RTC: guidance toward a target moves the guided indices toward it.
  InpaintGuidance g;
  g.target.assign(6, Action{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5});
  g.weights = {1, 1, 1, 0.5, 0, 0};
  DenoiseRequest greq;
  greq.guidance = &g;
  ActionChunk guided = policy->Denoise(*prefix, greq);
  double e_plain = 0, e_guided = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < kActionDim; ++j) {
      e_plain += std::pow(plain[i][j] - 0.5, 2);
      e_guided += std::pow(guided[i][j] - 0.5, 2);
    }
  }
  EXPECT_LT(e_guided, 0.5 * e_plain);
  ActionChunk too_long(20, NoOpAction());
  EXPECT_THROW(policy->PredictFuture(*prefix, Obs().proprio, too_long), Error);
}

// FutureSource::kCurrent ("no change"): the tokens are reducer(H_t), the same whatever the
// committed actions, while the module's prediction depends on them.
TEST(Pi05PolicyTest, CurrentFutureSourceIgnoresTheCommittedActions) {
  auto policy = TinyPolicy();
  auto prefix = policy->EncodePrefix(Obs(), "pick");
  ActionChunk few(2, NoOpAction()), many(6, Action{0.3, -0.2, 0.1, 0, 0, 0, 1});
  auto mu = [&](const ActionChunk& c) {
    FuturePrediction fp = policy->PredictFuture(*prefix, Obs().proprio, c);
    return static_cast<const Pi05FutureTokens&>(*fp.tokens).mu.clone();
  };
  const torch::Tensor pred_few = mu(few), pred_many = mu(many);
  EXPECT_FALSE(torch::equal(pred_few, pred_many));
  policy->set_future_source(Pi05Policy::FutureSource::kCurrent);
  const torch::Tensor cur_few = mu(few), cur_many = mu(many);
  EXPECT_TRUE(torch::equal(cur_few, cur_many));
  EXPECT_FALSE(torch::equal(cur_few, pred_few));
  EXPECT_EQ(cur_few.sizes(), pred_few.sizes());
}

TEST(Pi05PolicyTest, StateConditioning) {
  auto policy = TinyPolicy(/*state=*/true);
  EXPECT_TRUE(policy->capabilities().state_conditioning);
  auto prefix = policy->EncodePrefix(Obs(), "pick");
  Proprio s1 = Obs().proprio, s2 = s1;
  s2[0] += 1.0;
  DenoiseRequest req;
  req.state = &s1;
  ActionChunk a = policy->Denoise(*prefix, req);
  req.state = &s2;
  EXPECT_NE(policy->Denoise(*prefix, req), a);
  req.state = nullptr;
  EXPECT_THROW(policy->Denoise(*prefix, req), Error);
  auto plain = TinyPolicy(false);
  auto pp = plain->EncodePrefix(Obs(), "pick");
  req.state = &s1;
  EXPECT_THROW(plain->Denoise(*pp, req), Error);
}

double MaxDiff(const ActionChunk& a, const ActionChunk& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    for (int j = 0; j < kActionDim; ++j) d = std::max(d, std::abs(a[i][j] - b[i][j]));
  }
  return d;
}

// Batched calls (parallel environments) give each row what its single call gives.
TEST(Pi05PolicyTest, BatchRowsMatchSingleCalls) {
  for (bool state : {false, true}) {
    auto policy = TinyPolicy(state);
    const std::vector<Observation> obs = {Obs(1), Obs(2), Obs(3)};
    const std::vector<std::string> prompts = {"pick up the bowl", "open", "put it on the plate"};
    auto batch = policy->EncodePrefixBatch({&obs[0], &obs[1], &obs[2]}, prompts);
    ASSERT_EQ(batch.size(), 3u);
    std::vector<std::unique_ptr<PrefixState>> single;
    for (int i = 0; i < 3; ++i) single.push_back(policy->EncodePrefix(obs[i], prompts[i]));

    auto futures = policy->PredictFutureBatch({batch[0].get(), batch[1].get(), batch[2].get()},
                                              {obs[0].proprio, obs[1].proprio, obs[2].proprio},
                                              {ActionChunk(1), ActionChunk(3), ActionChunk(5)});
    ASSERT_EQ(futures.size(), 3u);
    InpaintGuidance g;
    g.target.assign(6, Action{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5});
    g.weights = {1, 1, 1, 0.5, 0, 0};
    // Rows of three kinds, interleaved: plain, future tokens, RTC guidance (+ state).
    std::vector<DenoiseRequest> reqs(6);
    for (int i = 0; i < 6; ++i) {
      reqs[i].noise_seed = static_cast<std::uint64_t>(10 + i);
      if (state) reqs[i].state = &obs[i % 3].proprio;
    }
    reqs[1].future = futures[1].tokens.get();
    reqs[4].future = futures[2].tokens.get();
    reqs[2].guidance = &g;
    reqs[5].guidance = &g;
    std::vector<const PrefixState*> rows = {batch[0].get(), batch[1].get(), batch[2].get(),
                                            batch[1].get(), batch[2].get(), batch[0].get()};
    std::vector<ActionChunk> got = policy->DenoiseBatch(rows, reqs);
    ASSERT_EQ(got.size(), 6u);
    for (int i = 0; i < 6; ++i) {
      const int o = i == 5 ? 0 : (i < 3 ? i : i - 2);
      DenoiseRequest r = reqs[i];
      FuturePrediction f;
      if (r.future != nullptr) {
        f = policy->PredictFuture(*single[o], obs[o].proprio, ActionChunk(i == 1 ? 3 : 5));
        EXPECT_NEAR(f.confidence, futures[i == 1 ? 1 : 2].confidence, 1e-5);
        r.future = f.tokens.get();
      }
      EXPECT_LT(MaxDiff(got[i], policy->Denoise(*single[o], r)), 1e-5)
          << "row " << i << " state " << state;
    }
    // A row differs from its neighbours: the batch does not mix rows.
    EXPECT_GT(MaxDiff(got[0], got[3]), 1e-3);
  }
}

}  // namespace
}  // namespace foresight::pi05
