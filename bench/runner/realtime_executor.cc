#include "bench/runner/realtime_executor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/rng.h"
#include "sim/tasks/task_registry.h"

namespace foresight {
namespace {

using Clock = std::chrono::steady_clock;

// Thrown inside the inference thread when the episode ended while it waited for the robot.
struct StopRequested {};

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

int CeilSteps(double ms, double hz) { return static_cast<int>(std::ceil(ms * hz / 1000.0 - 1e-9)); }

// State shared by the control and inference threads; everything under `mu`.
struct Shared {
  std::mutex mu;
  std::condition_variable cv;
  std::map<std::int64_t, Action> released;          // virtual step -> action the robot may execute
  std::map<std::int64_t, sim::SimState> snapshots;  // state before virtual step k's action
  std::map<std::int64_t, Clock::time_point> reached;  // when the robot first stood at step k
  std::int64_t next_virtual = 0;                      // the robot's next virtual step
  bool stop = false;
  std::exception_ptr error;
};

// The inference thread's view of the robot: observations of virtual step k from snapshots.
class SnapshotObservation final : public ObservationSource {
 public:
  SnapshotObservation(Shared& shared, const sim::Env& env, const sim::TaskScene& scene, bool render)
      : shared_(shared), shadow_(env), scene_(scene), render_(render) {}

  // One throwaway render of step 0 (call before the first BeginStep).
  void WarmUp() {
    step_ = 0;
    Load();
    shadow_.Observe(render_);
  }
  void BeginStep(std::int64_t step) {
    step_ = step;
    have_full_ = false;
  }
  const Observation& Full() override {
    if (!have_full_) {
      Load();
      obs_ = shadow_.Observe(render_);
      have_full_ = true;
    }
    return obs_;
  }
  Proprio CurrentProprio() override {
    if (have_full_) return obs_.proprio;
    Load();
    return shadow_.Observe(false).proprio;
  }

 private:
  void Load() {
    sim::SimState state;
    {
      std::unique_lock<std::mutex> lock(shared_.mu);
      shared_.cv.wait(lock, [&] { return shared_.stop || shared_.snapshots.count(step_) > 0; });
      if (shared_.snapshots.count(step_) == 0) throw StopRequested{};
      state = shared_.snapshots.at(step_);
    }
    shadow_.Reset(state);
    scene_.UpdateVisuals(shadow_.mutable_data());
  }

