#include "policy/weights/layout.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace foresight::weights {
namespace {

TEST(LayoutTest, MapsEachPublicLayoutToOurNames) {
  const std::string q =
      "paligemma_with_expert.paligemma.model.language_model.layers.3.self_attn.q_proj.weight";
  EXPECT_EQ(MapCheckpointKey(Layout::kForesight, q), q);
  EXPECT_EQ(MapCheckpointKey(Layout::kOpenpi, q), q);
  EXPECT_EQ(MapCheckpointKey(Layout::kLerobot, "model." + q), q);
  EXPECT_EQ(MapCheckpointKey(Layout::kOpenpi,
                             "paligemma_with_expert.paligemma.language_model.model.layers.3."
                             "self_attn.q_proj.weight"),
            q);
  EXPECT_EQ(MapCheckpointKey(Layout::kLerobot,
                             "model.paligemma_with_expert.paligemma.vision_tower.vision_model."
                             "post_layernorm.bias"),
            "paligemma_with_expert.paligemma.model.vision_tower.vision_model.post_layernorm.bias");
  EXPECT_EQ(MapCheckpointKey(Layout::kOpenpi,
                             "paligemma_with_expert.paligemma.language_model.lm_head.weight"),
            kLmHeadKey);
  EXPECT_EQ(MapCheckpointKey(Layout::kLerobot, "model.action_time_mlp_out.bias"),
            "time_mlp_out.bias");
  // foresight never renames, even spellings openpi would.
  EXPECT_EQ(MapCheckpointKey(Layout::kForesight, "paligemma_with_expert.paligemma.vision_tower.x"),
            "paligemma_with_expert.paligemma.vision_tower.x");
}

TEST(LayoutTest, DetectionAndParsing) {
  EXPECT_EQ(DetectLayout({"model.paligemma_with_expert.a", "normalize_inputs.mean"}, ""),
            Layout::kLerobot);
  EXPECT_EQ(DetectLayout({"paligemma_with_expert.a", "action_in_proj.weight"}, ""),
            Layout::kOpenpi);
  EXPECT_EQ(DetectLayout({"model.paligemma_with_expert.a"}, "foresight"), Layout::kForesight);
  EXPECT_EQ(ParseLayout("lerobot"), Layout::kLerobot);
  EXPECT_THROW(ParseLayout("hf"), Error);
}

TEST(LayoutTest, Patterns) {
  EXPECT_TRUE(MatchesPattern("*.lm_head.weight", "a.b.lm_head.weight"));
  EXPECT_TRUE(MatchesPattern("state_proj.*", "state_proj.bias"));
  EXPECT_TRUE(MatchesPattern("*down_proj*", "x.layers.1.mlp.down_proj.weight"));
  EXPECT_TRUE(MatchesPattern("exact", "exact"));
  EXPECT_FALSE(MatchesPattern("exact", "exactly"));
  EXPECT_FALSE(MatchesPattern("a*b", "acbd"));
  EXPECT_TRUE(MatchesPattern("*", ""));
}

}  // namespace
}  // namespace foresight::weights
