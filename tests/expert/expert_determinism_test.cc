// A short expert rollout is deterministic: bitwise-identical actions on a rerun.
#include <gtest/gtest.h>

#include "sim/expert/expert_runner.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

std::vector<Action> ShortRollout(const TaskSpec& task, const InitState& init, int steps) {
  auto scene = SceneFor(task, init);
  Episode episode(scene, init);
  episode.Reset();
  ScriptedExpert expert(scene);
  expert.Reset(episode.env().data());
  std::vector<Action> actions;
  for (int i = 0; i < steps && !episode.done(); ++i) {
    actions.push_back(expert.Act(episode.env().data()));
    episode.Step(actions.back());
  }
  return actions;
}

TEST(ExpertDeterminism, RerunGivesBitwiseIdenticalActions) {
  const TaskSpec& task = FindTask("libero_spatial/0");
  const InitState init = GenerateInitState(task, SeedStream::kEval, 0);
  const auto a = ShortRollout(task, init, 40);
  const auto b = ShortRollout(task, init, 40);
  ASSERT_EQ(a.size(), 40u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 7; ++k) {
      EXPECT_EQ(a[i][k], b[i][k]) << "step " << i << " dim " << k;
    }
  }
  // The actions are policy-like: arm in [-1, 1], gripper exactly +-1, and the expert moves.
  double moved = 0;
  for (const Action& x : a) {
    for (int k = 0; k < 6; ++k) {
      EXPECT_LE(std::abs(x[k]), 1.0);
      moved += std::abs(x[k]);
    }
    EXPECT_TRUE(x[6] == 1.0 || x[6] == -1.0);
  }
  EXPECT_GT(moved, 1.0);
}

TEST(ExpertPoseAction, DrivesTowardTargetAndClips) {
  const Eigen::Matrix3d down = DownRotation(0.0);
  auto a =
      PoseAction(Eigen::Vector3d(0, 0, 1), down, Eigen::Vector3d(0.01, 0, 1), down, 1.0, 1.0, 1.0);
  EXPECT_NEAR(a[0], 0.2, 1e-12);  // 1 cm / 5 cm
  EXPECT_EQ(a[1], 0.0);
  EXPECT_NEAR(a[3], 0.0, 1e-12);
  a = PoseAction(Eigen::Vector3d(0, 0, 1), down, Eigen::Vector3d(1, 0.5, 1), down, 1.0, 1.0, 0.6);
  EXPECT_NEAR(a[0], 0.6, 1e-12);  // largest component clipped, direction kept
  EXPECT_NEAR(a[1], 0.3, 1e-12);
  // A yaw error turns the hand about world z.
  a = PoseAction(Eigen::Vector3d(0, 0, 1), down, Eigen::Vector3d(0, 0, 1), DownRotation(0.1), 1.0,
                 1.0, 1.0);
  EXPECT_NEAR(a[5], 0.2, 1e-9);
}

}  // namespace
}  // namespace foresight::sim
