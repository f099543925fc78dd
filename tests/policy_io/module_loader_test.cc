#include "policy/weights/module_loader.h"

#include <gtest/gtest.h>

#include "policy/weights/torch_tensor.h"
#include "tests/policy_io/test_util.h"
#include "tests/policy_io/tiny_pi_module.h"

namespace foresight::weights {
namespace {

using testing_util::ErrorOf;
using testing_util::MakeTinyPi;
using testing_util::StateOf;
using testing_util::TempPath;

using Named = std::vector<std::pair<std::string, torch::Tensor>>;

const std::string kEmbed = kEmbedTokensKey;

// A source module with distinct random values; buffers included.
std::shared_ptr<testing_util::Node> Source(int seed) {
  torch::manual_seed(seed);
  auto m = MakeTinyPi();
  torch::NoGradGuard g;
  for (auto& [name, t] : StateOf(*m)) t.copy_(torch::randn(t.sizes()));
  return m;
}

void ExpectSameState(const torch::nn::Module& a, const torch::nn::Module& b,
                     bool via_bf16 = false) {
  const Named sa = StateOf(a), sb = StateOf(b);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa[i].first, sb[i].first);
    const torch::Tensor expect =
        via_bf16 ? sa[i].second.to(torch::kBFloat16).to(torch::kFloat32) : sa[i].second;
    EXPECT_TRUE(torch::equal(expect, sb[i].second)) << sa[i].first;
  }
}

Named Renamed(const Named& state, const std::function<std::string(const std::string&)>& f) {
  Named out;
  for (const auto& [n, t] : state) out.emplace_back(f(n), t);
  return out;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  if (s.compare(0, from.size(), from) == 0) s = to + s.substr(from.size());
  return s;
}

TEST(ModuleLoaderTest, TinyModuleHasOpenpiNames) {
  const auto m = MakeTinyPi();
  std::set<std::string> names;
  for (const auto& [n, t] : StateOf(*m)) names.insert(n);
  for (const char* expected :
       {"paligemma_with_expert.paligemma.model.vision_tower.vision_model.encoder.layers.1.self_"
        "attn.q_proj.weight",
        "paligemma_with_expert.paligemma.model.language_model.layers.0.mlp.gate_proj.weight",
        "paligemma_with_expert.gemma_expert.model.layers.1.input_layernorm.dense.bias",
        "paligemma_with_expert.gemma_expert.model.rotary_emb.inv_freq", kEmbedTokensKey,
        "action_in_proj.weight", "time_mlp_in.bias"}) {
    EXPECT_EQ(names.count(expected), 1u) << expected;
  }
}

TEST(ModuleLoaderTest, ForesightSaveLoadIsBitExact) {
  const auto src = Source(1);
  const std::string path = TempPath("foresight.safetensors");
  SaveModule(*src, path, {{"config", "model: tiny\n"}});
  auto dst = MakeTinyPi();
  const LoadReport r = LoadCheckpoint(*dst, path);  // layout detected from metadata
  EXPECT_EQ(r.layout, "foresight");
  EXPECT_EQ(r.loaded_tensors, static_cast<std::int64_t>(StateOf(*src).size()));
  ExpectSameState(*src, *dst);
  EXPECT_EQ(TensorMap::Open(path).metadata().at("config"), "model: tiny\n");
}

