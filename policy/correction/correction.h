// The Jetson-PI future correction module ("world model"), reference section 1.2.
//
// Given the VLM's final hidden states H_t at an observation, the proprio at that time, the
// actions committed since then (a variable-length prefix, masked) and the gap delta in control
// steps, it predicts the compressed VLM state C_{t+delta}: mean mu [B, T', D] and log variance
// [B, T', D], D = the action expert's width. mu is prepended to the expert's suffix; the
// confidence kappa = -mean(log sigma^2) drives confidence-based scheduling.
//
// Parameter names (ours; Jetson-PI's checkpoints are Flax): token_reducer.{queries, kv_proj,
// attn.{q,k,v,out}_proj, norm, ffn.{fc1,fc2}}, action_encoder.{in_proj, in_norm, block.*,
// out_proj}, proprio_encoder.{fc1,fc2}, time_encoder.{fc1,fc2}, future_head.{cond_proj, film,
// blocks.N.*, mean_head, logvar_head}.
#ifndef FORESIGHT_POLICY_CORRECTION_CORRECTION_H_
#define FORESIGHT_POLICY_CORRECTION_CORRECTION_H_

#include <torch/torch.h>

#include <cstdint>

#include "policy/pi05/config.h"

namespace foresight::correction {

using pi05::CorrectionConfig;

// Multi-head attention with separate q/k/v/out projections (all with bias).
class MhaImpl : public torch::nn::Module {
 public:
  MhaImpl(int width, int num_heads);
  // q_in [B, Tq, W], kv_in [B, Tk, W]; key_mask [B, Tk] bool (true = attend) or undefined.
  torch::Tensor forward(const torch::Tensor& q_in, const torch::Tensor& kv_in,
                        const torch::Tensor& key_mask);
  torch::nn::Linear q_proj{nullptr}, k_proj{nullptr}, v_proj{nullptr}, out_proj{nullptr};
  int num_heads;
};
TORCH_MODULE(Mha);

// Linear -> SiLU -> Linear.
class FfnImpl : public torch::nn::Module {
 public:
  FfnImpl(int in, int hidden, int out);
  torch::Tensor forward(const torch::Tensor& x) { return fc2->forward(torch::silu(fc1->forward(x))); }
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
};
TORCH_MODULE(Ffn);

// Pre-LN self-attention block: x + attn(ln1(x)), then + ffn(ln2(x)).
class PreLnBlockImpl : public torch::nn::Module {
 public:
  PreLnBlockImpl(int width, int num_heads, int ffn_dim, double eps);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& key_mask);
  torch::nn::LayerNorm ln1{nullptr}, ln2{nullptr};
  Mha attn{nullptr};
  Ffn ffn{nullptr};
};
TORCH_MODULE(PreLnBlock);

// Q-Former-like reducer: T' learned queries cross-attend over H (no key mask, as Jetson-PI),
// post-LN, then a residual FFN. [B, N, vlm_dim] -> [B, T', token_dim].
class TokenReducerImpl : public torch::nn::Module {
 public:
  TokenReducerImpl(const CorrectionConfig& cfg, int vlm_dim, int token_dim);
  torch::Tensor forward(const torch::Tensor& hidden);
  torch::Tensor queries;
  torch::nn::Linear kv_proj{nullptr};
  Mha attn{nullptr};
  torch::nn::LayerNorm norm{nullptr};
  Ffn ffn{nullptr};
};
TORCH_MODULE(TokenReducer);

// Committed actions [B, L, A] + mask [B, L] -> [B, action_encoder_out_dim]. No positions: order
// enters only through "which token is last". An all-masked prefix (delta = 0) gives zeros pooled.
class ActionPrefixEncoderImpl : public torch::nn::Module {
 public:
  ActionPrefixEncoderImpl(const CorrectionConfig& cfg, int action_dim);
  torch::Tensor forward(const torch::Tensor& actions, const torch::Tensor& mask);
  torch::nn::Linear in_proj{nullptr};
  torch::nn::LayerNorm in_norm{nullptr};
  PreLnBlock block{nullptr};
  torch::nn::Linear out_proj{nullptr};
};
TORCH_MODULE(ActionPrefixEncoder);

