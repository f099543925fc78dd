#include "policy/train/model_config_yaml.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <set>

namespace foresight::train {

namespace {

void Gemma(YAML::Emitter& e, const char* key, const pi05::GemmaConfig& g) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "width" << YAML::Value << g.width;
  e << YAML::Key << "depth" << YAML::Value << g.depth;
  e << YAML::Key << "mlp_dim" << YAML::Value << g.mlp_dim;
  e << YAML::Key << "num_heads" << YAML::Value << g.num_heads;
  e << YAML::Key << "num_kv_heads" << YAML::Value << g.num_kv_heads;
  e << YAML::Key << "head_dim" << YAML::Value << g.head_dim;
  e << YAML::Key << "rms_norm_eps" << YAML::Value << g.rms_norm_eps;
  e << YAML::Key << "rope_base" << YAML::Value << g.rope_base;
  e << YAML::EndMap;
}

void Flatten(const YAML::Node& n, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      Flatten(kv.second, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (n.IsScalar()) {
    out[prefix] = n.Scalar();
  } else {
    YAML::Emitter e;
    e << YAML::Flow << n;
    out[prefix] = e.c_str();
  }
}

}  // namespace

std::string ModelConfigToYaml(const pi05::Pi05Config& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  e << YAML::Key << "vision" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "image_size_px" << YAML::Value << c.vision.image_size_px;
  e << YAML::Key << "patch_size_px" << YAML::Value << c.vision.patch_size_px;
  e << YAML::Key << "width" << YAML::Value << c.vision.width;
  e << YAML::Key << "depth" << YAML::Value << c.vision.depth;
  e << YAML::Key << "mlp_dim" << YAML::Value << c.vision.mlp_dim;
  e << YAML::Key << "num_heads" << YAML::Value << c.vision.num_heads;
  e << YAML::Key << "layer_norm_eps" << YAML::Value << c.vision.layer_norm_eps;
  e << YAML::EndMap;
  Gemma(e, "vlm", c.vlm);
  Gemma(e, "expert", c.expert);
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "vocab_size" << YAML::Value << c.vocab_size;
  e << YAML::Key << "num_cameras" << YAML::Value << c.num_cameras;
  e << YAML::Key << "max_token_len" << YAML::Value << c.max_token_len;
  e << YAML::Key << "action_dim" << YAML::Value << c.action_dim;
  e << YAML::Key << "proprio_dim" << YAML::Value << c.proprio_dim;
  e << YAML::Key << "chunk_len" << YAML::Value << c.chunk_len;
  e << YAML::Key << "num_denoise_steps" << YAML::Value << c.num_denoise_steps;
  e << YAML::Key << "time_min_period" << YAML::Value << c.time_min_period;
  e << YAML::Key << "time_max_period" << YAML::Value << c.time_max_period;
  e << YAML::Key << "state_conditioning" << YAML::Value << c.state_conditioning;
  e << YAML::Key << "future_mask" << YAML::Value
    << (c.future_mask == pi05::FutureMaskMode::kConsistent ? "consistent" : "jetson_pi");
  e << YAML::Key << "init_std" << YAML::Value << c.init_std;
  e << YAML::EndMap;
  const auto& k = c.correction;
  e << YAML::Key << "correction" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << k.enabled;
  e << YAML::Key << "num_tokens" << YAML::Value << k.num_tokens;
  e << YAML::Key << "num_reducer_heads" << YAML::Value << k.num_reducer_heads;
  e << YAML::Key << "num_future_heads" << YAML::Value << k.num_future_heads;
  e << YAML::Key << "action_embed_dim" << YAML::Value << k.action_embed_dim;
  e << YAML::Key << "action_encoder_out_dim" << YAML::Value << k.action_encoder_out_dim;
  e << YAML::Key << "action_encoder_heads" << YAML::Value << k.action_encoder_heads;
  e << YAML::Key << "proprio_embed_dim" << YAML::Value << k.proprio_embed_dim;
  e << YAML::Key << "time_embed_dim" << YAML::Value << k.time_embed_dim;
  e << YAML::Key << "time_fourier_dim" << YAML::Value << k.time_fourier_dim;
  e << YAML::Key << "ffn_multiplier" << YAML::Value << k.ffn_multiplier;
  e << YAML::Key << "max_prefix_len" << YAML::Value << k.max_prefix_len;
  e << YAML::Key << "layer_norm_eps" << YAML::Value << k.layer_norm_eps;
  e << YAML::Key << "logvar_clip" << YAML::Value << k.logvar_clip;
  e << YAML::Key << "residual_mean" << YAML::Value << k.residual_mean;
  e << YAML::Key << "delta_tokens" << YAML::Value << k.delta_tokens;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::vector<std::string> DiffConfigYaml(const std::string& a, const std::string& b) {
  std::map<std::string, std::string> fa, fb;
  Flatten(YAML::Load(a), "", fa);
  Flatten(YAML::Load(b), "", fb);
  std::set<std::string> keys;
  for (const auto& kv : fa) keys.insert(kv.first);
  for (const auto& kv : fb) keys.insert(kv.first);
  std::vector<std::string> out;
  for (const auto& k : keys) {
    const std::string va = fa.count(k) ? fa[k] : "<absent>";
    const std::string vb = fb.count(k) ? fb[k] : "<absent>";
    if (va != vb) out.push_back(k + ": " + va + " != " + vb);
  }
  return out;
}

}  // namespace foresight::train
