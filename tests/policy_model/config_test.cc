#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/paths.h"
#include "policy/correction/correction.h"
#include "policy/pi05/config.h"
#include "policy/pi05/param_count.h"
#include "policy/pi05/pi05_model.h"

namespace foresight::pi05 {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Pi05ConfigTest, LoadsShippedConfigs) {
  Pi05Config full = LoadPi05Config(RepoPath("configs/model/pi05.yaml"));
  EXPECT_EQ(full.vision.num_patches(), 256);
  EXPECT_EQ(full.vlm.width, 2048);
  EXPECT_EQ(full.expert.mlp_dim, 4096);
  Pi05Config small = LoadPi05Config(RepoPath("configs/model/small.yaml"));
  EXPECT_EQ(small.vision.num_patches(), 64);
  EXPECT_EQ(small.num_cameras, 2);
}

TEST(Pi05ConfigTest, RejectsUnknownFieldWithLocation) {
  const std::string path = WriteTemp("bad_field.yaml", "name: x\nvlm:\n  widht: 3\n");
  try {
    LoadPi05Config(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: unknown field 'vlm.widht'"), std::string::npos)
        << e.what();
  }
}

TEST(Pi05ConfigTest, RejectsBadValues) {
  EXPECT_THROW(LoadPi05Config(WriteTemp("b1.yaml", "vlm:\n  width: abc\n")), Error);
  EXPECT_THROW(LoadPi05Config(WriteTemp("b2.yaml", "vision:\n  patch_size_px: 15\n")), Error);
  EXPECT_THROW(LoadPi05Config(WriteTemp("b3.yaml", "expert:\n  depth: 3\n")), Error);  // != vlm
  EXPECT_THROW(LoadPi05Config(WriteTemp("b4.yaml", "model:\n  future_mask: maybe\n")), Error);
  EXPECT_THROW(LoadPi05Config(WriteTemp("missing.yaml", "")), Error);
  EXPECT_THROW(LoadPi05Config("/nonexistent/x.yaml"), Error);
}

TEST(Pi05ParamCountTest, FullSizeMatchesReference) {
  ParameterCounts p = CountParameters(LoadPi05Config(RepoPath("configs/model/pi05.yaml")));
  // Reference section 3.8: 2.509 B + 0.428 B + 0.415 B + 2.2 M = ~3.35 B; correction ~44.3 M.
  EXPECT_NEAR(p.vlm / 1e9, 2.509, 0.002);
  EXPECT_NEAR(p.expert / 1e9, 0.428, 0.002);
  EXPECT_NEAR((p.vision + p.projector) / 1e9, 0.4148, 0.001);
  EXPECT_NEAR(p.projections / 1e6, 2.2, 0.05);
  EXPECT_NEAR(p.pi05_total() / 1e9, 3.35, 0.01);
  EXPECT_NEAR(p.correction / 1e6, 44.3, 0.1);
}

int64_t CountPrefix(torch::nn::Module& m, const std::string& prefix) {
  int64_t n = 0;
  for (const auto& p : m.named_parameters()) {
    if (p.key().rfind(prefix, 0) == 0) n += p.value().numel();
  }
  return n;
}

TEST(Pi05ParamCountTest, AnalyticCountsMatchBuiltModules) {
  for (const char* name : {"configs/model/tiny.yaml", "configs/model/small.yaml"}) {
    Pi05Config cfg = LoadPi05Config(RepoPath(name));
    cfg.state_conditioning = true;
    ParameterCounts p = CountParameters(cfg);
    Pi05Model m(cfg);
    const std::string pg = "paligemma_with_expert.paligemma.model.";
    EXPECT_EQ(CountPrefix(*m, pg + "vision_tower."), p.vision) << name;
    EXPECT_EQ(CountPrefix(*m, pg + "multi_modal_projector."), p.projector) << name;
    EXPECT_EQ(CountPrefix(*m, pg + "language_model."), p.vlm) << name;
    EXPECT_EQ(CountPrefix(*m, "paligemma_with_expert.gemma_expert."), p.expert) << name;
    EXPECT_EQ(CountPrefix(*m, ""), p.pi05_total()) << name;
    correction::FutureCorrection c(cfg.correction, cfg.vlm.width, cfg.expert.width,
                                   cfg.action_dim, cfg.proprio_dim);
    EXPECT_EQ(CountPrefix(*c, ""), p.correction) << name;
  }
}

}  // namespace
}  // namespace foresight::pi05
