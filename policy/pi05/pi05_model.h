// The pi0.5 model in libtorch: SigLIP + PaliGemma VLM (prefix) and the adaRMS action expert
// (suffix), split for asynchronous inference (EncodePrefix once, Denoise many times).
//
// named_parameters() matches openpi's PyTorch checkpoint exactly (reference section 4.2):
//   paligemma_with_expert.paligemma.model.vision_tower.vision_model.*
//   paligemma_with_expert.paligemma.model.multi_modal_projector.linear.*
//   paligemma_with_expert.paligemma.model.language_model.{embed_tokens,layers.N.*,norm}.*
//   paligemma_with_expert.gemma_expert.model.{layers.N.*,norm}.*  (adaRMS: *.dense.{weight,bias})
//   action_in_proj.*, action_out_proj.*, time_mlp_in.*, time_mlp_out.*
// plus, only with state_conditioning (VLASH; not in openpi): state_mlp_in.*, state_mlp_out.*.
// paligemma.lm_head is tied to embed_tokens and unused by pi0.5, so it is not registered; a
// loader maps lm_head.weight to embed_tokens when only the former is present. gemma_expert has
// no embedding and no lm_head.
#ifndef FORESIGHT_POLICY_PI05_PI05_MODEL_H_
#define FORESIGHT_POLICY_PI05_PI05_MODEL_H_

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "policy/pi05/config.h"
#include "policy/pi05/flow_matching.h"
#include "policy/pi05/gemma.h"
#include "policy/pi05/joint_forward.h"
#include "policy/pi05/siglip.h"

namespace foresight::pi05 {

class PaliGemmaModelImpl : public torch::nn::Module {
 public:
  explicit PaliGemmaModelImpl(const Pi05Config& cfg);
  SiglipVisionTower vision_tower{nullptr};
  MultiModalProjector multi_modal_projector{nullptr};
  GemmaModel language_model{nullptr};
};
TORCH_MODULE(PaliGemmaModel);

class PaliGemmaImpl : public torch::nn::Module {
 public:
  explicit PaliGemmaImpl(const Pi05Config& cfg);
  PaliGemmaModel model{nullptr};
};
TORCH_MODULE(PaliGemma);

class GemmaExpertImpl : public torch::nn::Module {
 public:
  explicit GemmaExpertImpl(const Pi05Config& cfg);
  GemmaModel model{nullptr};
};
TORCH_MODULE(GemmaExpert);

class PaliGemmaWithExpertImpl : public torch::nn::Module {
 public:
  explicit PaliGemmaWithExpertImpl(const Pi05Config& cfg);
  PaliGemma paligemma{nullptr};
  GemmaExpert gemma_expert{nullptr};
};
TORCH_MODULE(PaliGemmaWithExpert);

// Model-space prefix inputs (already preprocessed).
struct PrefixInputs {
  torch::Tensor images;       // [B, N_cam, 3, S, S] float in [-1, 1]
  torch::Tensor image_masks;  // [B, N_cam] bool: false = camera absent (tokens masked)
  torch::Tensor tokens;       // [B, L] int64 token ids
  torch::Tensor token_mask;   // [B, L] bool: false = padding
};

// Result of EncodePrefix: everything the expert and the correction module need.
struct PrefixCache {
  std::vector<LayerKv> kv;  // per VLM layer, [B, Hkv, Tp, D] (RoPE applied)
  torch::Tensor hidden;     // [B, Tp, W_vlm] last layer after the final norm (all positions)
  torch::Tensor valid;      // [B, Tp] bool
  torch::Tensor num_valid;  // [B] int64: sum(valid); suffix positions start here
};

// Optional suffix conditioning.
struct SuffixConditioning {
  torch::Tensor future;  // [B, F, W_expert] correction-module tokens prepended to the suffix
  torch::Tensor state;   // [B, proprio_dim] normalised state (needs cfg.state_conditioning)
};

// How parameters are initialised.
struct InitOptions {
  std::uint64_t seed = 0;
  // true: openpi's init (norm weights 0, LayerNorm 1/0, biases 0, adaRMS dense 0, Linear
  // N(0, init_std^2)). false: every parameter random (tests: exercises every path, e.g. the time
  // conditioning, which zero adaRMS layers would switch off).
  bool faithful = true;
};

class Pi05ModelImpl : public torch::nn::Module {
 public:
  explicit Pi05ModelImpl(const Pi05Config& cfg);

