// foresight: Jetson-PI's foresight-aligned asynchronous correction (FAAC, no scheduling).
//
// Timing (H = 10, Delta = 3, exec_horizon s = H; notation as in sync.h):
//
//   step      0  1  2  3  4  5  6  7  8  9 10 11 12 13 14 15 16 17 18 19
//   robot     .  .  . A0 A1 A2 A3 A4 A5 A6 A7 A8 A9 B0 B1 B2 B3 B4 B5 B6
//   request   F                             F
//   lands             ^A                            ^B
//
// The request at step t: EncodePrefix(o_t) (the VLM), PredictFuture(prefix, q_t, committed
// band a_t .. a_{t+Delta-1}) (the correction module: the compressed VLM state at t + Delta and
// its confidence kappa), Denoise(prefix, future tokens): a chunk that starts at t + Delta, so
// nothing is dropped. Latency Delta covers all three. Trigger as vlash: when Delta + (H - s)
// usable actions remain. Each step's confidence is the kappa of the chunk in use.
//
// future_state: true (default false) also gives the expert VLASH's state estimate at t + Delta
// (EstimateFutureProprio of q_t and the committed band), for a correction chain trained on a
// state-conditioned expert (train config correction.future_state); the policy must accept a
// state input.
#ifndef FORESIGHT_POLICY_SCHEDULERS_FORESIGHT_FORESIGHT_H_
#define FORESIGHT_POLICY_SCHEDULERS_FORESIGHT_FORESIGHT_H_

#include <memory>

#include "core/yaml_fields.h"
#include "policy/schedulers/chunk_scheduler.h"
#include "policy/schedulers/vlash/future_state.h"

namespace foresight {

class ForesightScheduler final : public ChunkScheduler {
 public:
  struct Config {
    int exec_horizon = 0;    // s: actions executed per chunk; 0 = H
    int denoise_steps = 10;  // flow-matching Euler steps per Denoise
    bool future_state = false;  // also pass the estimated state at the chunk's start
    FutureStateConfig future;   // action scaling of that estimate (as vlash's)
  };
  static Config ParseConfig(const YamlFields& fields);
  static std::unique_ptr<Scheduler> Create(const Config& config, Policy& policy);
  std::string name() const override { return "foresight"; }

 private:
  template <class S>
  friend std::unique_ptr<Scheduler> NewScheduler(const typename S::Config&, Policy&);
  ForesightScheduler(const Config& config, Policy& policy);
  void OnReset() override;
  int TriggerRemaining(const RequestPlan& plan) const override {
    return plan.latency_steps + chunk_len() - exec_horizon_;
  }
  PlacedChunk Compute(std::int64_t step, const RequestPlan& plan, const ActionChunk& committed,
                      ObservationSource& obs) override;
  Config config_;
  int exec_horizon_ = 0;
};

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_FORESIGHT_FORESIGHT_H_
