#include "sim/expert/expert_runner.h"

#include <algorithm>
#include <array>

#include "core/error.h"
#include "core/rng.h"

namespace foresight::sim {

ExpertEpisodeResult RunExpertEpisode(Episode& episode, const ExpertOptions& options,
                                     const std::function<void(Episode&)>& before_step,
                                     const StepHook& after_step, const ActionNoise& noise) {
  FS_CHECK(noise.sigma >= 0.0, "action noise sigma must be >= 0, got ", noise.sigma);
  FS_CHECK(noise.hold_steps >= 1, "action noise hold_steps must be >= 1, got ", noise.hold_steps);
  FS_CHECK(noise.burst_gap >= 0, "action noise burst_gap must be >= 0, got ", noise.burst_gap);
  ExpertEpisodeResult result;
  Rng rng(noise.seed);
  std::array<double, 6> offset{};
  // Bursts: the next one starts at step `burst_start` and covers hold_steps steps.
  auto next_gap = [&] {
    return noise.burst_gap / 2 + static_cast<int>(rng.Below(noise.burst_gap + 1));
  };
  int burst_start = noise.burst_gap > 0 ? next_gap() : 0;
  episode.Reset();
  ScriptedExpert expert(std::shared_ptr<const TaskScene>(&episode.scene(), [](const TaskScene*) {}),
                        options);
  if (!episode.done()) expert.Reset(episode.env().data());
  while (!episode.done()) {
    if (before_step) before_step(episode);
    const Action a = expert.Act(episode.env().data());
    const int t = static_cast<int>(result.actions.size());
    bool noisy = noise.sigma > 0.0;
    if (noisy && noise.burst_gap > 0) {
      if (t == burst_start)
        for (double& o : offset) o = noise.sigma * rng.Normal();
      noisy = t >= burst_start && t < burst_start + noise.hold_steps;
      if (t + 1 == burst_start + noise.hold_steps) burst_start += noise.hold_steps + next_gap();
    } else if (noisy && t % noise.hold_steps == 0) {
      for (double& o : offset) o = noise.sigma * rng.Normal();
    }
    Action executed = a;
    if (noisy) {
      for (int i = 0; i < 6; ++i) executed[i] = std::clamp(a[i] + offset[i], -1.0, 1.0);
    }
    episode.Step(executed);
    result.actions.push_back(a);
    if (noise.sigma > 0.0) result.perturbed.push_back(executed != a ? 1 : 0);
    if (after_step) after_step(episode, a, episode.policy_steps());
  }
  result.success = episode.success();
  result.status = EpisodeStatusName(episode.status());
  result.policy_steps = episode.policy_steps();
  result.last_phase = expert.phase();
  return result;
}

}  // namespace foresight::sim
