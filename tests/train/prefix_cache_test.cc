// Expert-only training on cached prefixes (TrainConfig::expert_only, cache_prefix): the cached
// loss equals the joint forward's, the VLM stays frozen, and a resumed cached run equals an
// uninterrupted one.
#include "policy/train/prefix_cache.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>

#include "core/error.h"
#include "core/paths.h"
#include "policy/correction/correction.h"
#include "policy/pi05/flow_matching.h"
#include "policy/pi05/init.h"
#include "policy/pi05/pi05_model.h"
#include "policy/text/tokenizer_config.h"
#include "policy/train/batch_maker.h"
#include "policy/train/checkpoint.h"
#include "policy/train/torch_helpers.h"
#include "policy/train/trainer.h"
#include "tests/train/fixture.h"
#include "tests/train/train_run_fixture.h"

namespace foresight::train {
namespace {

namespace fs = std::filesystem;

class PrefixCacheTest : public testing::TrainRunTest {
 protected:
  std::string TrainBc() {
    Train(Config({"steps=4"}), *source_, Opts("bc"));
    return (dir_ / "bc/checkpoint").string();
  }
};

// One batch of the correction-1 sampler (it has future frames), its loss through the joint
// forward and through cached prefixes, on random weights (every path live).
TEST_F(PrefixCacheTest, CachedLossEqualsJointLoss) {
  TrainConfig cfg = Config({"mode=correction1", "init_from=unused", "batch_size=6"});
  pi05::Pi05Config mcfg = pi05::LoadPi05Config(RepoPath(cfg.model_config));
  pi05::Pi05Model model(mcfg);
  model->InitParameters({5, false});
  model->eval();
  std::vector<int> episodes;
  for (int e = 0; e < source_->num_episodes(); ++e) episodes.push_back(e);
  BatchMaker maker(*source_, episodes, cfg, mcfg, ComputeDemoNormStats(*source_, episodes),
                   text::LoadTokenizerConfig(RepoPath(cfg.tokenizer_config)));
  Batch b = maker.Make(3);
  const int64_t B = b.size, H = mcfg.chunk_len, A = mcfg.action_dim;
  torch::Tensor actions = ToTensor(b.actions, {B, H, A}, torch::kCPU);
  torch::Tensor mask = ToTensor(b.step_mask, {B, H}, torch::kCPU);
  torch::Tensor noise = pi05::SeededNormal(11, {B, H, A});
  torch::Tensor t = torch::linspace(0.05, 0.95, B);
  // Future tokens as stage 1 feeds them, from an arbitrary projection of the future hidden.
  torch::NoGradGuard ng;
  torch::Tensor h_f = model->EncodePrefix(BatchPrefix(b, mcfg, torch::kCPU, true)).hidden;
  PrefixFrameCache cache = PrefixFrameCache::Build(*model, maker, *source_, episodes, 5,
                                                   torch::kCPU, false, true, false);
  int frames = 0;
  for (int e : episodes) frames += source_->episode(e).length();
  EXPECT_EQ(cache.frames(), frames);
  // fp16 storage: the cached hidden states are the true ones to half precision.
  torch::Tensor h_c = cache.FutureHidden(b.samples, torch::kCPU);
  EXPECT_LT((h_c - h_f).abs().max().item<double>(), 2e-3 * (1 + h_f.abs().max().item<double>()));
  torch::Tensor h_t = model->EncodePrefix(BatchPrefix(b, mcfg, torch::kCPU, false)).hidden;
  torch::Tensor h_tc = cache.CurrentHidden(b.samples, torch::kCPU);
  EXPECT_LT((h_tc - h_t).abs().max().item<double>(), 2e-3 * (1 + h_t.abs().max().item<double>()));
  EXPECT_GT((h_tc - h_c).abs().max().item<double>(), 1e-2);  // another frame than t + delta
  torch::Tensor proj = torch::randn({mcfg.vlm.width, mcfg.expert.width}) * 0.1;
  pi05::SuffixConditioning cond;
  cond.future = h_f.narrow(1, 0, 4).matmul(proj);
  const double joint = model
                           ->FlowMatchingLoss(BatchPrefix(b, mcfg, torch::kCPU, false), actions,
                                              noise, t, cond, mask)
                           .item<double>();
  const double cached =
      model->FlowMatchingLoss(cache.Rows(b.samples, torch::kCPU), actions, noise, t, cond, mask)
          .item<double>();
  EXPECT_NEAR(cached, joint, 2e-3 * joint) << "joint " << joint << " cached " << cached;
  // A wrong frame would not be close: the loss of another batch's prefixes.
  Batch other = maker.Make(4);
  const double wrong =
      model->FlowMatchingLoss(cache.Rows(other.samples, torch::kCPU), actions, noise, t, cond, mask)
          .item<double>();
  EXPECT_GT(std::abs(wrong - joint), 10 * std::abs(cached - joint));
}

// Expert-only BC on cached prefixes learns, leaves every ViT and VLM tensor as init_from had
// it, and resumes bit for bit (the cache is rebuilt from the same frozen weights).
TEST_F(PrefixCacheTest, ExpertOnlyCachedBcLearnsFreezesTheVlmAndResumes) {
  const std::string bc = TrainBc();
  const std::vector<std::string> sets = {"expert_only=true",      "cache_prefix=true",
                                         "augment.enabled=false", "init_from=" + bc,
                                         "checkpoint_every=4",    "log_every=5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = sets;
    all.insert(all.end(), extra.begin(), extra.end());
    return Config(all);
  };
  RunSummary s = Train(with({"steps=60"}), *source_, Opts("long"));
  EXPECT_TRUE(s.finished);
  EXPECT_LT(s.last_loss, 0.8 * s.first_loss) << s.first_loss << " -> " << s.last_loss;
  CheckpointInfo init = ReadCheckpointInfo(bc);
  CheckpointInfo got = ReadCheckpointInfo((dir_ / "long/checkpoint").string());
  pi05::Pi05Model a(init.model_config), b(got.model_config);
  LoadCheckpointWeights(init, init.model_config, *a, nullptr);
  LoadCheckpointWeights(got, got.model_config, *b, nullptr);
  auto pb = b->named_parameters(true);
  int frozen = 0, changed = 0;
  for (const auto& item : a->named_parameters(true)) {
    const std::string& n = item.key();
    if (n.rfind("paligemma_with_expert.paligemma.", 0) == 0) {
      EXPECT_TRUE(torch::equal(item.value(), pb[n])) << n << " changed";
      ++frozen;
    } else if (n.find("gemma_expert") != std::string::npos && !torch::equal(item.value(), pb[n])) {
      ++changed;
    }
  }
  EXPECT_GT(frozen, 0);
  EXPECT_GT(changed, 0) << "the expert did not train";

  ExpectResumeEqualsUninterrupted(with({"steps=10"}), 6);
}

TEST_F(PrefixCacheTest, Stage1TrainsOnCachedPrefixes) {
  const std::string bc = TrainBc();
  RunSummary s = Train(Config({"mode=correction1", "steps=6", "cache_prefix=true",
                               "init_from=" + bc, "export_base=" + bc}),
                       *source_, Opts("s1"));
  EXPECT_TRUE(s.finished);
  EXPECT_TRUE(fs::exists(dir_ / "s1/checkpoint/correction.safetensors"));
  EXPECT_NE(LoadTrainedPolicy((dir_ / "s1/checkpoint").string()), nullptr);
  // Continued with correction.train_reducer: false, the reducer (and so what a stage-2 module
  // was trained on) stays as it was while the expert trains on.
  const std::string s1 = (dir_ / "s1/checkpoint").string();
  Train(Config({"mode=correction1", "steps=6", "cache_prefix=true", "init_from=" + s1,
                "correction.train_reducer=false"}),
        *source_, Opts("s1b"));
  auto load = testing::LoadModelAndCorrection;
  auto [ma, ca] = load(s1);
  auto [mb, cb] = load((dir_ / "s1b/checkpoint").string());
  auto rb = cb->named_parameters(true);
  int reducer = 0;
  for (const auto& item : ca->named_parameters(true)) {
    if (item.key().rfind("token_reducer.", 0) != 0) continue;
    EXPECT_TRUE(torch::equal(item.value(), rb[item.key()])) << item.key() << " changed";
    ++reducer;
  }
  EXPECT_GT(reducer, 0);
  auto pb = mb->named_parameters(true);
  bool expert_changed = false;
  for (const auto& item : ma->named_parameters(true))
    if (item.key().find("gemma_expert") != std::string::npos)
      expert_changed = expert_changed || !torch::equal(item.value(), pb[item.key()]);
  EXPECT_TRUE(expert_changed);
}

TEST_F(PrefixCacheTest, ConfigErrorsNameTheField) {
  auto expect_error = [&](std::vector<std::string> sets, const std::string& needle) {
    try {
      Config(sets);
      FAIL() << "accepted: " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error({"cache_prefix=true", "augment.enabled=false"},
               "'cache_prefix': needs a frozen VLM");
  expect_error({"cache_prefix=true", "expert_only=true"}, "set augment.enabled: false");
  expect_error({"mode=correction1", "init_from=x", "expert_only=true"}, "'expert_only': applies");
  expect_error(
      {"mode=correction1", "init_from=x", "cache_prefix=true", "correction.train_vlm=true"},
      "needs a frozen VLM");
  expect_error({"mode=correction2", "init_from=x", "cache_prefix=true"}, "correction.cache_hidden");
  expect_error({"correction.train_reducer=false"}, "correction1 only");
  EXPECT_NO_THROW(Config({"mode=correction1", "init_from=x", "cache_prefix=true"}));
}

}  // namespace
}  // namespace foresight::train
