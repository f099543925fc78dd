// ScriptedPolicy: a deterministic, torch-free Policy for scheduler tests and harness smoke runs.
//
// Its chunk is a closed-form function of (observation tag, proprio, noise seed), so a test can
// recompute exactly which observation and state a chunk came from:
//   tag      = Observation::joint_pos[0] of the encoded observation (test worlds write the step
//              number there; real observations give some joint angle, which is fine for smoke
//              runs), plus the horizon for future tokens;
//   proprio  = DenoiseRequest::state if given, else the future tokens' predicted proprio, else
//              the encoded observation's proprio.
// Every capability is supported:
//   - state conditioning: the state replaces the proprio above;
//   - future correction: PredictFuture(prefix, q, committed) returns tokens whose tag is
//     prefix tag + committed.size() and whose proprio is q advanced by pos += 0.05 * clip(a[0:3])
//     per action; confidence = config.confidence(call_index, committed.size());
//   - guided inpainting: out[i] = (1 - w_i) * raw[i] + w_i * target[i], w_i = clamp(weights[i],
//     0, 1) (an exact blend, so tests can check mask alignment; max_weight is ignored).
// With an empty committed band the future tokens equal the prefix (same tag and proprio), so
// foresight at zero latency reproduces plain inference bit for bit.
#ifndef FORESIGHT_POLICY_FAKE_SCRIPTED_POLICY_H_
#define FORESIGHT_POLICY_FAKE_SCRIPTED_POLICY_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "policy/policy.h"

namespace foresight {

struct ScriptedPolicyConfig {
  PolicyCapabilities capabilities{10, true, true, true};
  double noise_scale = 0.01;  // amplitude of the seed-dependent part of each action
  // kappa of the call_index-th PredictFuture call predicting horizon_steps ahead; default
  // -0.1 * horizon_steps (confidence falls with the horizon).
  std::function<double(int call_index, int horizon_steps)> confidence;
};

// One Denoise call as the policy saw it.
struct ScriptedDenoiseCall {
  double tag = 0.0;
  Proprio proprio{};
  std::uint64_t noise_seed = 0;
  bool used_state = false;
  bool used_future = false;
  bool used_guidance = false;
  std::vector<double> guidance_weights;
};

class ScriptedPolicy final : public Policy {
 public:
  explicit ScriptedPolicy(ScriptedPolicyConfig config = {});

  PolicyCapabilities capabilities() const override { return config_.capabilities; }
  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override;
  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override;
  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                 const ActionChunk& committed) override;

  // The unguided chunk for (tag, proprio, seed); what Denoise returns without guidance.
  static ActionChunk ChunkFor(double tag, const Proprio& proprio, std::uint64_t noise_seed,
                              int chunk_len, double noise_scale);

  const std::vector<ScriptedDenoiseCall>& denoise_calls() const { return denoise_calls_; }
  int encode_calls() const { return encode_calls_; }
  int predict_calls() const { return predict_calls_; }
  const ScriptedPolicyConfig& config() const { return config_; }

 private:
  ScriptedPolicyConfig config_;
  std::vector<ScriptedDenoiseCall> denoise_calls_;
  int encode_calls_ = 0;
  int predict_calls_ = 0;
};

}  // namespace foresight

#endif  // FORESIGHT_POLICY_FAKE_SCRIPTED_POLICY_H_
