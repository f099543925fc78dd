#include "policy/pi05/config.h"

#include "core/error.h"
#include "core/yaml_fields.h"

namespace foresight::pi05 {
namespace {

void ReadSiglip(const YamlFields& f, SiglipConfig& c) {
  f.RejectUnknown({"image_size_px", "patch_size_px", "width", "depth", "mlp_dim", "num_heads",
                   "layer_norm_eps"});
  c.image_size_px = f.Get<int>("image_size_px", c.image_size_px);
  c.patch_size_px = f.Get<int>("patch_size_px", c.patch_size_px);
  c.width = f.Get<int>("width", c.width);
  c.depth = f.Get<int>("depth", c.depth);
  c.mlp_dim = f.Get<int>("mlp_dim", c.mlp_dim);
  c.num_heads = f.Get<int>("num_heads", c.num_heads);
  c.layer_norm_eps = f.Get<double>("layer_norm_eps", c.layer_norm_eps);
  FS_CHECK(c.patch_size_px > 0 && c.image_size_px % c.patch_size_px == 0, f.Where("patch_size_px"),
           ": image_size_px ", c.image_size_px, " must be a positive multiple of patch_size_px ",
           c.patch_size_px);
  FS_CHECK(c.width > 0 && c.num_heads > 0 && c.width % c.num_heads == 0, f.Where("num_heads"),
           ": width ", c.width, " must be divisible by num_heads ", c.num_heads);
  FS_CHECK(c.depth >= 1 && c.mlp_dim >= 1, f.Where("depth"), ": depth and mlp_dim must be >= 1");
}

void ReadGemma(const YamlFields& f, GemmaConfig& c) {
  f.RejectUnknown({"width", "depth", "mlp_dim", "num_heads", "num_kv_heads", "head_dim",
                   "rms_norm_eps", "rope_base"});
  c.width = f.Get<int>("width", c.width);
  c.depth = f.Get<int>("depth", c.depth);
  c.mlp_dim = f.Get<int>("mlp_dim", c.mlp_dim);
  c.num_heads = f.Get<int>("num_heads", c.num_heads);
  c.num_kv_heads = f.Get<int>("num_kv_heads", c.num_kv_heads);
  c.head_dim = f.Get<int>("head_dim", c.head_dim);
  c.rms_norm_eps = f.Get<double>("rms_norm_eps", c.rms_norm_eps);
  c.rope_base = f.Get<double>("rope_base", c.rope_base);
  FS_CHECK(c.width > 0 && c.depth > 0 && c.mlp_dim > 0, f.Where("width"),
           ": width, depth and mlp_dim must be positive");
  FS_CHECK(c.num_kv_heads > 0 && c.num_heads % c.num_kv_heads == 0, f.Where("num_kv_heads"),
           ": num_heads ", c.num_heads, " must be a multiple of num_kv_heads ", c.num_kv_heads);
  FS_CHECK(c.head_dim > 0 && c.head_dim % 2 == 0, f.Where("head_dim"),
           ": head_dim must be positive and even (RoPE half-split), got ", c.head_dim);
}

void ReadCorrection(const YamlFields& f, CorrectionConfig& c) {
  f.RejectUnknown({"enabled", "num_tokens", "num_reducer_heads", "num_future_heads",
                   "action_embed_dim", "action_encoder_out_dim", "action_encoder_heads",
                   "proprio_embed_dim", "time_embed_dim", "time_fourier_dim", "ffn_multiplier",
                   "max_prefix_len", "layer_norm_eps", "logvar_clip", "residual_mean",
                   "delta_tokens"});
  c.enabled = f.Get<bool>("enabled", c.enabled);
  c.num_tokens = f.Get<int>("num_tokens", c.num_tokens);
  c.num_reducer_heads = f.Get<int>("num_reducer_heads", c.num_reducer_heads);
  c.num_future_heads = f.Get<int>("num_future_heads", c.num_future_heads);
  c.action_embed_dim = f.Get<int>("action_embed_dim", c.action_embed_dim);
  c.action_encoder_out_dim = f.Get<int>("action_encoder_out_dim", c.action_encoder_out_dim);
  c.action_encoder_heads = f.Get<int>("action_encoder_heads", c.action_encoder_heads);
  c.proprio_embed_dim = f.Get<int>("proprio_embed_dim", c.proprio_embed_dim);
  c.time_embed_dim = f.Get<int>("time_embed_dim", c.time_embed_dim);
  c.time_fourier_dim = f.Get<int>("time_fourier_dim", c.time_fourier_dim);
  c.ffn_multiplier = f.Get<int>("ffn_multiplier", c.ffn_multiplier);
  c.max_prefix_len = f.Get<int>("max_prefix_len", c.max_prefix_len);
  c.layer_norm_eps = f.Get<double>("layer_norm_eps", c.layer_norm_eps);
  c.logvar_clip = f.Get<double>("logvar_clip", c.logvar_clip);
  c.residual_mean = f.Get<bool>("residual_mean", c.residual_mean);
  c.delta_tokens = f.Get<bool>("delta_tokens", c.delta_tokens);
  FS_CHECK(c.num_tokens > 0, f.Where("num_tokens"), ": must be positive, got ", c.num_tokens);
  FS_CHECK(c.time_fourier_dim > 0 && c.time_fourier_dim % 2 == 0, f.Where("time_fourier_dim"),
           ": must be positive and even, got ", c.time_fourier_dim);
  FS_CHECK(c.action_encoder_heads > 0 && c.action_embed_dim % c.action_encoder_heads == 0,
           f.Where("action_encoder_heads"), ": action_embed_dim ", c.action_embed_dim,
           " must be divisible by action_encoder_heads ", c.action_encoder_heads);
  FS_CHECK(c.logvar_clip > 0, f.Where("logvar_clip"), ": must be positive");
}

}  // namespace

void ValidatePi05Config(const Pi05Config& cfg, const std::string& where) {
  FS_CHECK(cfg.vlm.depth == cfg.expert.depth, where, ": vlm.depth ", cfg.vlm.depth,
           " must equal expert.depth ", cfg.expert.depth, " (joint attention per layer)");
  FS_CHECK(cfg.vlm.num_heads == cfg.expert.num_heads &&
               cfg.vlm.num_kv_heads == cfg.expert.num_kv_heads &&
               cfg.vlm.head_dim == cfg.expert.head_dim,
           where, ": vlm and expert must have equal num_heads, num_kv_heads and head_dim");
  FS_CHECK(cfg.vocab_size > 2, where, ": vocab_size must be > 2, got ", cfg.vocab_size);
  FS_CHECK(cfg.num_cameras >= 1, where, ": num_cameras must be >= 1");
  FS_CHECK(cfg.max_token_len >= 1, where, ": max_token_len must be >= 1");
  FS_CHECK(cfg.action_dim >= 7 && cfg.proprio_dim >= 8, where,
           ": action_dim must be >= 7 and proprio_dim >= 8");
  FS_CHECK(cfg.chunk_len >= 1 && cfg.num_denoise_steps >= 1, where,
           ": chunk_len and num_denoise_steps must be >= 1");
  FS_CHECK(cfg.expert.width % 2 == 0, where, ": expert.width must be even (sin/cos embedding)");
  if (cfg.correction.enabled) {
    FS_CHECK(cfg.expert.width % cfg.correction.num_reducer_heads == 0 &&
                 cfg.expert.width % cfg.correction.num_future_heads == 0,
             where, ": expert.width ", cfg.expert.width,
             " must be divisible by correction.num_reducer_heads and num_future_heads");
  }
}

Pi05Config LoadPi05Config(const std::string& path) {
  return ParsePi05Config(LoadYamlFile(path), path);
}

Pi05Config ParsePi05Config(const YAML::Node& node, const std::string& path) {
  FS_CHECK(node.IsMap(), path, ": a model config must be a YAML mapping (name, vision, vlm, ...)");
  YamlFields root(node, path);
  root.RejectUnknown({"name", "vision", "vlm", "expert", "model", "correction"});
  Pi05Config cfg;
  cfg.name = root.Get<std::string>("name", cfg.name);
  if (root.Has("vision")) ReadSiglip(root.Child("vision"), cfg.vision);
  if (root.Has("vlm")) ReadGemma(root.Child("vlm"), cfg.vlm);
  if (root.Has("expert")) ReadGemma(root.Child("expert"), cfg.expert);
  if (root.Has("model")) {
    YamlFields m = root.Child("model");
    m.RejectUnknown({"vocab_size", "num_cameras", "max_token_len", "action_dim", "proprio_dim",
                     "chunk_len", "num_denoise_steps", "time_min_period", "time_max_period",
                     "state_conditioning", "future_mask", "init_std"});
    cfg.vocab_size = m.Get<int>("vocab_size", cfg.vocab_size);
    cfg.num_cameras = m.Get<int>("num_cameras", cfg.num_cameras);
    cfg.max_token_len = m.Get<int>("max_token_len", cfg.max_token_len);
    cfg.action_dim = m.Get<int>("action_dim", cfg.action_dim);
    cfg.proprio_dim = m.Get<int>("proprio_dim", cfg.proprio_dim);
    cfg.chunk_len = m.Get<int>("chunk_len", cfg.chunk_len);
    cfg.num_denoise_steps = m.Get<int>("num_denoise_steps", cfg.num_denoise_steps);
    cfg.time_min_period = m.Get<double>("time_min_period", cfg.time_min_period);
    cfg.time_max_period = m.Get<double>("time_max_period", cfg.time_max_period);
    cfg.state_conditioning = m.Get<bool>("state_conditioning", cfg.state_conditioning);
    cfg.init_std = m.Get<double>("init_std", cfg.init_std);
    const std::string mode = m.Get<std::string>("future_mask", "consistent");
    if (mode == "consistent") {
      cfg.future_mask = FutureMaskMode::kConsistent;
    } else if (mode == "jetson_pi") {
      cfg.future_mask = FutureMaskMode::kJetsonPi;
    } else {
      throw Error(StrCat(m.Where("future_mask"), ": unknown value '", mode,
                         "' (expected consistent or jetson_pi)"));
    }
    FS_CHECK(cfg.time_min_period > 0 && cfg.time_max_period > cfg.time_min_period,
             m.Where("time_max_period"), ": need 0 < time_min_period < time_max_period");
  }
  if (root.Has("correction")) ReadCorrection(root.Child("correction"), cfg.correction);
  ValidatePi05Config(cfg, path);
  return cfg;
}

}  // namespace foresight::pi05
