#include "policy/pi05/siglip.h"

#include <cmath>

#include "policy/pi05/attention.h"

namespace foresight::pi05 {

SiglipEmbeddingsImpl::SiglipEmbeddingsImpl(const SiglipConfig& cfg) {
  patch_embedding = register_module(
      "patch_embedding",
      torch::nn::Conv2d(torch::nn::Conv2dOptions(3, cfg.width, cfg.patch_size_px)
                            .stride(cfg.patch_size_px)
                            .bias(true)));
  position_embedding = register_module(
      "position_embedding", torch::nn::Embedding(cfg.num_patches(), cfg.width));
}

torch::Tensor SiglipEmbeddingsImpl::forward(const torch::Tensor& pixels) {
  // openpi keeps the stem in fp32 even when the model runs in bf16.
  const auto w = patch_embedding->weight;
  torch::Tensor x = patch_embedding->forward(pixels.to(w.scalar_type()));
  x = x.flatten(2).transpose(1, 2);  // [N, P, W], row-major patch order as HF
  return x + position_embedding->weight.unsqueeze(0).to(x.scalar_type());
}

SiglipAttentionImpl::SiglipAttentionImpl(const SiglipConfig& cfg) : num_heads(cfg.num_heads) {
  q_proj = register_module("q_proj", torch::nn::Linear(cfg.width, cfg.width));
  k_proj = register_module("k_proj", torch::nn::Linear(cfg.width, cfg.width));
  v_proj = register_module("v_proj", torch::nn::Linear(cfg.width, cfg.width));
  out_proj = register_module("out_proj", torch::nn::Linear(cfg.width, cfg.width));
}

torch::Tensor SiglipAttentionImpl::forward(const torch::Tensor& x) {
  torch::Tensor q = SplitHeads(q_proj->forward(x), num_heads);
  torch::Tensor k = SplitHeads(k_proj->forward(x), num_heads);
  torch::Tensor v = SplitHeads(v_proj->forward(x), num_heads);
  const double scale = 1.0 / std::sqrt(static_cast<double>(q.size(-1)));
  return out_proj->forward(MergeHeads(MultiHeadAttention(q, k, v, torch::Tensor(), scale)));
}

SiglipMlpImpl::SiglipMlpImpl(const SiglipConfig& cfg) {
  fc1 = register_module("fc1", torch::nn::Linear(cfg.width, cfg.mlp_dim));
  fc2 = register_module("fc2", torch::nn::Linear(cfg.mlp_dim, cfg.width));
}

torch::Tensor SiglipMlpImpl::forward(const torch::Tensor& x) {
  return fc2->forward(torch::gelu(fc1->forward(x), "tanh"));
}

static torch::nn::LayerNorm MakeLayerNorm(int width, double eps) {
  return torch::nn::LayerNorm(torch::nn::LayerNormOptions({width}).eps(eps));
}

SiglipEncoderLayerImpl::SiglipEncoderLayerImpl(const SiglipConfig& cfg) {
  layer_norm1 = register_module("layer_norm1", MakeLayerNorm(cfg.width, cfg.layer_norm_eps));
  self_attn = register_module("self_attn", SiglipAttention(cfg));
  layer_norm2 = register_module("layer_norm2", MakeLayerNorm(cfg.width, cfg.layer_norm_eps));
  mlp = register_module("mlp", SiglipMlp(cfg));
}

torch::Tensor SiglipEncoderLayerImpl::forward(const torch::Tensor& x) {
  torch::Tensor h = x + self_attn->forward(layer_norm1->forward(x));
  return h + mlp->forward(layer_norm2->forward(h));
}

SiglipEncoderImpl::SiglipEncoderImpl(const SiglipConfig& cfg) {
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < cfg.depth; ++i) layers->push_back(SiglipEncoderLayer(cfg));
}

torch::Tensor SiglipEncoderImpl::forward(torch::Tensor x) {
  for (const auto& layer : *layers) x = layer->as<SiglipEncoderLayerImpl>()->forward(x);
  return x;
}

SiglipVisionTransformerImpl::SiglipVisionTransformerImpl(const SiglipConfig& cfg) {
  embeddings = register_module("embeddings", SiglipEmbeddings(cfg));
  encoder = register_module("encoder", SiglipEncoder(cfg));
  post_layernorm = register_module("post_layernorm", MakeLayerNorm(cfg.width, cfg.layer_norm_eps));
}

torch::Tensor SiglipVisionTransformerImpl::forward(const torch::Tensor& pixels) {
  torch::Tensor x = embeddings->forward(pixels);
  // Encoder blocks run in the model dtype (the stem may be fp32 while the blocks are bf16).
  x = x.to(encoder->layers->ptr(0)->as<SiglipEncoderLayerImpl>()->mlp->fc1->weight.scalar_type());
  return post_layernorm->forward(encoder->forward(x));
}

SiglipVisionTowerImpl::SiglipVisionTowerImpl(const SiglipConfig& cfg) {
  vision_model = register_module("vision_model", SiglipVisionTransformer(cfg));
}

MultiModalProjectorImpl::MultiModalProjectorImpl(int vision_width, int vlm_width) {
  linear = register_module("linear", torch::nn::Linear(vision_width, vlm_width));
}

}  // namespace foresight::pi05
