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
  ExpertEpisodeResult result;
  Rng rng(noise.seed);
  std::array<double, 6> offset{};
  episode.Reset();
  ScriptedExpert expert(std::shared_ptr<const TaskScene>(&episode.scene(), [](const TaskScene*) {}),
                        options);
  if (!episode.done()) expert.Reset(episode.env().data());
  while (!episode.done()) {
    if (before_step) before_step(episode);
    const Action a = expert.Act(episode.env().data());
    if (noise.sigma > 0.0) {
      if (static_cast<int>(result.actions.size()) % noise.hold_steps == 0) {
        for (double& o : offset) o = noise.sigma * rng.Normal();
      }
      Action executed = a;
      for (int i = 0; i < 6; ++i) executed[i] = std::clamp(a[i] + offset[i], -1.0, 1.0);
      episode.Step(executed);
    } else {
      episode.Step(a);
    }
    result.actions.push_back(a);
    if (after_step) after_step(episode, a, episode.policy_steps());
  }
  result.success = episode.success();
  result.status = EpisodeStatusName(episode.status());
  result.policy_steps = episode.policy_steps();
  result.last_phase = expert.phase();
  return result;
}

}  // namespace foresight::sim
