// DART-style noise on the expert's executed actions (expert_runner.h): seeded, off at sigma 0,
// and it moves the episode off the clean path while the recorded labels stay the expert's.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sim/expert/expert_runner.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

struct Rolled {
  ExpertEpisodeResult result;
  std::vector<Proprio> path;  // the proprio before each policy step
};

Rolled Rollout(const ActionNoise& noise) {
  const TaskSpec& task = FindTask("libero_spatial/0");
  const InitState init = GenerateInitState(task, SeedStream::kTrain, 0);
  auto scene = SceneFor(task, init);
  Episode episode(scene, init);
  Rolled run;
  run.result = RunExpertEpisode(
      episode, {}, [&](Episode& ep) { run.path.push_back(ep.Observe(false).proprio); }, {}, noise);
  return run;
}

bool SameActions(const std::vector<Action>& a, const std::vector<Action>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

TEST(ActionNoise, SeededOffAtZeroAndLabelsStayTheExperts) {
  const Rolled clean = Rollout({});
  ActionNoise zero;
  zero.seed = 7;
  EXPECT_TRUE(SameActions(Rollout(zero).result.actions, clean.result.actions));

  ActionNoise noise;
  noise.sigma = 0.2;
  noise.seed = 7;
  const Rolled a = Rollout(noise);
  const Rolled b = Rollout(noise);
  EXPECT_TRUE(SameActions(a.result.actions, b.result.actions));
  noise.seed = 8;
  const Rolled c = Rollout(noise);
  EXPECT_FALSE(SameActions(a.result.actions, c.result.actions));

  // The noisy episode leaves the clean path: the end effector ends up centimetres away from
  // where the clean one was at the same step.
  ASSERT_GT(clean.path.size(), 60u);
  ASSERT_GT(a.path.size(), 60u);
  double max_dev = 0.0;
  for (size_t t = 0; t < 60; ++t) {
    const double dx = a.path[t][0] - clean.path[t][0];
    const double dy = a.path[t][1] - clean.path[t][1];
    const double dz = a.path[t][2] - clean.path[t][2];
    max_dev = std::max(max_dev, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  EXPECT_GT(max_dev, 0.005) << "noise of 0.2 action units should move the hand > 5 mm";
  // The labels are the expert's: arm in [-1, 1] and the gripper exactly +-1, never noised.
  for (const Action& x : a.result.actions) {
    for (int k = 0; k < 6; ++k) EXPECT_LE(std::abs(x[k]), 1.0);
    EXPECT_TRUE(x[6] == 1.0 || x[6] == -1.0);
  }
  // The closed-loop expert corrects the noise and still solves this task.
  EXPECT_TRUE(a.result.success) << a.result.status << " in " << a.result.last_phase;
}

// Perturb and recover: noise only in bursts of hold_steps, at least burst_gap / 2 clean steps
// apart, flagged per step; the expert recovers from each push and still solves the task.
TEST(ActionNoise, BurstsPushTheHandOffAndTheExpertRecovers) {
  const Rolled clean = Rollout({});
  EXPECT_TRUE(clean.result.perturbed.empty());
  ActionNoise noise;
  noise.sigma = 0.6;
  noise.hold_steps = 4;
  noise.burst_gap = 30;
  noise.seed = 3;
  const Rolled a = Rollout(noise);
  ASSERT_EQ(a.result.perturbed.size(), a.result.actions.size());
  std::vector<std::pair<int, int>> bursts;  // [first, last] flagged steps
  for (int t = 0; t < static_cast<int>(a.result.perturbed.size()); ++t) {
    if (!a.result.perturbed[t]) continue;
    if (!bursts.empty() && t <= bursts.back().second + 1) {
      bursts.back().second = t;
    } else {
      bursts.push_back({t, t});
    }
  }
  ASSERT_GE(bursts.size(), 2u) << a.result.actions.size() << " steps";
  EXPECT_GE(bursts[0].first, 15);
  for (size_t i = 0; i < bursts.size(); ++i) {
    EXPECT_LE(bursts[i].second - bursts[i].first + 1, 4) << "burst " << i;
    if (i > 0) {
      EXPECT_GE(bursts[i].first - bursts[i - 1].second - 1, 15) << "gap before " << i;
    }
  }
  // The steps before the first burst are the clean episode's.
  for (int t = 0; t < bursts[0].first; ++t) EXPECT_EQ(a.result.actions[t], clean.result.actions[t]);
  // The first burst pushes the hand more than a centimetre off the clean path.
  const int end = bursts[0].second + 1;
  ASSERT_LT(end, static_cast<int>(std::min(a.path.size(), clean.path.size())));
  double dev = 0.0;
  for (int k = 0; k < 3; ++k) dev += std::pow(a.path[end][k] - clean.path[end][k], 2);
  EXPECT_GT(std::sqrt(dev), 0.01);
  EXPECT_TRUE(a.result.success) << a.result.status << " in " << a.result.last_phase;
}

TEST(ActionNoise, RejectsBadSettings) {
  ActionNoise bad;
  bad.sigma = -0.1;
  EXPECT_THROW(Rollout(bad), Error);
  bad.sigma = 0.1;
  bad.hold_steps = 0;
  EXPECT_THROW(Rollout(bad), Error);
  bad.hold_steps = 4;
  bad.burst_gap = -1;
  EXPECT_THROW(Rollout(bad), Error);
}

}  // namespace
}  // namespace foresight::sim
