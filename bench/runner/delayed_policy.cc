#include "bench/runner/delayed_policy.h"

#include <chrono>
#include <thread>

#include "core/error.h"

namespace foresight {
namespace {

// Sleeps until `ms` have passed since `start`.
void PadTo(std::chrono::steady_clock::time_point start, double ms) {
  if (ms <= 0) return;
  std::this_thread::sleep_until(start + std::chrono::duration<double, std::milli>(ms));
}

}  // namespace

DelayedPolicy::DelayedPolicy(std::unique_ptr<Policy> inner, LatencyProfile delays)
    : inner_(std::move(inner)), delays_(delays) {
  FS_CHECK(inner_ != nullptr, "DelayedPolicy: no policy to wrap");
  FS_CHECK(delays_.vlm_ms >= 0 && delays_.expert_ms >= 0 && delays_.correction_ms >= 0,
           "DelayedPolicy: emulated latencies must be >= 0 ms");
}

std::unique_ptr<PrefixState> DelayedPolicy::EncodePrefix(const Observation& obs,
                                                         const std::string& prompt) {
  const auto start = std::chrono::steady_clock::now();
  auto out = inner_->EncodePrefix(obs, prompt);
  PadTo(start, delays_.vlm_ms);
  return out;
}

ActionChunk DelayedPolicy::Denoise(const PrefixState& prefix, const DenoiseRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  ActionChunk out = inner_->Denoise(prefix, request);
  PadTo(start, delays_.expert_ms);
  return out;
}

FuturePrediction DelayedPolicy::PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                              const ActionChunk& committed) {
  const auto start = std::chrono::steady_clock::now();
  FuturePrediction out = inner_->PredictFuture(prefix, proprio, committed);
  PadTo(start, delays_.correction_ms);
  return out;
}

}  // namespace foresight
