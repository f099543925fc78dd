// vlash: future-state-aware asynchronous inference (Tang et al. 2025): the state-conditioned
// policy is given the robot state at which its chunk will start executing.
//
// Timing (H = 10, Delta = 3, exec_horizon s = H; notation as in sync.h):
//
//   step      0  1  2  3  4  5  6  7  8  9 10 11 12 13 14 15 16 17 18 19
//   robot     .  .  . A0 A1 A2 A3 A4 A5 A6 A7 A8 A9 B0 B1 B2 B3 B4 B5 B6
//   request   F                             F
//   lands             ^A                            ^B
//
// The request at step t encodes o_t, estimates the state at t + Delta from q_t and the
// committed band (EstimateFutureProprio) and asks for a chunk that starts at t + Delta: no
// action is dropped. The next request is issued when Delta + (H - s) usable actions remain,
// i.e. when Delta remain with the default s = H, so every chunk is executed in full.
#ifndef FORESIGHT_POLICY_SCHEDULERS_VLASH_VLASH_H_
#define FORESIGHT_POLICY_SCHEDULERS_VLASH_VLASH_H_

#include <memory>

#include "core/yaml_fields.h"
#include "policy/schedulers/chunk_scheduler.h"
#include "policy/schedulers/vlash/future_state.h"

namespace foresight {

// Execution horizon s of future-aligned schedulers (vlash, foresight, foresight_sched):
// 0 means H. Throws unless latency <= H and 1 <= s <= H.
int FutureAlignedExecHorizon(int configured, int chunk_len, int latency_steps,
                             const std::string& scheduler);

// pos_scale_m and rot_scale_rad (FutureStateConfig) from a scheduler's fields; both finite.
FutureStateConfig ParseFutureStateScales(const YamlFields& fields);

class VlashScheduler final : public ChunkScheduler {
 public:
  struct Config {
    int exec_horizon = 0;      // s: actions executed per chunk; 0 = H
    FutureStateConfig future;  // action scaling of the state estimate
    int denoise_steps = 10;    // flow-matching Euler steps per Denoise
  };
  static Config ParseConfig(const YamlFields& fields);
  static std::unique_ptr<Scheduler> Create(const Config& config, Policy& policy);
  std::string name() const override { return "vlash"; }

 private:
  template <class S>
  friend std::unique_ptr<Scheduler> NewScheduler(const typename S::Config&, Policy&);
  VlashScheduler(const Config& config, Policy& policy);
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

#endif  // FORESIGHT_POLICY_SCHEDULERS_VLASH_VLASH_H_
