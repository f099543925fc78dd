#include "policy/schedulers/vlash/vlash.h"

#include <cmath>

namespace foresight {

int FutureAlignedExecHorizon(int configured, int chunk_len, int latency_steps,
                             const std::string& scheduler) {
  FS_CHECK(latency_steps <= chunk_len, scheduler, ": latency Delta=", latency_steps,
           " must be <= chunk_len=", chunk_len, " (the committed band must fit in one chunk)");
  const int s = configured == 0 ? chunk_len : configured;
  FS_CHECK(s >= 1 && s <= chunk_len, scheduler,
           ": exec_horizon must be in [1, chunk_len=", chunk_len, "], got ", s);
  return s;
}

FutureStateConfig ParseFutureStateScales(const YamlFields& f) {
  FutureStateConfig c;
  c.pos_scale_m = f.Get<double>("pos_scale_m", c.pos_scale_m);
  c.rot_scale_rad = f.Get<double>("rot_scale_rad", c.rot_scale_rad);
  FS_CHECK(std::isfinite(c.pos_scale_m), f.Where("pos_scale_m"), ": must be finite");
  FS_CHECK(std::isfinite(c.rot_scale_rad), f.Where("rot_scale_rad"), ": must be finite");
  return c;
}

VlashScheduler::Config VlashScheduler::ParseConfig(const YamlFields& f) {
  f.RejectUnknown({"exec_horizon", "pos_scale_m", "rot_scale_rad", "denoise_steps"});
  Config c;
  c.exec_horizon = ParseExecHorizon(f, c.exec_horizon);
  c.future = ParseFutureStateScales(f);
  c.denoise_steps = ParseDenoiseSteps(f, c.denoise_steps);
  return c;
}

std::unique_ptr<Scheduler> VlashScheduler::Create(const Config& config, Policy& policy) {
  return NewScheduler<VlashScheduler>(config, policy);
}

VlashScheduler::VlashScheduler(const Config& config, Policy& policy)
    : ChunkScheduler(policy), config_(config) {
  FS_CHECK(caps().state_conditioning, "vlash: the policy does not accept a state input");
}

void VlashScheduler::OnReset() {
  exec_horizon_ =
      FutureAlignedExecHorizon(config_.exec_horizon, chunk_len(), latency().latency_steps, name());
}

PlacedChunk VlashScheduler::Compute(std::int64_t step, const RequestPlan& plan,
                                    const ActionChunk& committed, ObservationSource& obs) {
  const Observation& o = obs.Full();
  auto prefix = policy().EncodePrefix(o, ctx().prompt);
  const Proprio future_state = EstimateFutureProprio(o.proprio, committed, config_.future);
  DenoiseRequest req;
  req.noise_seed = NextNoiseSeed();
  req.num_steps = config_.denoise_steps;
  req.state = &future_state;
  PlacedChunk c;
  c.actions = policy().Denoise(*prefix, req);
  mutable_stats().vlm_calls += 1;
  mutable_stats().expert_calls += 1;
  c.start_step = step + plan.latency_steps;
  c.usable_end = c.start_step + chunk_len();
  c.obs_step = step;
  return c;
}

}  // namespace foresight
