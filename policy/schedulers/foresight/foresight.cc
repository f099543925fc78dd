#include "policy/schedulers/foresight/foresight.h"

#include "policy/schedulers/vlash/vlash.h"

namespace foresight {

ForesightScheduler::Config ForesightScheduler::ParseConfig(const YamlFields& f) {
  f.RejectUnknown(
      {"exec_horizon", "denoise_steps", "future_state", "pos_scale_m", "rot_scale_rad"});
  Config c;
  c.exec_horizon = ParseExecHorizon(f, c.exec_horizon);
  c.denoise_steps = ParseDenoiseSteps(f, c.denoise_steps);
  c.future_state = f.Get<bool>("future_state", c.future_state);
  c.future = ParseFutureStateScales(f);
  return c;
}

std::unique_ptr<Scheduler> ForesightScheduler::Create(const Config& config, Policy& policy) {
  return NewScheduler<ForesightScheduler>(config, policy);
}

ForesightScheduler::ForesightScheduler(const Config& config, Policy& policy)
    : ChunkScheduler(policy), config_(config) {
  FS_CHECK(caps().future_correction, "foresight: the policy has no future correction module");
  FS_CHECK(!config_.future_state || caps().state_conditioning,
           "foresight: future_state is on but the policy does not accept a state input");
}

void ForesightScheduler::OnReset() {
  exec_horizon_ =
      FutureAlignedExecHorizon(config_.exec_horizon, chunk_len(), latency().latency_steps, name());
  FS_CHECK(caps().max_future_steps == 0 || latency().latency_steps <= caps().max_future_steps,
           name(), ": latency_steps ", latency().latency_steps,
           " exceeds the correction module's horizon of ", caps().max_future_steps, " steps");
}

PlacedChunk ForesightScheduler::Compute(std::int64_t step, const RequestPlan& plan,
                                        const ActionChunk& committed, ObservationSource& obs) {
  const Observation& o = obs.Full();
  auto prefix = policy().EncodePrefix(o, ctx().prompt);
  FuturePrediction future = policy().PredictFuture(*prefix, o.proprio, committed);
  FS_CHECK(future.tokens != nullptr, "foresight: PredictFuture returned no tokens");
  DenoiseRequest req;
  req.noise_seed = NextNoiseSeed();
  req.num_steps = config_.denoise_steps;
  req.future = future.tokens.get();
  Proprio state;
  if (config_.future_state) {
    state = EstimateFutureProprio(o.proprio, committed, config_.future);
    req.state = &state;
  }
  PlacedChunk c;
  c.actions = policy().Denoise(*prefix, req);
  mutable_stats().vlm_calls += 1;
  mutable_stats().correction_calls += 1;
  mutable_stats().expert_calls += 1;
  c.start_step = step + plan.latency_steps;
  c.usable_end = c.start_step + chunk_len();
  c.obs_step = step;
  c.confidence = future.confidence;
  return c;
}

}  // namespace foresight