  // Deterministic in opts.seed: each parameter's values depend only on the seed and its name.
  void InitParameters(const InitOptions& opts);

  // [B, Tp, W] prefix embeddings (images then text) and their validity.
  std::pair<torch::Tensor, torch::Tensor> EmbedPrefix(const PrefixInputs& in);

  // The VLM call. Prefix attention is bidirectional over valid tokens.
  PrefixCache EncodePrefix(const PrefixInputs& in);

  // The adaRMS condition [B, W_expert] for flow time t [B] (and the optional state).
  torch::Tensor Condition(const torch::Tensor& t, const torch::Tensor& state);

  // Expert velocity v(x_t, t) [B, H, A] against a cached prefix; t is one value for the batch.
  torch::Tensor Velocity(const PrefixCache& prefix, const torch::Tensor& x_t, const torch::Tensor& t,
                         const SuffixConditioning& cond);

  // The same velocity from one joint forward over prefix + suffix (training path); t: [B].
  torch::Tensor JointVelocity(const PrefixInputs& in, const torch::Tensor& x_t,
                              const torch::Tensor& t, const SuffixConditioning& cond);

  // The expert call: integrates noise [B, H, A] from t = 1 to 0. Guidance needs grad mode (call
  // it outside InferenceMode).
  torch::Tensor SampleActions(const PrefixCache& prefix, const torch::Tensor& noise, int steps,
                              const SuffixConditioning& cond, const RtcGuidance* guidance);

  // Flow-matching loss: mean over batch, chunk and all action dims of (v - (noise - actions))^2,
  // at x_t = t noise + (1 - t) actions. actions, noise: [B, H, A]; t: [B]. step_mask [B, H]
  // (optional) restricts the mean to valid chunk steps.
  torch::Tensor FlowMatchingLoss(const PrefixInputs& in, const torch::Tensor& actions,
                                 const torch::Tensor& noise, const torch::Tensor& t,
                                 const SuffixConditioning& cond,
                                 const torch::Tensor& step_mask = torch::Tensor());
  // The same loss against an already encoded prefix (a frozen VLM: training the expert on
  // cached prefixes). Equal to the joint forward's under FutureMaskMode::kConsistent, where the
  // prefix never attends to the suffix.
  torch::Tensor FlowMatchingLoss(const PrefixCache& prefix, const torch::Tensor& actions,
                                 const torch::Tensor& noise, const torch::Tensor& t,
                                 const SuffixConditioning& cond,
                                 const torch::Tensor& step_mask = torch::Tensor());

  const Pi05Config& config() const { return cfg_; }
  GemmaModelImpl& vlm() { return *paligemma_with_expert->paligemma->model->language_model; }
  GemmaModelImpl& expert() { return *paligemma_with_expert->gemma_expert->model; }

  PaliGemmaWithExpert paligemma_with_expert{nullptr};
  torch::nn::Linear action_in_proj{nullptr}, action_out_proj{nullptr};
  torch::nn::Linear time_mlp_in{nullptr}, time_mlp_out{nullptr};
  torch::nn::Linear state_mlp_in{nullptr}, state_mlp_out{nullptr};

 private:
  struct Suffix {
    torch::Tensor embeds;  // [B, Ts, W_e]
    torch::Tensor ar;      // [B, Ts] int64 ar flags
    torch::Tensor cond;    // [B, W_e]
    int64_t num_future = 0;
  };
  Suffix EmbedSuffix(const torch::Tensor& x_t, const torch::Tensor& t,
                     const SuffixConditioning& cond, bool joint);
  torch::Tensor ActionsFromHidden(const torch::Tensor& suffix_hidden);

  Pi05Config cfg_;
};
TORCH_MODULE(Pi05Model);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_PI05_MODEL_H_
