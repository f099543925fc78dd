// pi0.5 model tests on the tiny config: naming, init determinism, masking invariances, the
// prefix/suffix split, and gradients.
#include <gtest/gtest.h>

#include <set>

#include "policy/pi05/attention.h"
#include "policy/pi05/pi05_model.h"
#include "tests/policy_model/test_util.h"

namespace foresight::pi05 {
namespace {

using testing::MaxAbsDiff;
using testing::RandomPrefix;
using testing::RandomTinyModel;
using testing::TinyConfig;

TEST(Pi05ModelTest, ParameterNamesFollowOpenpiLayout) {
  Pi05Model m(TinyConfig());
  std::set<std::string> names;
  for (const auto& p : m->named_parameters()) names.insert(p.key());
  const std::string pg = "paligemma_with_expert.paligemma.model.";
  const std::string vm = pg + "vision_tower.vision_model.";
  const std::string ex = "paligemma_with_expert.gemma_expert.model.";
  for (const std::string& n : std::vector<std::string>{
           vm + "embeddings.patch_embedding.weight", vm + "embeddings.patch_embedding.bias",
           vm + "embeddings.position_embedding.weight", vm + "encoder.layers.1.layer_norm1.weight",
           vm + "encoder.layers.0.self_attn.q_proj.weight",
           vm + "encoder.layers.0.self_attn.out_proj.bias", vm + "encoder.layers.0.mlp.fc1.weight",
           vm + "encoder.layers.0.mlp.fc2.bias", vm + "encoder.layers.0.layer_norm2.bias",
           vm + "post_layernorm.weight", pg + "multi_modal_projector.linear.weight",
           pg + "multi_modal_projector.linear.bias", pg + "language_model.embed_tokens.weight",
           pg + "language_model.layers.1.input_layernorm.weight",
           pg + "language_model.layers.0.self_attn.k_proj.weight",
           pg + "language_model.layers.0.self_attn.o_proj.weight",
           pg + "language_model.layers.0.post_attention_layernorm.weight",
           pg + "language_model.layers.0.mlp.gate_proj.weight",
           pg + "language_model.layers.0.mlp.up_proj.weight",
           pg + "language_model.layers.0.mlp.down_proj.weight", pg + "language_model.norm.weight",
           ex + "layers.1.input_layernorm.dense.weight", ex + "layers.1.input_layernorm.dense.bias",
           ex + "layers.0.post_attention_layernorm.dense.weight", ex + "layers.0.self_attn.q_proj.weight",
           ex + "norm.dense.weight", "action_in_proj.weight", "action_in_proj.bias",
           "action_out_proj.weight", "time_mlp_in.weight", "time_mlp_out.bias"}) {
    EXPECT_TRUE(names.count(n)) << "missing " << n;
  }
  // No biases in Gemma projections, no plain norm weight in the adaRMS expert.
  EXPECT_FALSE(names.count(pg + "language_model.layers.0.self_attn.q_proj.bias"));
  EXPECT_FALSE(names.count(ex + "layers.0.input_layernorm.weight"));
  EXPECT_FALSE(names.count(ex + "embed_tokens.weight"));
  const auto shapes = m->named_parameters();
  EXPECT_EQ(shapes[ex + "layers.0.input_layernorm.dense.weight"].sizes(),
            (std::vector<int64_t>{3 * 32, 32}));
  EXPECT_EQ(shapes[ex + "layers.0.self_attn.k_proj.weight"].sizes(), (std::vector<int64_t>{16, 32}));
  EXPECT_EQ(shapes[vm + "embeddings.position_embedding.weight"].sizes(),
            (std::vector<int64_t>{16, 32}));
}

TEST(Pi05ModelTest, InitIsDeterministicInSeed) {
  Pi05Model a = RandomTinyModel(7), b = RandomTinyModel(7), c = RandomTinyModel(8);
  auto pa = a->named_parameters(), pb = b->named_parameters(), pc = c->named_parameters();
  bool any_diff = false;
  for (const auto& p : pa) {
    EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
    any_diff |= !torch::equal(p.value(), pc[p.key()]);
  }
  EXPECT_TRUE(any_diff);
  // Faithful init: adaRMS dense and Gemma norm weights start at zero, LayerNorm at one.
  Pi05Model f(TinyConfig());
  auto pf = f->named_parameters();
  EXPECT_EQ(pf["paligemma_with_expert.gemma_expert.model.norm.dense.weight"].abs().max().item<float>(), 0.f);
  EXPECT_EQ(pf["paligemma_with_expert.paligemma.model.language_model.norm.weight"].abs().max().item<float>(), 0.f);
  EXPECT_EQ(pf["paligemma_with_expert.paligemma.model.vision_tower.vision_model.post_layernorm.weight"]
                .min().item<float>(), 1.f);
  EXPECT_GT(pf["action_in_proj.weight"].std().item<float>(), 0.01f);
}

TEST(Pi05ModelTest, AttentionMaskFollowsBigVisionSemantics) {
  torch::Tensor valid = torch::tensor({1, 1, 0, 1, 1, 1}, torch::kBool).unsqueeze(0);
  torch::Tensor ar = torch::tensor({0, 0, 0, 1, 0, 1}, torch::kLong).unsqueeze(0);
  torch::Tensor m = MakeAttnMask(valid, ar)[0];
  EXPECT_TRUE(m[0][1].item<bool>());   // prefix bidirectional
  EXPECT_FALSE(m[0][3].item<bool>());  // prefix does not see the suffix
  EXPECT_FALSE(m[0][2].item<bool>());  // invalid key
  EXPECT_FALSE(m[2][0].item<bool>());  // invalid query row
  EXPECT_TRUE(m[4][3].item<bool>());   // same block, bidirectional
  EXPECT_TRUE(m[3][4].item<bool>());
  EXPECT_FALSE(m[4][5].item<bool>());  // later block invisible
  EXPECT_TRUE(m[5][0].item<bool>());
  torch::Tensor pos = PositionsFromValid(valid)[0];
  EXPECT_EQ(pos[3].item<int64_t>(), 2);  // the masked token does not advance positions
}

TEST(Pi05ModelTest, PaddingTokensAndMaskedCamerasDoNotChangeActions) {
  torch::NoGradGuard ng;
  Pi05Config cfg = TinyConfig();
  Pi05Model m = RandomTinyModel(1);
  PrefixInputs a = RandomPrefix(cfg, 3, 2, /*num_pad=*/3, /*mask_second_camera=*/true);
  PrefixInputs b = a;
  b.tokens = a.tokens.clone();
  b.tokens.narrow(1, cfg.max_token_len - 3, 3).fill_(17);  // different pad ids
  b.images = a.images.clone();
  b.images.select(1, 1).uniform_(-1, 1);  // different pixels in the masked camera
  torch::Tensor noise = torch::randn({2, cfg.chunk_len, cfg.action_dim});
  torch::Tensor xa = m->SampleActions(m->EncodePrefix(a), noise, 10, {}, nullptr);
  torch::Tensor xb = m->SampleActions(m->EncodePrefix(b), noise, 10, {}, nullptr);
  EXPECT_LT(MaxAbsDiff(xa, xb), 1e-7);
  // Control: changing a valid token or the visible camera does change the actions.
  PrefixInputs c = a;
  c.tokens = a.tokens.clone();
  c.tokens[0][0] = (a.tokens[0][0].item<int64_t>() + 1) % cfg.vocab_size;
  torch::Tensor xc = m->SampleActions(m->EncodePrefix(c), noise, 10, {}, nullptr);
  EXPECT_GT(MaxAbsDiff(xa[0], xc[0]), 1e-5);
  EXPECT_LT(MaxAbsDiff(xa[1], xc[1]), 1e-7);  // batch elements are independent
  PrefixInputs d = a;
  d.images = a.images.clone();
  d.images.select(1, 0).uniform_(-1, 1);
  torch::Tensor xd = m->SampleActions(m->EncodePrefix(d), noise, 10, {}, nullptr);
  EXPECT_GT(MaxAbsDiff(xa, xd), 1e-5);
}

TEST(Pi05ModelTest, SplitVelocityEqualsJointForward) {
  torch::NoGradGuard ng;
  Pi05Config cfg = TinyConfig();
  Pi05Model m = RandomTinyModel(2, torch::kDouble);
  PrefixInputs in = RandomPrefix(cfg, 4, 2, 2, true, torch::kDouble);
  torch::Tensor x = torch::randn({2, cfg.chunk_len, cfg.action_dim}, torch::kDouble);
  torch::Tensor t = torch::tensor({0.7, 0.7}, torch::kDouble);
  PrefixCache cache = m->EncodePrefix(in);
  torch::Tensor split = m->Velocity(cache, x, t, {});
  torch::Tensor joint = m->JointVelocity(in, x, t, {});
  EXPECT_LT(MaxAbsDiff(split, joint), 1e-10);
  // With 4 future tokens in the suffix (consistent mask mode) the split stays exact.
  SuffixConditioning cond;
  cond.future = torch::randn({2, 4, cfg.expert.width}, torch::kDouble);
  torch::Tensor split_f = m->Velocity(cache, x, t, cond);
  torch::Tensor joint_f = m->JointVelocity(in, x, t, cond);
  EXPECT_LT(MaxAbsDiff(split_f, joint_f), 1e-10);
  EXPECT_GT(MaxAbsDiff(split_f, split), 1e-5);  // the future tokens matter
  // Time enters through adaRMS.
  EXPECT_GT(MaxAbsDiff(m->Velocity(cache, x, t * 0.5, {}), split), 1e-5);
}

TEST(Pi05ModelTest, JetsonPiMaskModeReproducesTrainInferAsymmetry) {
  torch::NoGradGuard ng;
  Pi05Config cfg = TinyConfig();
  cfg.future_mask = FutureMaskMode::kJetsonPi;
  Pi05Model m = RandomTinyModel(2, torch::kDouble, cfg);
  PrefixInputs in = RandomPrefix(cfg, 4, 1, 2, false, torch::kDouble);
  torch::Tensor x = torch::randn({1, cfg.chunk_len, cfg.action_dim}, torch::kDouble);
  torch::Tensor t = torch::tensor({0.3}, torch::kDouble);
  SuffixConditioning cond;
  cond.future = torch::randn({1, 4, cfg.expert.width}, torch::kDouble);
  // In a joint forward the prefix attends to the future tokens; the cached prefix cannot.
  EXPECT_GT(MaxAbsDiff(m->Velocity(m->EncodePrefix(in), x, t, cond), m->JointVelocity(in, x, t, cond)),
            1e-6);
}

TEST(Pi05ModelTest, FlowMatchingLossGradientMatchesFiniteDifferences) {
  Pi05Config cfg = TinyConfig();
  cfg.state_conditioning = true;
  Pi05Model m = RandomTinyModel(5, torch::kDouble, cfg);
  PrefixInputs in = RandomPrefix(cfg, 6, 2, 2, true, torch::kDouble);
  torch::manual_seed(9);
  torch::Tensor actions = torch::randn({2, cfg.chunk_len, cfg.action_dim}, torch::kDouble);
  torch::Tensor noise = torch::randn({2, cfg.chunk_len, cfg.action_dim}, torch::kDouble);
  torch::Tensor t = torch::tensor({0.3, 0.8}, torch::kDouble);
  SuffixConditioning cond;
  cond.state = torch::randn({2, cfg.proprio_dim}, torch::kDouble);
  cond.future = torch::randn({2, 4, cfg.expert.width}, torch::kDouble);
  auto loss_fn = [&] { return m->FlowMatchingLoss(in, actions, noise, t, cond); };
  m->zero_grad();
  loss_fn().backward();
  auto params = m->named_parameters();
  const std::string pg = "paligemma_with_expert.paligemma.model.";
  for (const std::string& name : std::vector<std::string>{
        pg + "vision_tower.vision_model.encoder.layers.0.self_attn.q_proj.weight",
        pg + "multi_modal_projector.linear.weight", pg + "language_model.embed_tokens.weight",
        // (The last VLM layer's MLP cannot affect actions: the expert only reads its K/V.)
        pg + "language_model.layers.0.mlp.gate_proj.weight",
        pg + "language_model.layers.1.self_attn.v_proj.weight",
        pg + "language_model.layers.0.input_layernorm.weight",
        std::string("paligemma_with_expert.gemma_expert.model.layers.1.self_attn.k_proj.weight"),
        std::string("paligemma_with_expert.gemma_expert.model.layers.0.input_layernorm.dense.weight"),
        std::string("time_mlp_in.weight"), std::string("state_mlp_in.weight"),
        std::string("action_in_proj.bias")}) {
    torch::Tensor p = params[name];
    ASSERT_TRUE(p.grad().defined()) << name << " got no gradient";
    torch::Tensor g = p.grad().clone();
    torch::manual_seed(11);
    torch::Tensor dir = torch::randn(p.sizes(), torch::kDouble);
    const double eps = 1e-6;
    double lp, lm;
    {
      torch::NoGradGuard ng;
      p.add_(eps * dir);
      lp = loss_fn().item<double>();
      p.sub_(2 * eps * dir);
      lm = loss_fn().item<double>();
      p.add_(eps * dir);
    }
    const double fd = (lp - lm) / (2 * eps);
    const double an = (g * dir).sum().item<double>();
    EXPECT_NEAR(an, fd, 1e-6 * std::max(1.0, std::abs(fd))) << name;
    EXPECT_GT(std::abs(an), 1e-8) << name << " has no gradient";
  }
}

}  // namespace
}  // namespace foresight::pi05
