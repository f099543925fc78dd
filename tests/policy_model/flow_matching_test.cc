#include <gtest/gtest.h>

#include <cmath>

#include "policy/pi05/flow_matching.h"
#include "tests/policy_model/test_util.h"

namespace foresight::pi05 {
namespace {

using testing::MaxAbsDiff;
using testing::RandomPrefix;
using testing::RandomTinyModel;
using testing::TinyConfig;

TEST(FlowMatchingTest, FlowTimesAreBeta15Scaled) {
  Rng rng(3);
  std::vector<double> t = SampleFlowTimes(rng, 20000);
  double mean = 0, lo = 1, hi = 0;
  for (double x : t) {
    mean += x / t.size();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_NEAR(mean, 0.6 * 0.999 + 0.001, 0.01);  // E[Beta(1.5, 1)] = 0.6
  EXPECT_GE(lo, 0.001);
  EXPECT_LT(hi, 1.0);
  Rng again(3);
  EXPECT_EQ(SampleFlowTimes(again, 5), std::vector<double>(t.begin(), t.begin() + 5));
}

TEST(FlowMatchingTest, SeededNormalIsReproducible) {
  EXPECT_TRUE(torch::equal(SeededNormal(5, {2, 3}), SeededNormal(5, {2, 3})));
  EXPECT_FALSE(torch::equal(SeededNormal(5, {2, 3}), SeededNormal(6, {2, 3})));
}

TEST(FlowMatchingTest, TimeEmbeddingMatchesOpenpiFormula) {
  torch::Tensor e = TimeEmbedding(torch::tensor({0.25}, torch::kDouble), 8, 4e-3, 4.0, torch::kDouble);
  ASSERT_EQ(e.sizes(), (std::vector<int64_t>{1, 8}));
  for (int i = 0; i < 4; ++i) {
    const double period = 4e-3 * std::pow(1000.0, i / 3.0);
    EXPECT_NEAR(e[0][i].item<double>(), std::sin(2 * M_PI * 0.25 / period), 1e-12);
    EXPECT_NEAR(e[0][4 + i].item<double>(), std::cos(2 * M_PI * 0.25 / period), 1e-12);
  }
}

TEST(FlowMatchingTest, RtcWeights) {
  EXPECT_DOUBLE_EQ(RtcGuidanceWeight(1.0, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(RtcGuidanceWeight(0.0, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(RtcGuidanceWeight(0.5, 5.0), 2.0);
  EXPECT_DOUBLE_EQ(RtcGuidanceWeight(0.3, 50.0), RtcGuidanceWeight(0.7, 50.0));
  std::vector<double> w = RtcPrefixWeights(2, 3, 10, RtcSchedule::kLinear);
  EXPECT_EQ(w[0], 1.0);
  EXPECT_EQ(w[1], 1.0);
  EXPECT_DOUBLE_EQ(w[2], 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(w[6], 1.0 / 6.0);
  EXPECT_EQ(w[7], 0.0);
  std::vector<double> we = RtcPrefixWeights(2, 3, 10, RtcSchedule::kExp);
  EXPECT_NEAR(we[2], (5.0 / 6) * std::expm1(5.0 / 6) / std::expm1(1.0), 1e-15);
}

TEST(FlowMatchingTest, RtcVjpMatchesFiniteDifferences) {
  Pi05Config cfg = TinyConfig();
  Pi05Model m = RandomTinyModel(3, torch::kDouble);
  PrefixInputs in = RandomPrefix(cfg, 2, 1, 2, true, torch::kDouble);
  PrefixCache cache;
  {
    torch::NoGradGuard ng;
    cache = m->EncodePrefix(in);
  }
  torch::manual_seed(4);
  const int64_t h = cfg.chunk_len, a = cfg.action_dim;
  torch::Tensor x = torch::randn({1, h, a}, torch::kDouble);
  RtcGuidance g;
  g.target = torch::randn({1, h, a}, torch::kDouble);
  g.weights = torch::rand({1, h, a}, torch::kDouble);
  g.max_weight = 5.0;
  const double t = 0.6;
  VelocityFn vel = [&](const torch::Tensor& xt, double tt) {
    return m->Velocity(cache, xt, torch::full({1}, tt, torch::kDouble), {});
  };
  auto [v_guided, vjp] = RtcGuidedVelocity(vel, x, t, g);
  torch::NoGradGuard ng;
  torch::Tensor v = vel(x, t);
  torch::Tensor err = g.weights * (g.target - (x - t * v));
  EXPECT_LT(MaxAbsDiff(v_guided, v - RtcGuidanceWeight(t, 5.0) * vjp), 1e-12);
  for (int k = 0; k < 3; ++k) {
    torch::Tensor dir = torch::randn({1, h, a}, torch::kDouble);
    const double eps = 1e-6;
    auto x0 = [&](const torch::Tensor& xx) { return xx - t * vel(xx, t); };
    const double fd = ((x0(x + eps * dir) - x0(x - eps * dir)) / (2 * eps) * err).sum().item<double>();
    const double an = (vjp * dir).sum().item<double>();
    EXPECT_NEAR(an, fd, 1e-7 * std::max(1.0, std::abs(fd)));
  }
}

TEST(FlowMatchingTest, GuidedSamplingPullsTowardTarget) {
  Pi05Config cfg = TinyConfig();
  Pi05Model m = RandomTinyModel(3);
  PrefixInputs in = RandomPrefix(cfg, 2, 1, 2, true);
  PrefixCache cache;
  {
    torch::InferenceMode im;  // like Pi05Policy: guidance must cope with inference tensors
    cache = m->EncodePrefix(in);
  }
  torch::Tensor noise = SeededNormal(1, {1, cfg.chunk_len, cfg.action_dim});
  RtcGuidance g;
  g.target = torch::full({1, cfg.chunk_len, cfg.action_dim}, 0.5);
  g.weights = torch::zeros({1, cfg.chunk_len, cfg.action_dim});
  g.weights.narrow(1, 0, 3).fill_(1.0);
  g.max_weight = 5.0;
  torch::Tensor free, guided;
  {
    torch::NoGradGuard ng;
    free = m->SampleActions(cache, noise, 10, {}, nullptr);
    guided = m->SampleActions(cache, noise, 10, {}, &g);
  }
  auto err = [&](const torch::Tensor& x) {
    return (g.weights * (x - g.target)).pow(2).sum().item<double>();
  };
  EXPECT_LT(err(guided), 0.5 * err(free));
  EXPECT_TRUE(torch::isfinite(guided).all().item<bool>());
}

}  // namespace
}  // namespace foresight::pi05