  Shared& shared_;
  sim::Env shadow_;  // own mjData and GL context, used only by the inference thread
  const sim::TaskScene& scene_;
  bool render_;
  std::int64_t step_ = 0;
  bool have_full_ = false;
  Observation obs_;
};

// Times one expert-only request (PredictFuture if the policy has one, then Denoise) on `obs`.
double TimeExpertRequest(Policy& policy, const Observation& obs, const std::string& prompt,
                         std::uint64_t seed) {
  const PolicyCapabilities caps = policy.capabilities();
  auto prefix = policy.EncodePrefix(obs, prompt);
  const auto t0 = Clock::now();
  std::unique_ptr<FutureTokens> future;
  if (caps.future_correction) {
    ActionChunk committed(static_cast<size_t>(std::max(1, caps.chunk_len / 2)), NoOpAction());
    future = policy.PredictFuture(*prefix, obs.proprio, committed).tokens;
  }
  DenoiseRequest req;
  req.noise_seed = seed;
  req.future = future.get();
  // A VLASH model needs a state; the current one times the same as a predicted future one.
  if (caps.state_conditioning) req.state = &obs.proprio;
  policy.Denoise(*prefix, req);
  return Ms(Clock::now() - t0);
}

// The episode's own scheduler on the virtual clock from the reset state, each request timed
// as the real loop times it: from the step to the chunk, rendering included, with the calls
// this scheduler makes (RTC's guided denoising, foresight's correction, Algorithm 1's
// expert-only reruns). A plain request timed on a pre-rendered observation (session 6's
// calibration) planned Delta 1 where real requests took 2 periods. The first request warms
// caches and is not counted. Returns the max {full, expert-only} ms (0 for a kind not seen);
// leaves the episode reset.
std::pair<double, double> DryRunRequestMs(EpisodeRunner& runner, sim::Episode& episode,
                                          const EpisodeSpec& spec, const sim::TaskSpec& task,
                                          Policy& policy, bool render, int requests) {
  std::unique_ptr<Scheduler> sched = runner.MakeScheduler(spec, task.instruction, policy);
  episode.Reset();
  double full = 0, expert = 0;
  int seen = 0;
  constexpr std::int64_t kMaxSteps = 400;  // a scheduler that stops asking ends the dry run
  DriveEpisode(episode, *sched, render, kMaxSteps, [&](std::int64_t, double ms, bool requested) {
    if (requested && seen++ > 0) {
      const bool is_full = sched->stats().requests.back().kind == RequestKind::kFull;
      double& m = is_full ? full : expert;
      m = std::max(m, ms);
    }
    return seen <= requests;
  });
  episode.Reset();
  return {full, expert};
}

SchedulerStats TruncateStats(const SchedulerStats& s, std::int64_t steps) {
  SchedulerStats out = s;
  const auto n = static_cast<size_t>(steps);
  if (out.step_confidence.size() > n) out.step_confidence.resize(n);
  if (out.step_obs_age.size() > n) out.step_obs_age.resize(n);
  if (out.step_request_age.size() > n) out.step_request_age.resize(n);
  out.pause_steps =
      static_cast<int>(std::count(out.step_obs_age.begin(), out.step_obs_age.end(), -1));
  out.requests.erase(std::remove_if(out.requests.begin(), out.requests.end(),
                                    [&](const RequestRecord& r) { return r.issue_step >= steps; }),
                     out.requests.end());
  out.chunk_switches = static_cast<int>(
      std::count_if(out.requests.begin(), out.requests.end(),
                    [&](const RequestRecord& r) { return r.release_step < steps; }));
  return out;
}

}  // namespace

nlohmann::json ToJson(const RealtimeStats& s) {
  nlohmann::json j;
  j["planned_latency_steps"] = s.planned_latency_steps;
  j["planned_expert_latency_steps"] = s.planned_expert_latency_steps;
  j["startup_request_ms"] = s.startup_request_ms;
  j["full_request_ms"] = s.full_request_ms;
  j["expert_request_ms"] = s.expert_request_ms;
  j["mean_effective_delta"] = s.mean_effective_delta;
  j["max_effective_delta"] = s.max_effective_delta;
  j["mean_effective_delta_ae"] = s.mean_effective_delta_ae;
  j["max_effective_delta_ae"] = s.max_effective_delta_ae;
  j["stall_ticks"] = s.stall_ticks;
  j["late_ticks"] = s.late_ticks;
  j["ticks"] = s.ticks;
  j["wall_s"] = s.wall_s;
  return j;
}

RealtimeResult RunRealtimeEpisode(EpisodeRunner& runner, const EpisodeSpec& spec_in,
                                  const RealtimeOptions& options) {
  FS_CHECK(options.control_hz > 0, "realtime control_hz must be > 0, got ", options.control_hz);
  FS_CHECK(options.calibration_calls >= 1, "calibration_calls must be >= 1");
  FS_CHECK(options.calibration_margin > 0, "calibration_margin must be > 0");
  const auto wall0 = Clock::now();
  const sim::TaskSpec& task = sim::FindTask(spec_in.task_id);
  sim::Episode& episode = runner.StartFor(task, spec_in.init_index);
  Policy& policy = runner.PolicyForEpisode(spec_in.method);
  const bool render = runner.renders_images();
  const double hz = options.control_hz;

  episode.Reset();
  EpisodeSpec spec = spec_in;
  if (options.calibrate) {
    auto [full_ms, expert_ms] =
        DryRunRequestMs(runner, episode, spec, task, policy, render, options.calibration_calls);
    // Schedulers other than Algorithm 1 make no expert-only requests; Delta_ae still gets a
    // measured value (it is recorded, and foresight_sched may not rerun in the dry run).
    if (expert_ms == 0) {
      expert_ms = TimeExpertRequest(policy, episode.Observe(render), task.instruction,
                                    SeedFor({spec.seed, 0xCA11u}));
    }
    // A real request always lands at a later tick than it was issued: at least 1 step.
    spec.latency.latency_steps = std::max(1, CeilSteps(full_ms * options.calibration_margin, hz));
    spec.latency.expert_latency_steps =
        std::max(1, CeilSteps(expert_ms * options.calibration_margin, hz));
  }
  RealtimeResult result;
  result.stats.planned_latency_steps = spec.latency.latency_steps;
  result.stats.planned_expert_latency_steps = spec.latency.expert_latency_steps;
  EpisodeRunner::FillIdentity(spec, task, result.record);
  std::unique_ptr<Scheduler> sched = runner.MakeScheduler(spec, task.instruction, policy);

  Shared sh;
  SnapshotObservation obs(sh, episode.env(), episode.scene(), render);
  std::vector<std::pair<RequestKind, double>> timings;  // inference thread only until join
  Clock::time_point request_start{};
  sched->set_commit_hook([&](std::int64_t step, const ActionChunk& band) {
    std::unique_lock<std::mutex> lock(sh.mu);
    for (size_t i = 0; i < band.size(); ++i) {
      sh.released.emplace(step + static_cast<std::int64_t>(i), band[i]);
    }
    sh.cv.notify_all();
    // A request starts when the robot stands at its step, never earlier.
    sh.cv.wait(lock, [&] { return sh.stop || sh.reached.count(step) > 0; });
    if (sh.reached.count(step) == 0) throw StopRequested{};
    request_start = sh.reached.at(step);
  });

  std::thread inference([&] {
    try {
      // The render copy's first draw in this thread uploads the scene to its GL context
      // (~100 ms with llvmpipe); done while the robot waits at step 0, so the first request
      // costs what later ones do and lands within its planned Delta.
      obs.WarmUp();
      for (std::int64_t k = 0;; ++k) {
        {
          // bound the run-ahead so released actions stay a short list
          std::unique_lock<std::mutex> lock(sh.mu);
          sh.cv.wait(lock, [&] { return sh.stop || k <= sh.next_virtual + 256; });
          if (sh.stop) return;
        }
        obs.BeginStep(k);
        const size_t requests_before = sched->stats().requests.size();
        const Action a = sched->Step(k, obs);
        const auto done = Clock::now();
        if (sched->stats().requests.size() > requests_before) {
          timings.emplace_back(sched->stats().requests.back().kind, Ms(done - request_start));
        }
        std::lock_guard<std::mutex> lock(sh.mu);
        auto [it, inserted] = sh.released.emplace(k, a);
        FS_CHECK(inserted || it->second == a, sched->name(), ": realtime: step ", k,
                 " action differs from its committed band");
        sh.cv.notify_all();
      }
    } catch (const StopRequested&) {
    } catch (...) {
      std::lock_guard<std::mutex> lock(sh.mu);
      sh.error = std::current_exception();
      sh.stop = true;
      sh.cv.notify_all();
    }
  });

  {
    // The robot stands at step 0 until the scheduler has released its first action (the
    // committed band of the first request): a start-up wait, not a stall.
    std::unique_lock<std::mutex> lock(sh.mu);
    sh.snapshots[0] = episode.env().GetState();
    sh.reached.emplace(0, Clock::now());
    sh.cv.notify_all();
    sh.cv.wait(lock, [&] { return sh.error || sh.released.count(0) > 0; });
  }
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
  const auto start = Clock::now();
  Action last = sim::kWaitAction;
  std::int64_t tick = 0;
  const int cap = runner.options().max_policy_steps;
  while (!episode.done()) {
    {
      std::lock_guard<std::mutex> lock(sh.mu);
      if (cap > 0 && sh.next_virtual >= cap) break;
    }
    const auto target = start + tick * period;
    std::this_thread::sleep_until(target);
    const auto now = Clock::now();
    if (now - target > period / 2) ++result.stats.late_ticks;
    sim::SimState snap = episode.env().GetState();
    Action a;
    bool stalled = false;
    {
      std::lock_guard<std::mutex> lock(sh.mu);
      if (sh.error) break;
      const std::int64_t k = sh.next_virtual;
      sh.snapshots[k] = std::move(snap);
      sh.reached.emplace(k, now);
      while (!sh.snapshots.empty() && sh.snapshots.begin()->first < k - 64) {
        sh.snapshots.erase(sh.snapshots.begin());
      }
      auto it = sh.released.find(k);
      if (it != sh.released.end()) {
        a = it->second;
        sh.released.erase(it);
        ++sh.next_virtual;
      } else {
        a = HoldAction(&last);
        stalled = true;
      }
      sh.cv.notify_all();
    }
    if (stalled) ++result.stats.stall_ticks;
    episode.Step(a);
    last = a;
    ++tick;
  }
  std::int64_t executed_virtual = 0;
  {
    std::lock_guard<std::mutex> lock(sh.mu);
    sh.stop = true;
    executed_virtual = sh.next_virtual;
    sh.cv.notify_all();
  }
  inference.join();
  if (sh.error) std::rethrow_exception(sh.error);

  RealtimeStats& st = result.stats;
  st.ticks = static_cast<int>(tick);
  double sum_d = 0, sum_ae = 0;
  for (size_t i = 0; i < timings.size(); ++i) {
    const auto& [kind, ms] = timings[i];
    if (i == 0) {
      st.startup_request_ms = ms;
      continue;
    }
    const int d = CeilSteps(ms, hz);
    if (kind == RequestKind::kFull) {
      st.full_request_ms.push_back(ms);
      sum_d += d;
      st.max_effective_delta = std::max(st.max_effective_delta, d);
    } else {
      st.expert_request_ms.push_back(ms);
      sum_ae += d;
      st.max_effective_delta_ae = std::max(st.max_effective_delta_ae, d);
    }
  }
  if (!st.full_request_ms.empty()) st.mean_effective_delta = sum_d / st.full_request_ms.size();
  if (!st.expert_request_ms.empty()) {
    st.mean_effective_delta_ae = sum_ae / st.expert_request_ms.size();
  }
  EpisodeRecord& rec = result.record;
  FillFromStats(TruncateStats(sched->stats(), executed_virtual), runner.options().control_hz, rec);
  FillOutcome(episode, rec);
  st.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  rec.wall_time_s = st.wall_s;
  return result;
}

}  // namespace foresight
