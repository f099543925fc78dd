// Typed configuration of the pi0.5 model and its future correction module.
//
// Torch-free so that CLI and scheduler code can read model configs without linking libtorch.
// Defaults are the full-size pi0.5 (SigLIP So400m/14 + Gemma-2B + Gemma-300M expert, see
// /work/shared/reference/jetson-pi-and-pi05.md section 3) and the Jetson-PI correction module as
// its training launcher configured it (section 1.2). configs/model/*.yaml override them.
#ifndef FORESIGHT_POLICY_PI05_CONFIG_H_
#define FORESIGHT_POLICY_PI05_CONFIG_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

namespace foresight::pi05 {

// SigLIP vision tower (pre-LN ViT, no pooling) plus the linear projector to the VLM width.
struct SiglipConfig {
  int image_size_px = 224;  // square input side
  int patch_size_px = 14;   // conv kernel = stride
  int width = 1152;
  int depth = 27;
  int mlp_dim = 4304;
  int num_heads = 16;
  double layer_norm_eps = 1e-6;
  int num_patches() const {
    return (image_size_px / patch_size_px) * (image_size_px / patch_size_px);
  }
};

// One Gemma stack (the VLM or the action expert).
struct GemmaConfig {
  int width = 2048;
  int depth = 18;
  int mlp_dim = 16384;
  int num_heads = 8;
  int num_kv_heads = 1;
  int head_dim = 256;
  double rms_norm_eps = 1e-6;
  double rope_base = 10000.0;
};

// The Jetson-PI future correction module (reference section 1.2; launcher values by default).
// vlm_hidden_dim and token_dim are not read from YAML: they always equal the VLM and expert widths.
struct CorrectionConfig {
  bool enabled = true;
  int num_tokens = 4;  // T': learned queries / predicted future tokens
  int num_reducer_heads = 8;
  int num_future_heads = 8;
  int action_embed_dim = 128;
  int action_encoder_out_dim = 384;  // "gru_hidden_dim" in Jetson-PI
  int action_encoder_heads = 4;
  int proprio_embed_dim = 128;
  int time_embed_dim = 128;
  int time_fourier_dim = 16;  // 8 sin + 8 cos
  int ffn_multiplier = 4;
  int max_prefix_len = 10;  // longest committed-action prefix (chunk length)
  double layer_norm_eps = 1e-6;
  double logvar_clip = 20.0;  // log sigma^2 clipped to [-clip, clip]
  // mu = reducer(H_t) + mean_head(x) instead of mean_head(x) (Jetson-PI, the default). With a
  // zero mean_head it predicts "no change", so training starts from the trivial predictor and
  // only has to learn the change; that matters at small delta, where the change is small.
  bool residual_mean = false;
  // The expert's future tokens are mu + E[delta], a learned [max_prefix_len + 1, D] table of
  // how far ahead of the prefix's images they lie (zero at init, so a checkpoint continued with
  // it starts as the expert it was). Without it the expert must infer delta from the tokens;
  // trained over delta ~ U{1..10}, it then aims its chunk at an average delta and does worst at
  // small delta. Default false: Jetson-PI's expert has no delta input.
  bool delta_tokens = false;
};

// How the correction module's predicted tokens enter the suffix (reference section 1.3).
enum class FutureMaskMode {
  // First future token gets ar flag 1: the prefix never attends to the future tokens, in
  // training and inference alike (prefix KV stays valid; the split is exact). Default.
  kConsistent,
  // Jetson-PI as shipped: future tokens share the prefix block (flag 0), so in a joint training
  // forward the prefix attends to them; at inference the cached prefix KV cannot.
  kJetsonPi,
};

struct Pi05Config {
  std::string name = "pi05";
  SiglipConfig vision;
  GemmaConfig vlm;
  GemmaConfig expert{1024, 18, 4096, 8, 1, 256, 1e-6, 10000.0};
  int vocab_size = 257152;
  int num_cameras = 3;      // image slots in the prefix (masked slots keep their place)
  int max_token_len = 200;  // padded prompt length
  int action_dim = 32;      // internal (padded) action width; env actions use the first 7
  int proprio_dim = 32;     // padded proprio width for state inputs
  int chunk_len = 10;       // H
  int num_denoise_steps = 10;
  double time_min_period = 4e-3;  // sin/cos time-embedding periods, in units of t
  double time_max_period = 4.0;
  bool state_conditioning = false;  // VLASH: state MLP added to the time condition
  FutureMaskMode future_mask = FutureMaskMode::kConsistent;
  CorrectionConfig correction;
  double init_std = 0.02;  // N(0, std^2) init of Linear/Embedding weights
};

// Reads a model config YAML file; unknown fields and bad values throw foresight::Error naming
// file:line:field. Sections: name, vision, vlm, expert, action, correction (all optional).
Pi05Config LoadPi05Config(const std::string& path);

// The same from a parsed YAML document; errors name `where` as they would the file.
Pi05Config ParsePi05Config(const YAML::Node& node, const std::string& where);

// Checks internal consistency (head counts divide widths, equal depths, ...); throws Error.
void ValidatePi05Config(const Pi05Config& cfg, const std::string& where);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_CONFIG_H_
