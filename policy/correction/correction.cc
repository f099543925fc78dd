#include "policy/correction/correction.h"

#include <cmath>

#include "core/error.h"
#include "policy/pi05/attention.h"
#include "policy/pi05/flow_matching.h"
#include "policy/pi05/init.h"

namespace foresight::correction {
namespace {

torch::nn::LayerNorm MakeLn(int width, double eps) {
  return torch::nn::LayerNorm(torch::nn::LayerNormOptions({width}).eps(eps));
}

}  // namespace

MhaImpl::MhaImpl(int width, int heads) : num_heads(heads) {
  q_proj = register_module("q_proj", torch::nn::Linear(width, width));
  k_proj = register_module("k_proj", torch::nn::Linear(width, width));
  v_proj = register_module("v_proj", torch::nn::Linear(width, width));
  out_proj = register_module("out_proj", torch::nn::Linear(width, width));
}

torch::Tensor MhaImpl::forward(const torch::Tensor& q_in, const torch::Tensor& kv_in,
                               const torch::Tensor& key_mask) {
  torch::Tensor q = pi05::SplitHeads(q_proj->forward(q_in), num_heads);
  torch::Tensor k = pi05::SplitHeads(k_proj->forward(kv_in), num_heads);
  torch::Tensor v = pi05::SplitHeads(v_proj->forward(kv_in), num_heads);
  torch::Tensor mask;
  if (key_mask.defined()) {
    mask = key_mask.to(torch::kBool).unsqueeze(1).expand({q.size(0), q.size(2), k.size(2)});
  }
  const double scale = 1.0 / std::sqrt(static_cast<double>(q.size(-1)));
  return out_proj->forward(pi05::MergeHeads(pi05::MultiHeadAttention(q, k, v, mask, scale)));
}

FfnImpl::FfnImpl(int in, int hidden, int out) {
  fc1 = register_module("fc1", torch::nn::Linear(in, hidden));
  fc2 = register_module("fc2", torch::nn::Linear(hidden, out));
}

PreLnBlockImpl::PreLnBlockImpl(int width, int heads, int ffn_dim, double eps) {
  ln1 = register_module("ln1", MakeLn(width, eps));
  attn = register_module("attn", Mha(width, heads));
  ln2 = register_module("ln2", MakeLn(width, eps));
  ffn = register_module("ffn", Ffn(width, ffn_dim, width));
}

torch::Tensor PreLnBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& key_mask) {
  torch::Tensor h = ln1->forward(x);
  torch::Tensor y = x + attn->forward(h, h, key_mask);
  return y + ffn->forward(ln2->forward(y));
}

TokenReducerImpl::TokenReducerImpl(const CorrectionConfig& cfg, int vlm_dim, int token_dim) {
  queries = register_parameter("queries", torch::zeros({cfg.num_tokens, token_dim}));
  kv_proj = register_module("kv_proj", torch::nn::Linear(vlm_dim, token_dim));
  attn = register_module("attn", Mha(token_dim, cfg.num_reducer_heads));
  norm = register_module("norm", MakeLn(token_dim, cfg.layer_norm_eps));
  ffn = register_module("ffn", Ffn(token_dim, cfg.ffn_multiplier * token_dim, token_dim));
}

torch::Tensor TokenReducerImpl::forward(const torch::Tensor& hidden) {
  const int64_t b = hidden.size(0);
  torch::Tensor kv = kv_proj->forward(hidden.to(kv_proj->weight.scalar_type()));
  torch::Tensor q = queries.unsqueeze(0).expand({b, queries.size(0), queries.size(1)});
  // Jetson-PI passes kv_mask=None: padded and masked prefix positions are attended too.
  torch::Tensor x = norm->forward(attn->forward(q, kv, torch::Tensor()));
  return x + ffn->forward(x);
}

ActionPrefixEncoderImpl::ActionPrefixEncoderImpl(const CorrectionConfig& cfg, int action_dim) {
  const int e = cfg.action_embed_dim;
  in_proj = register_module("in_proj", torch::nn::Linear(action_dim, e));
  in_norm = register_module("in_norm", MakeLn(e, cfg.layer_norm_eps));
  block = register_module("block", PreLnBlock(e, cfg.action_encoder_heads, cfg.ffn_multiplier * e,
                                               cfg.layer_norm_eps));
  out_proj = register_module("out_proj", torch::nn::Linear(2 * e, cfg.action_encoder_out_dim));
}

