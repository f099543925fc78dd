// Pi05Policy: foresight::Policy on top of the libtorch pi0.5 model and correction module.
//
// Camera slots: slot 0 = agentview, slot 1 = wrist, further slots (the full config's third
// camera) are zero images with mask false, as openpi's LIBERO inputs. An empty ImageU8 also masks
// its slot. Inference runs under torch::InferenceMode (thread-local, set inside each call);
// RTC-guided denoising runs in grad mode for its per-step VJP.
#ifndef FORESIGHT_POLICY_PI05_PI05_POLICY_H_
#define FORESIGHT_POLICY_PI05_PI05_POLICY_H_

#include <memory>
#include <string>

#include "policy/correction/correction.h"
#include "policy/pi05/input_processing.h"
#include "policy/pi05/pi05_model.h"
#include "policy/policy.h"

namespace foresight::pi05 {

class Pi05PrefixState : public PrefixState {
 public:
  PrefixCache cache;
};

class Pi05FutureTokens : public FutureTokens {
 public:
  torch::Tensor mu;  // [1, T', W_expert]
};

class Pi05Policy : public Policy {
 public:
  // correction may be null (no future correction). Models are put in eval mode.
  Pi05Policy(Pi05Model model, correction::FutureCorrection correction, InputProcessing processing);

  PolicyCapabilities capabilities() const override;
  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override;
  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override;
  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                 const ActionChunk& committed) override;

  // Model-space inputs for one observation (exposed for tools and tests).
  PrefixInputs MakePrefixInputs(const Observation& obs, const std::string& prompt) const;

  Pi05Model& model() { return model_; }

 private:
  Pi05Model model_;
  correction::FutureCorrection correction_;
  InputProcessing processing_;
};

// Builds a policy from a model config with deterministically initialised (untrained) weights and
// the simple built-in input processing.
std::unique_ptr<Pi05Policy> MakeRandomPi05Policy(const Pi05Config& cfg, std::uint64_t seed);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_PI05_POLICY_H_
