// A tiny kinematic world for scheduler tests: the eef position integrates 0.05 * clip(action),
// the observation tag (joint_pos[0]) is the step number, and renders are counted.
#ifndef FORESIGHT_TESTS_SCHEDULERS_TEST_WORLD_H_
#define FORESIGHT_TESTS_SCHEDULERS_TEST_WORLD_H_

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "policy/fake/scripted_policy.h"
#include "policy/schedulers/registry.h"
#include "policy/schedulers/scheduler.h"

namespace foresight::testing {

class TestWorld final : public ObservationSource {
 public:
  explicit TestWorld(Proprio start = Proprio{0.1, -0.2, 0.3, 0, 0, 0.3, 0.04, 0.04})
      : proprio_(start) {}
  void BeginStep(std::int64_t step) { step_ = step; }
  const Observation& Full() override {
    ++renders;
    obs_.proprio = proprio_;
    obs_.joint_pos[0] = static_cast<double>(step_);
    return obs_;
  }
  Proprio CurrentProprio() override { return proprio_; }
  void Apply(const Action& a) {
    for (int k = 0; k < 3; ++k) proprio_[k] += 0.05 * std::clamp(a[k], -1.0, 1.0);
  }
  int renders = 0;

 private:
  std::int64_t step_ = 0;
  Proprio proprio_;
  Observation obs_;
};

struct Trace {
  std::vector<Action> actions;
  SchedulerStats stats;
  std::vector<ScriptedDenoiseCall> calls;
  int renders = 0;
};

inline Trace RunEpisode(const std::string& name, const std::string& yaml, LatencyModel latency,
                        int steps, std::uint64_t seed, ScriptedPolicyConfig pcfg = {}) {
  ScriptedPolicy policy(pcfg);
  auto sched = CreateScheduler(name, YAML::Load(yaml.empty() ? "{}" : yaml), policy);
  EpisodeContext ctx;
  ctx.prompt = "put the bowl on the plate";
  ctx.seed = seed;
  ctx.latency = latency;
  sched->Reset(ctx);
  TestWorld world;
  Trace tr;
  for (int t = 0; t < steps; ++t) {
    world.BeginStep(t);
    const Action a = sched->Step(t, world);
    world.Apply(a);
    tr.actions.push_back(a);
  }
  tr.stats = sched->stats();
  tr.calls = policy.denoise_calls();
  tr.renders = world.renders;
  return tr;
}

}  // namespace foresight::testing

#endif  // FORESIGHT_TESTS_SCHEDULERS_TEST_WORLD_H_