torch::Tensor ActionPrefixEncoderImpl::forward(const torch::Tensor& actions,
                                               const torch::Tensor& mask) {
  FS_CHECK(actions.dim() == 3 && mask.dim() == 2 && mask.size(0) == actions.size(0) &&
               mask.size(1) == actions.size(1),
           "action prefix must be [B, L, A] with mask [B, L], got ", actions.sizes(), " and ",
           mask.sizes());
  const auto dtype = in_proj->weight.scalar_type();
  torch::Tensor m = mask.to(torch::kBool);
  torch::Tensor mf = m.to(dtype).unsqueeze(-1);  // [B, L, 1]
  torch::Tensor h = in_norm->forward(torch::silu(in_proj->forward(actions.to(dtype)))) * mf;
  h = block->forward(h, m) * mf;
  const int64_t b = actions.size(0), l = actions.size(1);
  // Last valid index (0 with a zero weight when nothing is valid).
  torch::Tensor steps = torch::arange(1, l + 1, m.options().dtype(torch::kLong));
  torch::Tensor idx = (m.to(torch::kLong) * steps).amax(1);  // [B]
  torch::Tensor any = (idx > 0).to(dtype).unsqueeze(-1);
  torch::Tensor gather = (idx - 1).clamp_min(0).view({b, 1, 1}).expand({b, 1, h.size(2)});
  torch::Tensor last = h.gather(1, gather).squeeze(1) * any;
  torch::Tensor mean = h.sum(1) / mf.sum(1).clamp_min(1.0);
  return out_proj->forward(torch::cat({last, mean}, -1));
}

torch::Tensor DeltaFeatures(const torch::Tensor& delta, int fourier_dim) {
  torch::Tensor d = delta.to(torch::kDouble).clamp_min(0.0);
  torch::Tensor sc = pi05::TimeEmbedding(d, fourier_dim, 1e-3, 1e3, torch::kDouble);
  return torch::cat({d.unsqueeze(-1), d.log1p().unsqueeze(-1), (d * d).unsqueeze(-1), sc}, -1);
}

FutureHeadImpl::FutureHeadImpl(const CorrectionConfig& cfg, int cond_dim, int token_dim)
    : logvar_clip(cfg.logvar_clip), residual_mean(cfg.residual_mean) {
  cond_proj = register_module("cond_proj", torch::nn::Linear(cond_dim, token_dim));
  film = register_module("film", torch::nn::Linear(cond_dim, 2 * token_dim));
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int i = 0; i < 2; ++i) {
    blocks->push_back(PreLnBlock(token_dim, cfg.num_future_heads, cfg.ffn_multiplier * token_dim,
                                 cfg.layer_norm_eps));
  }
  mean_head = register_module("mean_head", torch::nn::Linear(token_dim, token_dim));
  logvar_head = register_module("logvar_head", torch::nn::Linear(token_dim, token_dim));
}

std::pair<torch::Tensor, torch::Tensor> FutureHeadImpl::forward(const torch::Tensor& c_t,
                                                                const torch::Tensor& g) {
  torch::Tensor u = cond_proj->forward(g).unsqueeze(1);
  auto gb = film->forward(g).unsqueeze(1).chunk(2, -1);
  // Plain gamma (not 1 + gamma), as Jetson-PI.
  torch::Tensor x = gb[0] * (c_t + u) + gb[1];
  for (const auto& blk : *blocks) x = blk->as<PreLnBlockImpl>()->forward(x, torch::Tensor());
  torch::Tensor logvar = logvar_head->forward(x).clamp(-logvar_clip, logvar_clip);
  torch::Tensor mu = mean_head->forward(x);
  return {residual_mean ? c_t + mu : mu, logvar};
}