TEST(ModuleLoaderTest, OpenpiLayoutWithTiedAndUnusedHeads) {
  const auto src = Source(2);
  Named state = StateOf(*src);
  const torch::Tensor embed = src->named_parameters()[kEmbed];
  state.emplace_back(kLmHeadKey, embed);  // tied copy, as the converter writes
  state.emplace_back(kExpertLmHeadKey, torch::randn({11, 4}));
  const std::string path = TempPath("openpi.safetensors");
  WriteTorchSafetensors(path, state);
  auto dst = MakeTinyPi();
  const LoadReport r = LoadCheckpoint(*dst, path);
  EXPECT_EQ(r.layout, "openpi");
  ExpectSameState(*src, *dst);
  ASSERT_EQ(r.notes.size(), 2u) << r.Describe();
  EXPECT_NE(r.notes[0].find("equals embed_tokens"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[1].find("gemma_expert.lm_head"), std::string::npos) << r.notes[1];
}

TEST(ModuleLoaderTest, OpenpiOlderTransformersSpelling) {
  const auto src = Source(3);
  const Named old = Renamed(StateOf(*src), [](const std::string& n) {
    std::string s = Replace(n, "paligemma_with_expert.paligemma.model.language_model.",
                            "paligemma_with_expert.paligemma.language_model.model.");
    s = Replace(s, "paligemma_with_expert.paligemma.model.vision_tower.",
                "paligemma_with_expert.paligemma.vision_tower.");
    return Replace(s, "paligemma_with_expert.paligemma.model.multi_modal_projector.",
                   "paligemma_with_expert.paligemma.multi_modal_projector.");
  });
  const std::string path = TempPath("openpi_old.safetensors");
  WriteTorchSafetensors(path, old);
  auto dst = MakeTinyPi();
  LoadCheckpoint(*dst, path, Layout::kOpenpi);
  ExpectSameState(*src, *dst);
}

TEST(ModuleLoaderTest, LerobotLayoutBf16WithOnlyLmHead) {
  // LeRobot: "model." prefix, action_time_mlp_* names, and (issue #1529) lm_head but no
  // embed_tokens; stored in bf16 and converted to the module's f32.
  const auto src = Source(4);
  Named state;
  for (const auto& [n, t] : StateOf(*src)) {
    if (n == kEmbed) {
      state.emplace_back(StrCat("model.", kLmHeadKey), t);
    } else {
      state.emplace_back("model." + Replace(n, "time_mlp_", "action_time_mlp_"), t);
    }
  }
  const std::string path = TempPath("lerobot.safetensors");
  WriteTorchSafetensors(path, state, {{"format", "pt"}}, DType::kBF16);
  auto dst = MakeTinyPi();
  const LoadReport r = LoadCheckpoint(*dst, path);
  EXPECT_EQ(r.layout, "lerobot");
  EXPECT_GT(r.converted_tensors, 0);
  ExpectSameState(*src, *dst, /*via_bf16=*/true);
  EXPECT_NE(r.Describe().find("taken from model.paligemma_with_expert.paligemma.lm_head.weight"),
            std::string::npos)
      << r.Describe();
}

TEST(ModuleLoaderTest, MismatchListsEverythingAndLeavesModuleUntouched) {
  const auto src = Source(5);
  Named state;
  for (const auto& [n, t] : StateOf(*src)) {
    if (n == "time_mlp_in.bias" || n.find("layers.1.mlp.down_proj") != std::string::npos) continue;
    if (n == "action_in_proj.weight") {
      state.emplace_back(n, torch::zeros({4, 32}));  // wrongly shaped (action dim 32 vs 5)
      continue;
    }
    state.emplace_back(n, t);
  }
  state.emplace_back("state_proj.weight", torch::zeros({4, 8}));
  const std::string path = TempPath("mismatch.safetensors");
  WriteTorchSafetensors(path, state);
  auto dst = MakeTinyPi();
  const Named before = StateOf(*dst);
  std::vector<torch::Tensor> copies;
  for (const auto& [n, t] : before) copies.push_back(t.clone());
  const std::string err = ErrorOf([&] { LoadCheckpoint(*dst, path, Layout::kOpenpi); });
  for (const char* what :
       {"3 missing", "1 unexpected", "1 wrongly shaped", path.c_str(), "time_mlp_in.bias",
        "paligemma_with_expert.paligemma.model.language_model.layers.1.mlp.down_proj.weight",
        "paligemma_with_expert.gemma_expert.model.layers.1.mlp.down_proj.weight",
        "state_proj.weight", "action_in_proj.weight: checkpoint [4, 32] vs module [4, 5]"}) {
    EXPECT_NE(err.find(what), std::string::npos) << "missing '" << what << "' in:\n" << err;
  }
  for (size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(torch::equal(before[i].second, copies[i]));

  // Non-strict: missing/unexpected become a report; wrong shapes still fail.
  LoadOptions lenient;
  lenient.strict = false;
  EXPECT_THROW(LoadCheckpoint(*dst, path, Layout::kOpenpi, lenient), Error);
  Named fixed_shape;
  for (auto& [n, t] : state)
    fixed_shape.emplace_back(n, n == "action_in_proj.weight" ? torch::zeros({4, 5}) : t);
  WriteTorchSafetensors(path, fixed_shape);
  const LoadReport r = LoadCheckpoint(*dst, path, Layout::kOpenpi, lenient);
  EXPECT_EQ(r.missing.size(), 3u);
  EXPECT_EQ(r.unexpected, std::vector<std::string>{"state_proj.weight"});
  // ignore/allow patterns make it strict-clean.
  LoadOptions patterns;
  patterns.ignore_unexpected = {"state_proj.*"};
  patterns.allow_missing = {"*down_proj*", "time_mlp_in.bias"};
  EXPECT_TRUE(LoadCheckpoint(*dst, path, Layout::kOpenpi, patterns).ok());
}

TEST(ModuleLoaderTest, LongMismatchListsAreTruncated) {
  const std::string path = TempPath("only_one.safetensors");
  WriteTorchSafetensors(path, {{"action_in_proj.weight", torch::zeros({4, 5})}});
  auto big = MakeTinyPi(/*layers=*/20);
  LoadOptions opt;
  opt.max_listed = 5;
  const std::string err = ErrorOf([&] { LoadCheckpoint(*big, path, Layout::kOpenpi, opt); });
  EXPECT_NE(err.find("... and "), std::string::npos) << err;
  EXPECT_LT(err.size(), 2000u) << err;
}

TEST(ModuleLoaderTest, CollidingKeysAreAnError) {
  const auto src = Source(6);
  Named state = StateOf(*src);
  state.emplace_back(
      "paligemma_with_expert.paligemma.vision_tower.vision_model.embeddings.patch_embedding.bias",
      torch::zeros({6}));  // old spelling of a key that is also present
  const std::string path = TempPath("collide.safetensors");
  WriteTorchSafetensors(path, state);
  auto dst = MakeTinyPi();
  EXPECT_NE(ErrorOf([&] { LoadCheckpoint(*dst, path, Layout::kOpenpi); }).find("both map to"),
            std::string::npos);
}

}  // namespace
}  // namespace foresight::weights
