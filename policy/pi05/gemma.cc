#include "policy/pi05/gemma.h"

#include <cmath>

#include "policy/pi05/attention.h"

namespace foresight::pi05 {

GemmaNormImpl::GemmaNormImpl(int width, double eps, int cond_dim) : eps_(eps), cond_dim_(cond_dim) {
  if (cond_dim > 0) {
    dense = register_module("dense", torch::nn::Linear(cond_dim, 3 * width));
  } else {
    weight = register_parameter("weight", torch::zeros({width}));
  }
}

std::tuple<torch::Tensor, torch::Tensor> GemmaNormImpl::forward(const torch::Tensor& x,
                                                                const torch::Tensor& cond) {
  const auto compute = x.scalar_type() == torch::kDouble ? torch::kDouble : torch::kFloat;
  torch::Tensor xf = x.to(compute);
  torch::Tensor normed = xf * torch::rsqrt(xf.pow(2).mean(-1, /*keepdim=*/true) + eps_);
  if (!adaptive()) {
    return {(normed * (1.0 + weight.to(compute))).to(x.scalar_type()), torch::Tensor()};
  }
  TORCH_CHECK(cond.defined(), "adaRMS norm needs a condition vector");
  torch::Tensor mod = dense->forward(cond.to(dense->weight.scalar_type())).to(compute);
  auto parts = mod.unsqueeze(1).chunk(3, -1);  // scale, shift, gate: [B, 1, W] each
  normed = normed * (1.0 + parts[0]) + parts[1];
  return {normed.to(x.scalar_type()), parts[2].to(x.scalar_type())};
}

GemmaAttentionImpl::GemmaAttentionImpl(const GemmaConfig& c) : cfg(c) {
  auto lin = [](int in, int out) { return torch::nn::Linear(torch::nn::LinearOptions(in, out).bias(false)); };
  q_proj = register_module("q_proj", lin(c.width, c.num_heads * c.head_dim));
  k_proj = register_module("k_proj", lin(c.width, c.num_kv_heads * c.head_dim));
  v_proj = register_module("v_proj", lin(c.width, c.num_kv_heads * c.head_dim));
  o_proj = register_module("o_proj", lin(c.num_heads * c.head_dim, c.width));
}

std::tuple<torch::Tensor, torch::Tensor, torch::Tensor> GemmaAttentionImpl::Qkv(
    const torch::Tensor& x, const torch::Tensor& positions) {
  torch::Tensor q = SplitHeads(q_proj->forward(x), cfg.num_heads);
  torch::Tensor k = SplitHeads(k_proj->forward(x), cfg.num_kv_heads);
  torch::Tensor v = SplitHeads(v_proj->forward(x), cfg.num_kv_heads);
  return {ApplyRope(q, positions, cfg.rope_base), ApplyRope(k, positions, cfg.rope_base), v};
}

GemmaMlpImpl::GemmaMlpImpl(const GemmaConfig& c) {
  auto lin = [](int in, int out) { return torch::nn::Linear(torch::nn::LinearOptions(in, out).bias(false)); };
  gate_proj = register_module("gate_proj", lin(c.width, c.mlp_dim));
  up_proj = register_module("up_proj", lin(c.width, c.mlp_dim));
  down_proj = register_module("down_proj", lin(c.mlp_dim, c.width));
}

torch::Tensor GemmaMlpImpl::forward(const torch::Tensor& x) {
  return down_proj->forward(torch::gelu(gate_proj->forward(x), "tanh") * up_proj->forward(x));
}

GemmaDecoderLayerImpl::GemmaDecoderLayerImpl(const GemmaConfig& c, int cond_dim) {
  input_layernorm = register_module("input_layernorm", GemmaNorm(c.width, c.rms_norm_eps, cond_dim));
  self_attn = register_module("self_attn", GemmaAttention(c));
  post_attention_layernorm =
      register_module("post_attention_layernorm", GemmaNorm(c.width, c.rms_norm_eps, cond_dim));
  mlp = register_module("mlp", GemmaMlp(c));
}

GemmaModelImpl::GemmaModelImpl(const GemmaConfig& c, int vocab_size, int cond_dim) : cfg(c) {
  if (vocab_size > 0) {
    embed_tokens = register_module("embed_tokens", torch::nn::Embedding(vocab_size, c.width));
  }
  layers = register_module("layers", torch::nn::ModuleList());
  for (int i = 0; i < c.depth; ++i) layers->push_back(GemmaDecoderLayer(c, cond_dim));
  norm = register_module("norm", GemmaNorm(c.width, c.rms_norm_eps, cond_dim));
}

torch::Tensor GemmaModelImpl::EmbedTokens(const torch::Tensor& ids) {
  TORCH_CHECK(!embed_tokens.is_empty(), "this Gemma stack has no token embedding");
  torch::Tensor e = embed_tokens->forward(ids);
  // HF rounds the normaliser to the activation dtype (45.25 in bf16); do the same.
  torch::Tensor scale = torch::tensor(std::sqrt(static_cast<double>(cfg.width)), e.options());
  return e * scale;
}

}  // namespace foresight::pi05
