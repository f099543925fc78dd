// SigLIP vision tower (So400m/14 at full size) and PaliGemma's multi-modal projector.
//
// Submodule names follow Hugging Face SiglipVisionModel / openpi's PyTorch checkpoint, so
// named_parameters() under ...vision_tower are "vision_model.embeddings.patch_embedding.weight",
// "vision_model.encoder.layers.N.self_attn.q_proj.weight", ... (reference section 4.2).
#ifndef FORESIGHT_POLICY_PI05_SIGLIP_H_
#define FORESIGHT_POLICY_PI05_SIGLIP_H_

#include <torch/torch.h>

#include "policy/pi05/config.h"

namespace foresight::pi05 {

class SiglipEmbeddingsImpl : public torch::nn::Module {
 public:
  explicit SiglipEmbeddingsImpl(const SiglipConfig& cfg);
  // pixels: [N, 3, S, S] in [-1, 1] -> [N, P, width]. Patch embedding runs in fp32.
  torch::Tensor forward(const torch::Tensor& pixels);
  torch::nn::Conv2d patch_embedding{nullptr};
  torch::nn::Embedding position_embedding{nullptr};
};
TORCH_MODULE(SiglipEmbeddings);

class SiglipAttentionImpl : public torch::nn::Module {
 public:
  explicit SiglipAttentionImpl(const SiglipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& x);  // [N, T, W] -> [N, T, W], no mask
  torch::nn::Linear q_proj{nullptr}, k_proj{nullptr}, v_proj{nullptr}, out_proj{nullptr};
  int num_heads;
};
TORCH_MODULE(SiglipAttention);

class SiglipMlpImpl : public torch::nn::Module {
 public:
  explicit SiglipMlpImpl(const SiglipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& x);  // fc1 -> gelu(tanh) -> fc2
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(SiglipMlp);

class SiglipEncoderLayerImpl : public torch::nn::Module {
 public:
  explicit SiglipEncoderLayerImpl(const SiglipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& x);  // pre-LN block
  torch::nn::LayerNorm layer_norm1{nullptr}, layer_norm2{nullptr};
  SiglipAttention self_attn{nullptr};
  SiglipMlp mlp{nullptr};
};
TORCH_MODULE(SiglipEncoderLayer);

class SiglipEncoderImpl : public torch::nn::Module {
 public:
  explicit SiglipEncoderImpl(const SiglipConfig& cfg);
  torch::Tensor forward(torch::Tensor x);
  torch::nn::ModuleList layers{nullptr};
};
TORCH_MODULE(SiglipEncoder);

// "vision_model": embeddings -> encoder -> post_layernorm (no pooling head).
class SiglipVisionTransformerImpl : public torch::nn::Module {
 public:
  explicit SiglipVisionTransformerImpl(const SiglipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& pixels);  // [N,3,S,S] -> [N, P, width]
  SiglipEmbeddings embeddings{nullptr};
  SiglipEncoder encoder{nullptr};
  torch::nn::LayerNorm post_layernorm{nullptr};
};
TORCH_MODULE(SiglipVisionTransformer);

// "vision_tower": holds "vision_model" (the HF SiglipVisionModel nesting).
class SiglipVisionTowerImpl : public torch::nn::Module {
 public:
  explicit SiglipVisionTowerImpl(const SiglipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& pixels) { return vision_model->forward(pixels); }
  SiglipVisionTransformer vision_model{nullptr};
};
TORCH_MODULE(SiglipVisionTower);

// "multi_modal_projector": one Linear (with bias) from the ViT width to the VLM width.
class MultiModalProjectorImpl : public torch::nn::Module {
 public:
  MultiModalProjectorImpl(int vision_width, int vlm_width);
  torch::Tensor forward(const torch::Tensor& x) { return linear->forward(x); }
  torch::nn::Linear linear{nullptr};
};
TORCH_MODULE(MultiModalProjector);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_SIGLIP_H_
