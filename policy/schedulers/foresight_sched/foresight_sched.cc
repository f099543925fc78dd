#include "policy/schedulers/foresight_sched/foresight_sched.h"

#include <cmath>

#include "policy/schedulers/vlash/vlash.h"

namespace foresight {

ForesightSchedScheduler::Config ForesightSchedScheduler::ParseConfig(const YamlFields& f) {
  f.RejectUnknown({"theta", "threshold_mode", "kappa_delta", "initial_confidence",
                   "skip_only_if_faster", "max_expert_rounds", "exec_horizon", "denoise_steps",
                   "future_state", "pos_scale_m", "rot_scale_rad"});
  Config c;
  c.theta = f.Get<double>("theta", c.theta);
  FS_CHECK(std::isfinite(c.theta), f.Where("theta"), ": must be finite");
  if (f.Has("threshold_mode")) {
    const std::string m = f.Get<std::string>("threshold_mode");
    FS_CHECK(m == "absolute" || m == "relative", f.Where("threshold_mode"), ": unknown value '", m,
             "' (expected absolute, relative)");
    c.mode = m == "absolute" ? ThresholdMode::kAbsolute : ThresholdMode::kRelative;
  }
  c.kappa_delta = f.Get<double>("kappa_delta", c.kappa_delta);
  FS_CHECK(std::isfinite(c.kappa_delta) && c.kappa_delta >= 0, f.Where("kappa_delta"),
           ": must be >= 0, got ", c.kappa_delta);
  c.initial_confidence = f.Get<double>("initial_confidence", c.initial_confidence);
  c.skip_only_if_faster = f.Get<bool>("skip_only_if_faster", c.skip_only_if_faster);
  c.max_expert_rounds = f.Get<int>("max_expert_rounds", c.max_expert_rounds);
  FS_CHECK(c.max_expert_rounds >= 0, f.Where("max_expert_rounds"), ": must be >= 0, got ",
           c.max_expert_rounds);
  c.exec_horizon = ParseExecHorizon(f, c.exec_horizon);
  c.denoise_steps = ParseDenoiseSteps(f, c.denoise_steps);
  c.future_state = f.Get<bool>("future_state", c.future_state);
  c.future = ParseFutureStateScales(f);
  return c;
}

std::unique_ptr<Scheduler> ForesightSchedScheduler::Create(const Config& config, Policy& policy) {
  return NewScheduler<ForesightSchedScheduler>(config, policy);
}

ForesightSchedScheduler::ForesightSchedScheduler(const Config& config, Policy& policy)
    : ChunkScheduler(policy), config_(config) {
  FS_CHECK(caps().future_correction, "foresight_sched: the policy has no future correction module");
  FS_CHECK(!config_.future_state || caps().state_conditioning,
           "foresight_sched: future_state is on but the policy does not accept a state input");
}

bool ForesightSchedScheduler::Confident(const Config& config, double c, double kappa0) {
  if (config.mode == ThresholdMode::kAbsolute) return c > config.theta;
  return c >= kappa0 - config.kappa_delta;
}

void ForesightSchedScheduler::OnReset() {
  const int s = config_.exec_horizon == 0 ? chunk_len() : config_.exec_horizon;
  exec_horizon_ = FutureAlignedExecHorizon(s, chunk_len(), latency().latency_steps, name());
  FutureAlignedExecHorizon(s, chunk_len(), latency().expert_latency_steps, name());
  FS_CHECK(caps().max_future_steps == 0 || latency().latency_steps <= caps().max_future_steps,
           name(), ": latency_steps ", latency().latency_steps,
           " exceeds the correction module's horizon of ", caps().max_future_steps, " steps");
  prefix_.reset();
  prefix_obs_step_ = 0;
  prefix_proprio_ = Proprio{};
  confidence_ = config_.initial_confidence;
  kappa0_ = config_.initial_confidence;
  expert_rounds_ = 0;
}

RequestPlan ForesightSchedScheduler::PlanNext() const {
  const LatencyModel& lat = latency();
  // An expert-only request issued now predicts over every action from the prefix's observation
  // to its chunk's start; past the correction module's trained horizon the VLM must run.
  const std::int64_t history =
      static_cast<std::int64_t>(executed().size()) - prefix_obs_step_ + lat.expert_latency_steps;
  const bool can_skip =
      prefix_ != nullptr &&
      (!config_.skip_only_if_faster || lat.expert_latency_steps < lat.latency_steps) &&
      (config_.max_expert_rounds == 0 || expert_rounds_ < config_.max_expert_rounds) &&
      (caps().max_future_steps == 0 || history <= caps().max_future_steps);
  if (can_skip && Confident(config_, confidence_, kappa0_)) {
    return RequestPlan{RequestKind::kExpertOnly, lat.expert_latency_steps};
  }
  return RequestPlan{RequestKind::kFull, lat.latency_steps};
}

int ForesightSchedScheduler::TriggerRemaining(const RequestPlan& plan) const {
  if (config_.exec_horizon == 0) {
    // continuous: ask as soon as a chunk lands; a zero-latency request waits for the chunk's end
    return plan.latency_steps > 0 ? chunk_len() : 0;
  }
  return plan.latency_steps + chunk_len() - exec_horizon_;
}

PlacedChunk ForesightSchedScheduler::Compute(std::int64_t step, const RequestPlan& plan,
                                             const ActionChunk& committed, ObservationSource& obs) {
  SchedulerStats& st = mutable_stats();
  FuturePrediction future;
  PlacedChunk c;
  ActionChunk history = committed;  // the actions between the prefix's observation and the chunk
  if (plan.kind == RequestKind::kExpertOnly) {
    history.assign(executed().begin() + prefix_obs_step_, executed().end());
    history.insert(history.end(), committed.begin(), committed.end());
    future = policy().PredictFuture(*prefix_, prefix_proprio_, history);
    ++expert_rounds_;
    c.obs_step = prefix_obs_step_;
  } else {
    const Observation& o = obs.Full();
    prefix_ = policy().EncodePrefix(o, ctx().prompt);
    prefix_obs_step_ = step;
    prefix_proprio_ = o.proprio;
    future = policy().PredictFuture(*prefix_, prefix_proprio_, committed);
    st.vlm_calls += 1;
    expert_rounds_ = 0;
    c.obs_step = step;
  }
  st.correction_calls += 1;
  FS_CHECK(future.tokens != nullptr, "foresight_sched: PredictFuture returned no tokens");
  DenoiseRequest req;
  req.noise_seed = NextNoiseSeed();
  req.num_steps = config_.denoise_steps;
  req.future = future.tokens.get();
  Proprio state;
  if (config_.future_state) {
    state = EstimateFutureProprio(prefix_proprio_, history, config_.future);
    req.state = &state;
  }
  c.actions = policy().Denoise(*prefix_, req);
  st.expert_calls += 1;
  // the very first decision uses initial_confidence (Algorithm 1, line 5)
  const bool first = st.requests.empty();
  confidence_ = first && config_.mode == ThresholdMode::kAbsolute ? config_.initial_confidence
                                                                  : future.confidence;
  if (plan.kind == RequestKind::kFull) kappa0_ = future.confidence;
  c.start_step = step + plan.latency_steps;
  c.usable_end = c.start_step + chunk_len();
  c.confidence = future.confidence;
  return c;
}

}  // namespace foresight
