#include "sim/expert/expert_runner.h"

namespace foresight::sim {

ExpertEpisodeResult RunExpertEpisode(Episode& episode, const ExpertOptions& options,
                                     const std::function<void(Episode&)>& before_step,
                                     const StepHook& after_step) {
  ExpertEpisodeResult result;
  episode.Reset();
  ScriptedExpert expert(std::shared_ptr<const TaskScene>(&episode.scene(), [](const TaskScene*) {}),
                        options);
  if (!episode.done()) expert.Reset(episode.env().data());
  while (!episode.done()) {
    if (before_step) before_step(episode);
    const Action a = expert.Act(episode.env().data());
    episode.Step(a);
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