// The 19 raw delta features: delta, log(1 + delta), delta^2, 8 sin + 8 cos (periods 1e-3..1e3).
torch::Tensor DeltaFeatures(const torch::Tensor& delta, int fourier_dim);

class FutureHeadImpl : public torch::nn::Module {
 public:
  FutureHeadImpl(const CorrectionConfig& cfg, int cond_dim, int token_dim);
  // c_t [B, T', D], g [B, cond_dim] -> (mu, logvar clipped), each [B, T', D].
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& c_t, const torch::Tensor& g);
  torch::nn::Linear cond_proj{nullptr}, film{nullptr};
  torch::nn::ModuleList blocks{nullptr};
  torch::nn::Linear mean_head{nullptr}, logvar_head{nullptr};
  double logvar_clip;
  bool residual_mean;
};
TORCH_MODULE(FutureHead);

struct FutureOutput {
  torch::Tensor mu;       // [B, T', D]
  torch::Tensor logvar;   // [B, T', D], in [-clip, clip]
  torch::Tensor current;  // [B, T', D] c_t = reducer(H_t): the "no change" prediction
};

class FutureCorrectionImpl : public torch::nn::Module {
 public:
  // vlm_dim: VLM width (H_t feature size); token_dim: expert width; action_dim / proprio_dim:
  // padded model-space widths (32 in pi0.5).
  FutureCorrectionImpl(const CorrectionConfig& cfg, int vlm_dim, int token_dim, int action_dim,
                       int proprio_dim);
  // hidden [B, N, vlm_dim]; proprio [B, P]; actions [B, L, A]; action_mask [B, L] bool;
  // delta [B] control steps (clamped at >= 0).
  FutureOutput forward(const torch::Tensor& hidden, const torch::Tensor& proprio,
                       const torch::Tensor& actions, const torch::Tensor& action_mask,
                       const torch::Tensor& delta);
  // forward() after its reducer call, from c_t = reducer(H_t) [B, T', D] (a training cache of
  // reduced tokens skips the VLM's hidden states).
  FutureOutput FromReduced(const torch::Tensor& c_t, const torch::Tensor& proprio,
                           const torch::Tensor& actions, const torch::Tensor& action_mask,
                           const torch::Tensor& delta);
  // What the expert gets for predicted (or current) tokens mu [B, T', D] at delta [B]:
  // mu + delta_embed(delta) under cfg.delta_tokens (delta clamped to [0, max_prefix_len]),
  // else mu itself.
  torch::Tensor ExpertTokens(const torch::Tensor& mu, const torch::Tensor& delta);
  // The regression target for training: reducer(H_{t+delta}) under no-grad.
  torch::Tensor Target(const torch::Tensor& future_hidden);
  void InitParameters(std::uint64_t seed, double std, bool faithful);

  TokenReducer token_reducer{nullptr};
  ActionPrefixEncoder action_encoder{nullptr};
  Ffn proprio_encoder{nullptr};
  Ffn time_encoder{nullptr};
  FutureHead future_head{nullptr};
  torch::nn::Embedding delta_embed{nullptr};  // cfg.delta_tokens only
  CorrectionConfig cfg;
};
TORCH_MODULE(FutureCorrection);

// kappa = -mean(log sigma^2) over tokens and dims: [B].
torch::Tensor Confidence(const torch::Tensor& logvar);

// Jetson-PI's L_cond: mean of 0.5 [(target - mu)^2 exp(-logvar) + logvar].
torch::Tensor GaussianNll(const torch::Tensor& mu, const torch::Tensor& logvar,
                          const torch::Tensor& target);

// The paper's loss: L_pred = ||mu - target||_2 per sample (over all tokens and dims), and
// L_total = mean(L_pred) + lambda * mean(|c_hat + L_pred|) with c_hat = kappa. The confidence term
// sees L_pred through stop-gradient (detach_pred, default) so it trains the confidence to predict
// the error rather than the predictor to match the confidence. Returns (L_total, mean L_pred).
std::pair<torch::Tensor, torch::Tensor> PaperConfidenceLoss(const torch::Tensor& mu,
                                                            const torch::Tensor& logvar,
                                                            const torch::Tensor& target,
                                                            double lambda, bool detach_pred = true);

}  // namespace foresight::correction

#endif  // FORESIGHT_POLICY_CORRECTION_CORRECTION_H_
