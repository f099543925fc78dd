// DelayedPolicy: wraps a Policy and sleeps (wall clock) in each call to emulate a slower device.
//
// Used by the real-time executor to give a fast policy (the scripted fake, or pi0.5 on a big
// GPU) the per-call latencies of a device profile, so Delta comes from real elapsed time. The
// wrapped results are returned unchanged: only timing differs.
#ifndef FORESIGHT_BENCH_RUNNER_DELAYED_POLICY_H_
#define FORESIGHT_BENCH_RUNNER_DELAYED_POLICY_H_

#include <memory>
#include <string>

#include "policy/policy.h"
#include "policy/schedulers/latency.h"

namespace foresight {

class DelayedPolicy final : public Policy {
 public:
  // Each EncodePrefix sleeps so it lasts at least delays.vlm_ms, Denoise expert_ms,
  // PredictFuture correction_ms (the inner call's own time counts toward it).
  DelayedPolicy(std::unique_ptr<Policy> inner, LatencyProfile delays);

  PolicyCapabilities capabilities() const override { return inner_->capabilities(); }
  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override;
  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override;
  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                 const ActionChunk& committed) override;

  const LatencyProfile& delays() const { return delays_; }

 private:
  std::unique_ptr<Policy> inner_;
  LatencyProfile delays_;
};

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_DELAYED_POLICY_H_
