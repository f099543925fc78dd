// Gemma decoder pieces for pi0.5's two streams: the PaliGemma VLM (Gemma-2B at full size) and
// the action expert (Gemma-300M with adaRMS time conditioning).
//
// Names follow HF GemmaModel and openpi's PyTorch port: "embed_tokens", "layers.N.input_layernorm",
// "layers.N.self_attn.{q,k,v,o}_proj", "layers.N.post_attention_layernorm",
// "layers.N.mlp.{gate,up,down}_proj", "norm". A plain norm owns "weight"; an adaRMS norm owns
// "dense.{weight,bias}" instead (pi05 expert, reference section 3.5).
//
// The layers expose their pieces (Qkv, output projection, MLP) rather than a monolithic forward,
// because pi0.5 runs both streams through one joint attention per layer (see joint_forward.h).
#ifndef FORESIGHT_POLICY_PI05_GEMMA_H_
#define FORESIGHT_POLICY_PI05_GEMMA_H_

#include <torch/torch.h>

#include <tuple>

#include "policy/pi05/config.h"

namespace foresight::pi05 {

// Gemma RMSNorm: x * rsqrt(mean(x^2) + eps) * (1 + w), computed in fp32 (w starts at 0).
// With cond_dim > 0 it is adaRMS instead: no weight; dense(cond) -> (scale, shift, gate) and
// out = rms(x) * (1 + scale) + shift, and the gate is returned for the gated residual.
class GemmaNormImpl : public torch::nn::Module {
 public:
  GemmaNormImpl(int width, double eps, int cond_dim);
  // x: [B, T, W]; cond: [B, cond_dim] (adaRMS only). Returns (normed in x's dtype, gate [B, 1, W]
  // or undefined for a plain norm).
  std::tuple<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x,
                                                   const torch::Tensor& cond);
  bool adaptive() const { return cond_dim_ > 0; }
  torch::Tensor weight;                 // plain norm
  torch::nn::Linear dense{nullptr};     // adaRMS
 private:
  double eps_;
  int cond_dim_;
};
TORCH_MODULE(GemmaNorm);

class GemmaAttentionImpl : public torch::nn::Module {
 public:
  explicit GemmaAttentionImpl(const GemmaConfig& cfg);
  // x: [B, T, W], positions [B, T] -> q [B, Hq, T, D] (RoPE applied, not yet scaled),
  // k [B, Hkv, T, D] (RoPE applied), v [B, Hkv, T, D].
  std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> Qkv(const torch::Tensor& x,
                                                              const torch::Tensor& positions);
  torch::nn::Linear q_proj{nullptr}, k_proj{nullptr}, v_proj{nullptr}, o_proj{nullptr};
  GemmaConfig cfg;
};
TORCH_MODULE(GemmaAttention);

// GeGLU: down(gelu_tanh(gate(x)) * up(x)), no biases.
class GemmaMlpImpl : public torch::nn::Module {
 public:
  explicit GemmaMlpImpl(const GemmaConfig& cfg);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear gate_proj{nullptr}, up_proj{nullptr}, down_proj{nullptr};
};
TORCH_MODULE(GemmaMlp);

class GemmaDecoderLayerImpl : public torch::nn::Module {
 public:
  GemmaDecoderLayerImpl(const GemmaConfig& cfg, int cond_dim);
  GemmaNorm input_layernorm{nullptr};
  GemmaAttention self_attn{nullptr};
  GemmaNorm post_attention_layernorm{nullptr};
  GemmaMlp mlp{nullptr};
};
TORCH_MODULE(GemmaDecoderLayer);

// A Gemma stack: optional token embedding (vocab_size > 0), layers, final norm.
class GemmaModelImpl : public torch::nn::Module {
 public:
  GemmaModelImpl(const GemmaConfig& cfg, int vocab_size, int cond_dim);
  // Token ids [B, L] -> embeddings scaled by sqrt(width) (Gemma's text-embedding scale).
  torch::Tensor EmbedTokens(const torch::Tensor& ids);
  GemmaDecoderLayerImpl& layer(int i) { return *layers->ptr(i)->as<GemmaDecoderLayerImpl>(); }
  torch::nn::Embedding embed_tokens{nullptr};
  torch::nn::ModuleList layers{nullptr};
  GemmaNorm norm{nullptr};
  GemmaConfig cfg;
};
TORCH_MODULE(GemmaModel);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_GEMMA_H_
