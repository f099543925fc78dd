// Checkpoint key layouts and their mapping onto foresight's parameter names (torch-free).
//
// foresight's π0.5 modules name their parameters exactly as openpi's PyTorch port does
// (paligemma_with_expert.paligemma.model.vision_tower..., action_in_proj.weight, ...), so:
//   foresight: identity (files written by foresight itself).
//   openpi:    identity, plus the older-transformers spellings openpi checkpoints also come in
//              (paligemma.language_model.model.*, paligemma.vision_tower.*, ...).
//   lerobot:   openpi's names behind a "model." prefix; the prefix is stripped and LeRobot's
//              action_time_mlp_* renamed to time_mlp_*.
#ifndef FORESIGHT_POLICY_WEIGHTS_LAYOUT_H_
#define FORESIGHT_POLICY_WEIGHTS_LAYOUT_H_

#include <string>
#include <vector>

namespace foresight::weights {

enum class Layout { kForesight, kOpenpi, kLerobot };

// "foresight", "openpi", "lerobot".
const char* LayoutName(Layout layout);
// Parses a layout name; throws foresight::Error listing the choices.
Layout ParseLayout(const std::string& name);

// Metadata key foresight writes into its own checkpoints (value: "foresight").
inline constexpr const char* kLayoutMetadataKey = "foresight.layout";

// Guesses the layout: `layout_metadata` (the kLayoutMetadataKey value, "" if absent) wins;
// otherwise a π0.5 key under "model." (model.paligemma_with_expert.*, model.action_in_proj.*)
// means lerobot, anything else openpi.
Layout DetectLayout(const std::vector<std::string>& keys, const std::string& layout_metadata);

// The foresight parameter name a checkpoint key maps to.
std::string MapCheckpointKey(Layout layout, const std::string& key);

// True when `name` matches `pattern`, where '*' matches any run of characters (including dots).
bool MatchesPattern(const std::string& pattern, const std::string& name);

// Well-known names used for tied / unused tensors.
inline constexpr const char* kEmbedTokensKey =
    "paligemma_with_expert.paligemma.model.language_model.embed_tokens.weight";
inline constexpr const char* kLmHeadKey = "paligemma_with_expert.paligemma.lm_head.weight";
inline constexpr const char* kExpertLmHeadKey = "paligemma_with_expert.gemma_expert.lm_head.weight";

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_LAYOUT_H_
