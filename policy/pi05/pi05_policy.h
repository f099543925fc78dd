// Pi05Policy: foresight::Policy on top of the libtorch pi0.5 model and correction module.
//
// Camera slots: slot 0 = agentview, slot 1 = wrist, further slots (the full config's third
// camera) are zero images with mask false, as openpi's LIBERO inputs. An empty ImageU8 also masks
// its slot. Inference runs under torch::InferenceMode (thread-local, set inside each call);
// RTC-guided denoising runs in grad mode for its per-step VJP.
//
// Device and dtype (DeviceOptions): parameters are moved with Module::to(device, dtype); every
// input tensor is built on the CPU (noise from core/rng.h, so CPU and CUDA see the same noise)
// and copied to the device; RMSNorm, softmax and the action projection compute in fp32 under
// bf16; actions come back to the CPU as double.
#ifndef FORESIGHT_POLICY_PI05_PI05_POLICY_H_
#define FORESIGHT_POLICY_PI05_PI05_POLICY_H_

#include <memory>
#include <string>
#include <vector>

#include "policy/correction/correction.h"
#include "policy/engine/engine.h"
#include "policy/pi05/input_processing.h"
#include "policy/pi05/pi05_model.h"
#include "policy/policy.h"

namespace foresight::pi05 {

// Where and in which floating-point type the policy runs.
struct DeviceOptions {
  DeviceOptions() = default;
  // Not an aggregate, so {device, dtype} leaves the engine at its default without a
  // missing-initializer warning.
  DeviceOptions(torch::Device d, torch::ScalarType t, engine::EngineOptions e = {})
      : device(d), dtype(t), engine(e) {}
  torch::Device device = torch::kCPU;       // cpu or cuda[:N]
  torch::ScalarType dtype = torch::kFloat;  // kFloat or kBFloat16 (kDouble for tests)
  // kOptimized: EncodePrefix and unguided, unconditioned Denoise run through an optimized
  // engine (policy/engine); RTC guidance, future tokens and state conditioning keep the model's
  // own path. kNaive (default): the model's own path throughout, as before.
  engine::EngineOptions engine;
};

// Parses "cpu" | "cuda" | "cuda:N" and "float32"/"fp32" | "bfloat16"/"bf16"; throws
// foresight::Error naming the field and the bad value, or when CUDA is asked for but
// unavailable. `where` names the device field; `dtype_where` the dtype field (default: `where`,
// for callers such as a command line that have one context for both).
DeviceOptions ParseDeviceOptions(const std::string& device, const std::string& dtype,
                                 const std::string& where, const std::string& dtype_where = "");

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
  // correction may be null (no future correction). Models are put in eval mode and moved to
  // dev.device / dev.dtype (load weights before constructing the policy).
  Pi05Policy(Pi05Model model, correction::FutureCorrection correction, InputProcessing processing,
             const DeviceOptions& dev = {});

  PolicyCapabilities capabilities() const override;
  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override;
  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override;
  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                 const ActionChunk& committed) override;
  // One forward for n requests (rows stacked on the batch dimension). Denoise requests are
  // grouped by what they carry (steps, future tokens, state, guidance), one forward per group.
  // With the optimized engine (static batch-1 buffers) unconditioned calls loop instead.
  std::vector<std::unique_ptr<PrefixState>> EncodePrefixBatch(
      const std::vector<const Observation*>& obs, const std::vector<std::string>& prompts) override;
  std::vector<ActionChunk> DenoiseBatch(const std::vector<const PrefixState*>& prefixes,
                                        const std::vector<DenoiseRequest>& requests) override;
  std::vector<FuturePrediction> PredictFutureBatch(
      const std::vector<const PrefixState*>& prefixes, const std::vector<Proprio>& proprios,
      const std::vector<ActionChunk>& committed) override;

  // Model-space inputs for one observation (exposed for tools and tests).
  PrefixInputs MakePrefixInputs(const Observation& obs, const std::string& prompt) const;

  Pi05Model& model() { return model_; }
  const DeviceOptions& device_options() const { return dev_; }

  // What PredictFuture hands the expert: the correction module's prediction of
  // reducer(H_{t+Delta}) (kPredicted, default), or reducer(H_t) of the observation itself
  // (kCurrent): the "no change" predictor, i.e. foresight without future correction, the
  // ablation that separates what the module buys from what the reducer-conditioned expert
  // does. The confidence comes from the module either way.
  enum class FutureSource { kPredicted, kCurrent };
  void set_future_source(FutureSource s) { future_source_ = s; }

 private:
  Pi05Model model_;
  correction::FutureCorrection correction_;
  InputProcessing processing_;
  // Rows of one Denoise group: requests with the same steps and conditioning kinds.
  std::vector<ActionChunk> DenoiseGroup(const std::vector<const PrefixState*>& prefixes,
                                        const std::vector<const DenoiseRequest*>& requests);

  FutureSource future_source_ = FutureSource::kPredicted;
  DeviceOptions dev_;
  std::unique_ptr<engine::Pi05Engine> engine_;  // only with dev_.engine.path == kOptimized
};

// Builds a policy from a model config with deterministically initialised (untrained) weights and
// the simple built-in input processing. Weights are initialised on the CPU in fp32 (identical for
// every device and dtype), then moved.
std::unique_ptr<Pi05Policy> MakeRandomPi05Policy(const Pi05Config& cfg, std::uint64_t seed,
                                                 const DeviceOptions& dev = {});

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_PI05_POLICY_H_
