// foresight_sched: foresight + confidence-based scheduling (Jetson-PI, Algorithm 1).
//
// Timing (H = 10, Delta = 6, Delta_ae = 2, theta = -0.5, continuous; F = full request with the
// VLM, E = expert-only request; kappa of A..E = -0.2, -0.9, -0.1, -0.3, -0.2, but the first
// decision uses the initial 0.0; notation as in sync.h):
//
//   step      0  1  2  3  4  5  6  7  8  9 10 11 12 13 14 15 16 17 18 19
//   robot     .  .  .  .  .  . A0 A1 B0 B1 B2 B3 B4 B5 C0 C1 D0 D1 E0 E1
//   request   F                 E     F                 E     E     E
//   lands                      ^A    ^B                ^C    ^D    ^E
//
// After a chunk lands (and at the start, with c = initial_confidence = 0.0, as the paper's
// "large" initial confidence), the next request is decided from the confidence c of the latest
// prediction:
//   c > theta  -> expert-only (latency Delta_ae): PredictFuture(last prefix, q at the prefix's
//                 observation, every action executed or committed from that observation up to
//                 t + Delta_ae - 1), then Denoise(last prefix, tokens). No observation is
//                 rendered. The chunk starts at t + Delta_ae.
//   otherwise  -> full (latency Delta): as foresight, from a fresh o_t; it becomes the prefix.
// The API's PredictFuture always predicts from a real prefix, so the paper's chained
// B_h <- h_{t+Delta_ae} is realised as one prediction over the longer action history (the same
// as Jetson-PI's multi-round code, whose prefix grows by Delta_ae per round).
// threshold_mode "absolute" (the paper: c > theta, theta < 0) or "relative" (Jetson-PI's code:
// skip while c >= kappa_0 - kappa_delta, kappa_0 the confidence right after the last VLM call).
// A skip is taken only if it is faster (Delta_ae < Delta; at Delta <= 1 there is nothing to
// save, so with Delta = 0 it equals foresight and sync with replan_steps = H) and, if
// max_expert_rounds > 0, at most that many times in a row.
// exec_horizon 0 = continuous (the paper's loop): the next request is issued as soon as a chunk
// lands, so a chunk executes as many actions as the next request's latency (with latency 0:
// the whole chunk); exec_horizon s > 0 triggers as foresight.
#ifndef FORESIGHT_POLICY_SCHEDULERS_FORESIGHT_SCHED_FORESIGHT_SCHED_H_
#define FORESIGHT_POLICY_SCHEDULERS_FORESIGHT_SCHED_FORESIGHT_SCHED_H_

#include <memory>

#include "core/yaml_fields.h"
#include "policy/schedulers/chunk_scheduler.h"
#include "policy/schedulers/vlash/future_state.h"

namespace foresight {

class ForesightSchedScheduler final : public ChunkScheduler {
 public:
  enum class ThresholdMode { kAbsolute, kRelative };
  struct Config {
    // Absolute threshold on the confidence. The paper trains c ~ -||h_pred - h||_2 (eq. 1), so
    // c <= 0 and theta < 0 bounds the predicted error; -0.5 is a placeholder until the theta
    // ablation picks a value for a trained model.
    double theta = -0.5;
    ThresholdMode mode = ThresholdMode::kAbsolute;
    double kappa_delta = 0.4;         // relative mode margin (Jetson-PI eval scripts: 0.4)
    double initial_confidence = 0.0;  // c before the first decision (Algorithm 1: 0.0)
    bool skip_only_if_faster = true;  // never skip the VLM when Delta_ae >= Delta
    int max_expert_rounds = 0;        // consecutive expert-only requests allowed; 0 = unlimited
    int exec_horizon = 0;             // 0 = continuous; else as foresight
    int denoise_steps = 10;           // flow-matching Euler steps per Denoise
    // Also pass the expert the estimated state at the chunk's start (as foresight's option):
    // q at the prefix's observation advanced by the same actions PredictFuture gets.
    bool future_state = false;
    FutureStateConfig future;  // action scaling of that estimate (as vlash's)
  };
  static Config ParseConfig(const YamlFields& fields);
  static std::unique_ptr<Scheduler> Create(const Config& config, Policy& policy);
  std::string name() const override { return "foresight_sched"; }

  // Whether confidence `c` allows skipping the VLM (exposed for tests).
  static bool Confident(const Config& config, double c, double kappa0);

 private:
  template <class S>
  friend std::unique_ptr<Scheduler> NewScheduler(const typename S::Config&, Policy&);
  ForesightSchedScheduler(const Config& config, Policy& policy);
  void OnReset() override;
  RequestPlan PlanNext() const override;
  int TriggerRemaining(const RequestPlan& plan) const override;
  PlacedChunk Compute(std::int64_t step, const RequestPlan& plan, const ActionChunk& committed,
                      ObservationSource& obs) override;

  Config config_;
  int exec_horizon_ = 0;
  std::unique_ptr<PrefixState> prefix_;  // latest VLM prefix
  std::int64_t prefix_obs_step_ = 0;
  Proprio prefix_proprio_{};
  double confidence_ = 0.0;  // c of the latest prediction
  double kappa0_ = 0.0;      // confidence right after the latest VLM call
  int expert_rounds_ = 0;    // consecutive expert-only requests
};

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_FORESIGHT_SCHED_FORESIGHT_SCHED_H_
