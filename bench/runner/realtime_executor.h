// The real-time executor: the same schedulers, but Delta comes from wall-clock latency.
//
// Two threads per episode:
//   * the control thread (the caller) ticks at control_hz in wall-clock time. Before each tick
//     it snapshots the simulator state, then executes the next action the scheduler has
//     released; when there is none yet (the policy is slower than planned) it sends a hold
//     action: a stall tick, invisible to the scheduler, counted in RealtimeStats.
//   * the inference thread owns the scheduler and the policy and calls Scheduler::Step for
//     virtual steps 0, 1, 2, ... as fast as it can. Scheduler::set_commit_hook hands the
//     committed band to the control thread BEFORE the policy runs, so the robot keeps moving
//     while the policy computes, exactly as on the virtual clock. When a scheduler asks for
//     the observation of virtual step k, the inference thread waits until the robot has
//     executed the actions of steps < k, and renders from the control thread's snapshot of k
//     in its own Env copy (its own GL context).
// The scheduler plans with Delta / Delta_ae given in the spec, or, with calibrate = true,
// measured before the episode by a short virtual-clock dry run of the same scheduler from the
// reset state, timing its requests as the real loop does (ceil of the slowest in control
// periods, as LatencyFromProfile). Every request's real duration is
// recorded; its ceiling in periods is the effective Delta. When no request overruns its plan,
// the executed actions, observations and the record equal the virtual-clock runner's with the
// same Delta (tested).
#ifndef FORESIGHT_BENCH_RUNNER_REALTIME_EXECUTOR_H_
#define FORESIGHT_BENCH_RUNNER_REALTIME_EXECUTOR_H_

#include <nlohmann/json.hpp>
#include <vector>

#include "bench/records/episode_record.h"
#include "bench/runner/episode_runner.h"

namespace foresight {

struct RealtimeOptions {
  double control_hz = 20.0;   // wall-clock tick rate (may differ from the env's nominal 20 Hz)
  bool calibrate = true;      // measure Delta / Delta_ae before the episode (else use the spec's)
  int calibration_calls = 3;  // requests timed in the dry run after one warm-up (max is used)
  // Calibrated ms are multiplied by this before the ceiling. 1.25: on the 2-core dev VM,
  // requests inside the real loop (control thread beside, render copy of the scene) ran
  // 10-20% slower than the same scheduler's requests in the dry run (median 58-72 ms against
  // <= 50 ms), so margin 1.0 planned Delta 1 where they took 2 periods.
  double calibration_margin = 1.25;
};

struct RealtimeStats {
  int planned_latency_steps = 0;         // Delta the scheduler planned with
  int planned_expert_latency_steps = 0;  // Delta_ae
  // The step-0 request, which the robot waits for before it starts (the render copy's first
  // GL use, a new thread): kept out of the lists and the effective-Delta figures below.
  double startup_request_ms = 0.0;
  std::vector<double> full_request_ms;    // wall time of each later full request (obs -> chunk)
  std::vector<double> expert_request_ms;  // of each expert-only request
  double mean_effective_delta = 0.0;      // mean ceil(full_request_ms * hz / 1000)
  int max_effective_delta = 0;
  double mean_effective_delta_ae = 0.0;
  int max_effective_delta_ae = 0;
  int stall_ticks = 0;  // ticks with no released action (policy slower than planned)
  int late_ticks = 0;   // ticks that started more than half a period late
  int ticks = 0;        // control ticks executed (virtual steps + stall ticks)
  double wall_s = 0.0;  // episode wall time
};

struct RealtimeResult {
  EpisodeRecord record;  // as the virtual-clock runner's; latency fields = planned values
  RealtimeStats stats;
};

nlohmann::json ToJson(const RealtimeStats& s);

// Runs one episode in real time on `runner`'s cached scene and policy. The spec's latency is
// ignored when options.calibrate. Throws foresight::Error for bad specs or policy errors.
RealtimeResult RunRealtimeEpisode(EpisodeRunner& runner, const EpisodeSpec& spec,
                                  const RealtimeOptions& options = {});

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_REALTIME_EXECUTOR_H_