FutureCorrectionImpl::FutureCorrectionImpl(const CorrectionConfig& c, int vlm_dim, int token_dim,
                                           int action_dim, int proprio_dim)
    : cfg(c) {
  token_reducer = register_module("token_reducer", TokenReducer(c, vlm_dim, token_dim));
  action_encoder = register_module("action_encoder", ActionPrefixEncoder(c, action_dim));
  proprio_encoder = register_module(
      "proprio_encoder", Ffn(proprio_dim, c.proprio_embed_dim, c.proprio_embed_dim));
  time_encoder = register_module("time_encoder",
                                 Ffn(3 + c.time_fourier_dim, c.time_embed_dim, c.time_embed_dim));
  const int cond_dim = c.action_encoder_out_dim + c.proprio_embed_dim + c.time_embed_dim;
  future_head = register_module("future_head", FutureHead(c, cond_dim, token_dim));
  if (c.delta_tokens) {
    delta_embed = register_module("delta_embed", torch::nn::Embedding(torch::nn::EmbeddingOptions(
                                                     c.max_prefix_len + 1, token_dim)));
  }
  InitParameters(0, 0.02, /*faithful=*/true);
}

void FutureCorrectionImpl::InitParameters(std::uint64_t seed, double std, bool faithful) {
  pi05::InitModuleParameters(*this, seed, std, faithful);
  if (delta_embed) {
    torch::NoGradGuard no_grad;
    delta_embed->weight.zero_();
  }
}

torch::Tensor FutureCorrectionImpl::ExpertTokens(const torch::Tensor& mu,
                                                 const torch::Tensor& delta) {
  if (!delta_embed) return mu;
  FS_CHECK(delta.dim() == 1 && delta.size(0) == mu.size(0), "ExpertTokens: delta must be [",
           mu.size(0), "], got ", delta.sizes());
  const torch::Tensor idx =
      delta.round().clamp(0, cfg.max_prefix_len).to(torch::kLong).to(mu.device());
  return mu + delta_embed->forward(idx).unsqueeze(1).to(mu.scalar_type());
}

FutureOutput FutureCorrectionImpl::forward(const torch::Tensor& hidden,
                                           const torch::Tensor& proprio,
                                           const torch::Tensor& actions,
                                           const torch::Tensor& action_mask,
                                           const torch::Tensor& delta) {
  return FromReduced(token_reducer->forward(hidden), proprio, actions, action_mask, delta);
}

FutureOutput FutureCorrectionImpl::FromReduced(const torch::Tensor& c_t,
                                               const torch::Tensor& proprio,
                                               const torch::Tensor& actions,
                                               const torch::Tensor& action_mask,
                                               const torch::Tensor& delta) {
  const auto dtype = future_head->mean_head->weight.scalar_type();
  torch::Tensor c = c_t.to(dtype);
  torch::Tensor a = action_encoder->forward(actions, action_mask);
  torch::Tensor p = proprio_encoder->forward(proprio.to(dtype));
  torch::Tensor d = time_encoder->forward(DeltaFeatures(delta, cfg.time_fourier_dim).to(dtype));
  auto [mu, logvar] = future_head->forward(c, torch::cat({a, p, d}, -1));
  return {mu, logvar, c};
}

torch::Tensor FutureCorrectionImpl::Target(const torch::Tensor& future_hidden) {
  torch::NoGradGuard no_grad;
  return token_reducer->forward(future_hidden).detach();
}

torch::Tensor Confidence(const torch::Tensor& logvar) {
  return -logvar.flatten(1).mean(1);
}

torch::Tensor GaussianNll(const torch::Tensor& mu, const torch::Tensor& logvar,
                          const torch::Tensor& target) {
  return (0.5 * ((target - mu).pow(2) * torch::exp(-logvar) + logvar)).mean();
}

std::pair<torch::Tensor, torch::Tensor> PaperConfidenceLoss(const torch::Tensor& mu,
                                                            const torch::Tensor& logvar,
                                                            const torch::Tensor& target,
                                                            double lambda, bool detach_pred) {
  torch::Tensor l_pred = (mu - target).flatten(1).norm(2, 1);  // [B]
  torch::Tensor c_hat = Confidence(logvar);
  torch::Tensor ref = detach_pred ? l_pred.detach() : l_pred;
  torch::Tensor total = l_pred.mean() + lambda * (c_hat + ref).abs().mean();
  return {total, l_pred.mean()};
}

}  // namespace foresight::correction
