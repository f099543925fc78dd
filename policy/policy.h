// The Policy interface: what schedulers may ask of a VLA policy.
//
// Schedulers never see torch or MuJoCo types. A policy is split the way asynchronous inference
// needs it: an expensive prefix encoding (vision encoder + VLM, "the VLM call") done once per
// observation, and a cheaper action-expert denoising loop ("the expert call") that can run many
// times against the same prefix, optionally conditioned on
//   - future tokens from the correction module (foresight: the predicted compressed VLM state
//     at t + delta, prepended to the action tokens),
//   - a state input (VLASH: the future robot state q_t + sum of committed actions),
//   - inpainting guidance (RTC: pull the new chunk toward the committed actions).
// All actions are in environment units (7-D, see core/types.h), already unnormalised.
//
// Thread-safety: a Policy instance is used by one thread at a time.
#ifndef FORESIGHT_POLICY_POLICY_H_
#define FORESIGHT_POLICY_POLICY_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"

namespace foresight {

// What a policy can do; schedulers check it before they run.
struct PolicyCapabilities {
  int chunk_len = 10;               // H: actions per predicted chunk
  bool state_conditioning = false;  // accepts DenoiseRequest::state (VLASH-trained model)
  bool future_correction = false;   // implements PredictFuture (has a correction module)
  bool guided_inpainting = false;   // accepts DenoiseRequest::guidance (RTC)
  // Longest committed-action history PredictFuture accepts (the correction module was trained
  // for Delta in 1..max); 0 = unlimited.
  int max_future_steps = 0;
};

// Opaque result of EncodePrefix: per-layer keys/values and final-layer hidden states of the VLM
// for one observation and prompt. Owned by the caller; valid for the policy that made it.
class PrefixState {
 public:
  virtual ~PrefixState() = default;
};

// Opaque compressed future state predicted by the correction module (the 4 condition tokens).
class FutureTokens {
 public:
  virtual ~FutureTokens() = default;
};

struct FuturePrediction {
  std::unique_ptr<FutureTokens> tokens;
  double confidence = 0.0;  // kappa = -mean(log sigma^2); higher means more certain
};

// RTC guidance: target[i] is the action the new chunk's index i should match with soft weight
// weights[i] in [0, 1] (1 for frozen actions, decaying to 0); max_weight is RTC's beta.
struct InpaintGuidance {
  ActionChunk target;
  std::vector<double> weights;
  double max_weight = 5.0;
};

struct DenoiseRequest {
  std::uint64_t noise_seed = 0;               // same seed, same prefix, same request: same actions
  int num_steps = 10;                         // Euler steps from t = 1 (noise) to t = 0
  const FutureTokens* future = nullptr;       // foresight; needs capabilities().future_correction
  const Proprio* state = nullptr;             // VLASH; needs capabilities().state_conditioning
  const InpaintGuidance* guidance = nullptr;  // RTC; needs capabilities().guided_inpainting
};

class Policy {
 public:
  virtual ~Policy() = default;

  virtual PolicyCapabilities capabilities() const = 0;

  // The VLM call: encodes the observation's images and the prompt.
  virtual std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                                    const std::string& prompt) = 0;

  // The expert call: denoises one action chunk of capabilities().chunk_len actions.
  virtual ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) = 0;

  // The correction module: predicts the compressed VLM state committed.size() control steps
  // after the prefix's observation, from the proprio at that observation and the actions
  // committed in between. Throws foresight::Error if !capabilities().future_correction.
  virtual FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                         const ActionChunk& committed) = 0;

  // Batched calls, for parallel environments (bench/runner/policy_batcher.h): element i of a
  // result is what the single call on element i returns (to rounding: a batched forward may
  // sum in another order). The defaults loop over the single calls; a policy overrides them
  // when one batched forward costs less than n single ones.
  virtual std::vector<std::unique_ptr<PrefixState>> EncodePrefixBatch(
      const std::vector<const Observation*>& obs, const std::vector<std::string>& prompts) {
    std::vector<std::unique_ptr<PrefixState>> out;
    for (size_t i = 0; i < obs.size(); ++i) out.push_back(EncodePrefix(*obs[i], prompts[i]));
    return out;
  }
  virtual std::vector<ActionChunk> DenoiseBatch(const std::vector<const PrefixState*>& prefixes,
                                                const std::vector<DenoiseRequest>& requests) {
    std::vector<ActionChunk> out;
    for (size_t i = 0; i < prefixes.size(); ++i) out.push_back(Denoise(*prefixes[i], requests[i]));
    return out;
  }
  virtual std::vector<FuturePrediction> PredictFutureBatch(
      const std::vector<const PrefixState*>& prefixes, const std::vector<Proprio>& proprios,
      const std::vector<ActionChunk>& committed) {
    std::vector<FuturePrediction> out;
    for (size_t i = 0; i < prefixes.size(); ++i) {
      out.push_back(PredictFuture(*prefixes[i], proprios[i], committed[i]));
    }
    return out;
  }
};

}  // namespace foresight

#endif  // FORESIGHT_POLICY_POLICY_H_
