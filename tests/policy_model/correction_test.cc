#include "policy/correction/correction.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/policy_model/test_util.h"

namespace foresight::correction {
namespace {

using pi05::testing::MaxAbsDiff;

struct Fixture {
  pi05::Pi05Config cfg = pi05::testing::TinyConfig();
  FutureCorrection m{nullptr};
  torch::Tensor hidden, proprio, actions, mask, delta;
  explicit Fixture(int batch = 3) {
    m = FutureCorrection(cfg.correction, cfg.vlm.width, cfg.expert.width, cfg.action_dim,
                         cfg.proprio_dim);
    m->InitParameters(5, 0.1, /*faithful=*/false);
    m->to(torch::kDouble);
    torch::manual_seed(2);
    const int l = cfg.correction.max_prefix_len;
    hidden = torch::randn({batch, 20, cfg.vlm.width}, torch::kDouble);
    proprio = torch::randn({batch, cfg.proprio_dim}, torch::kDouble);
    actions = torch::randn({batch, l, cfg.action_dim}, torch::kDouble);
    mask = torch::zeros({batch, l}, torch::kBool);
    delta = torch::zeros({batch}, torch::kDouble);
    for (int b = 0; b < batch; ++b) {
      const int n = b * 2;  // 0, 2, 4 committed actions: delta = 0 included
      mask[b].narrow(0, 0, n).fill_(true);
      delta[b] = n;
    }
  }
};

TEST(CorrectionTest, ShapesAndConfidence) {
  Fixture f;
  torch::NoGradGuard ng;
  FutureOutput out = f.m->forward(f.hidden, f.proprio, f.actions, f.mask, f.delta);
  EXPECT_EQ(out.mu.sizes(), (std::vector<int64_t>{3, 4, f.cfg.expert.width}));
  EXPECT_EQ(out.logvar.sizes(), out.mu.sizes());
  EXPECT_TRUE(torch::isfinite(out.mu).all().item<bool>());
  torch::Tensor k = Confidence(out.logvar);
  EXPECT_EQ(k.sizes(), (std::vector<int64_t>{3}));
  EXPECT_NEAR(k[1].item<double>(), -out.logvar[1].mean().item<double>(), 1e-12);
  EXPECT_LE(out.logvar.abs().max().item<double>(), f.cfg.correction.logvar_clip);
}

// A residual head with a zero mean_head is exactly the "no change" predictor reducer(H_t); the
// same weights without the flag predict a constant instead.
TEST(CorrectionTest, ResidualHeadStartsAtNoChange) {
  Fixture f;
  f.cfg.correction.residual_mean = true;
  FutureCorrection r(f.cfg.correction, f.cfg.vlm.width, f.cfg.expert.width, f.cfg.action_dim,
                     f.cfg.proprio_dim);
  r->to(torch::kDouble);
  torch::NoGradGuard ng;
  auto src = f.m->named_parameters(true);
  for (auto& p : r->named_parameters(true)) p.value().copy_(src[p.key()]);
  r->future_head->mean_head->weight.zero_();
  r->future_head->mean_head->bias.zero_();
  FutureOutput out = r->forward(f.hidden, f.proprio, f.actions, f.mask, f.delta);
  EXPECT_EQ(MaxAbsDiff(out.mu, r->token_reducer->forward(f.hidden)), 0.0);
  FutureOutput direct = f.m->forward(f.hidden, f.proprio, f.actions, f.mask, f.delta);
  EXPECT_LT(MaxAbsDiff(out.logvar, direct.logvar), 1e-12);  // the flag leaves logvar alone
  EXPECT_GT(MaxAbsDiff(out.mu, direct.mu), 1e-3);
}

// The delta table starts at zero (a continued expert sees the tokens it was trained on), adds
// one learned row per delta, clamps delta to [0, max_prefix_len], and is absent without the flag.
TEST(CorrectionTest, DeltaTokensAddOneRowPerDelta) {
  Fixture f;
  torch::NoGradGuard ng;
  FutureOutput out = f.m->forward(f.hidden, f.proprio, f.actions, f.mask, f.delta);
  EXPECT_FALSE(f.m->delta_embed);
  EXPECT_TRUE(f.m->ExpertTokens(out.mu, f.delta).equal(out.mu));

  f.cfg.correction.delta_tokens = true;
  FutureCorrection d(f.cfg.correction, f.cfg.vlm.width, f.cfg.expert.width, f.cfg.action_dim,
                     f.cfg.proprio_dim);
  d->InitParameters(5, 0.1, /*faithful=*/false);
  d->to(torch::kDouble);
  ASSERT_TRUE(d->delta_embed);
  const int rows = f.cfg.correction.max_prefix_len + 1;
  EXPECT_EQ(d->delta_embed->weight.sizes(), (std::vector<int64_t>{rows, f.cfg.expert.width}));
  EXPECT_EQ(d->delta_embed->weight.abs().max().item<double>(), 0.0);
  EXPECT_TRUE(d->ExpertTokens(out.mu, f.delta).equal(out.mu));

  d->delta_embed->weight.copy_(
      torch::arange(rows, torch::kDouble).unsqueeze(1).expand({rows, f.cfg.expert.width}));
  torch::Tensor delta = torch::tensor({0.0, 3.0, 99.0}, torch::kDouble);
  torch::Tensor t = d->ExpertTokens(out.mu, delta) - out.mu;
  EXPECT_NEAR(t[0].abs().max().item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(t[1].min().item<double>(), 3.0, 1e-12);
  EXPECT_NEAR(t[1].max().item<double>(), 3.0, 1e-12);
  EXPECT_NEAR(t[2].min().item<double>(), rows - 1, 1e-12);  // clamped to max_prefix_len
  const torch::Tensor wrong = torch::zeros({2}, torch::kDouble);
  EXPECT_THROW(d->ExpertTokens(out.mu, wrong), Error);
}

TEST(CorrectionTest, MaskedActionsAndPaddingLengthDoNotMatter) {
  Fixture f;
  torch::NoGradGuard ng;
  FutureOutput a = f.m->forward(f.hidden, f.proprio, f.actions, f.mask, f.delta);
  torch::Tensor changed = f.actions.clone();
  changed.masked_fill_(f.mask.logical_not().unsqueeze(-1), 7.0);  // only masked slots
  FutureOutput b = f.m->forward(f.hidden, f.proprio, changed, f.mask, f.delta);
  EXPECT_LT(MaxAbsDiff(a.mu, b.mu), 1e-12);
  EXPECT_LT(MaxAbsDiff(a.logvar, b.logvar), 1e-12);
  // A shorter padded prefix (4 slots, enough for every sample) gives the same result.
  FutureOutput c = f.m->forward(f.hidden, f.proprio, f.actions.narrow(1, 0, 4),
                                f.mask.narrow(1, 0, 4), f.delta);
  EXPECT_LT(MaxAbsDiff(a.mu, c.mu), 1e-10);
  // A valid action, delta and proprio each matter.
  torch::Tensor act2 = f.actions.clone();
  act2[2][1] += 1.0;
  EXPECT_GT(MaxAbsDiff(f.m->forward(f.hidden, f.proprio, act2, f.mask, f.delta).mu[2], a.mu[2]), 1e-6);
  torch::Tensor d2 = f.delta + 1.0;
  EXPECT_GT(MaxAbsDiff(f.m->forward(f.hidden, f.proprio, f.actions, f.mask, d2).mu, a.mu), 1e-6);
  EXPECT_GT(MaxAbsDiff(f.m->forward(f.hidden, f.proprio * 2, f.actions, f.mask, f.delta).mu, a.mu),
            1e-6);
}

TEST(CorrectionTest, DeltaFeatures) {
  torch::Tensor d = DeltaFeatures(torch::tensor({2.0, -1.0}, torch::kDouble), 16);
  ASSERT_EQ(d.sizes(), (std::vector<int64_t>{2, 19}));
  EXPECT_DOUBLE_EQ(d[0][0].item<double>(), 2.0);
  EXPECT_DOUBLE_EQ(d[0][1].item<double>(), std::log1p(2.0));
  EXPECT_DOUBLE_EQ(d[0][2].item<double>(), 4.0);
  EXPECT_DOUBLE_EQ(d[1][0].item<double>(), 0.0);  // clamped at 0
  EXPECT_DOUBLE_EQ(d[1][11].item<double>(), 1.0);  // cos(0)
}

TEST(CorrectionTest, LossesAndGradients) {
  Fixture f;
  torch::Tensor target = f.m->Target(torch::randn({3, 20, f.cfg.vlm.width}, torch::kDouble));
  EXPECT_FALSE(target.requires_grad());
  FutureOutput out = f.m->forward(f.hidden, f.proprio, f.actions, f.mask, f.delta);
  torch::Tensor nll = GaussianNll(out.mu, out.logvar, target);
  torch::Tensor manual =
      (0.5 * ((target - out.mu).pow(2) / out.logvar.exp() + out.logvar)).mean();
  EXPECT_NEAR(nll.item<double>(), manual.item<double>(), 1e-12);
  auto [total, pred] = PaperConfidenceLoss(out.mu, out.logvar, target, 0.1);
  const double lp = (out.mu - target).flatten(1).norm(2, 1).mean().item<double>();
  EXPECT_NEAR(pred.item<double>(), lp, 1e-12);
  EXPECT_GT(total.item<double>(), pred.item<double>() - 1e-12);
  (nll + total).backward();
  for (const auto& p : f.m->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
  }
  EXPECT_GT(f.m->future_head->logvar_head->weight.grad().abs().sum().item<double>(), 0.0);
  EXPECT_GT(f.m->token_reducer->queries.grad().abs().sum().item<double>(), 0.0);
}

TEST(CorrectionTest, InitIsDeterministic) {
  Fixture a, b;
  auto pb = b.m->named_parameters();
  for (const auto& p : a.m->named_parameters()) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()]));
}

}  // namespace
}  // namespace foresight::correction
