// Initial states: deterministic regeneration (identical to the stored files), disjoint
// evaluation / training seeds, the spreads of libero-spec.md 2.4, and clear storage errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << haystack

TEST(InitStateTest, RegeneratingGivesTheStoredStatesBitForBit) {
  for (const char* key : {"libero_goal/7", "libero_spatial/4"}) {
    const TaskSpec& task = FindTask(key);
    SCOPED_TRACE(task.id);
    const std::vector<InitState> stored = LoadEvalInitStates(task);
    InitStateGenerator generator(task);
    for (int i = 0; i < 2; ++i) {
      const InitState s = generator.Generate(SeedStream::kEval, i);
      EXPECT_EQ(s.qpos, stored[i].qpos) << "state " << i;
      ASSERT_EQ(s.fixtures.size(), stored[i].fixtures.size());
      for (size_t k = 0; k < s.fixtures.size(); ++k) {
        EXPECT_EQ(s.fixtures[k].pos_m, stored[i].fixtures[k].pos_m);
        EXPECT_EQ(s.fixtures[k].yaw_rad, stored[i].fixtures[k].yaw_rad);
      }
    }
    // A fresh generator (fresh model and data) gives the same again.
    InitStateGenerator again(task);
    EXPECT_EQ(again.Generate(SeedStream::kEval, 1).qpos, stored[1].qpos);
  }
}

TEST(InitStateTest, TrainingAndEvaluationSeedsAreDisjoint) {
  std::set<std::uint64_t> eval;
  for (const auto& task : AllTasks()) {
    for (int i = 0; i < kNumEvalInitStates; ++i) {
      for (int a = 0; a < 4; ++a) eval.insert(InitStateSeed(task, SeedStream::kEval, i, a));
    }
  }
  EXPECT_EQ(eval.size(), AllTasks().size() * kNumEvalInitStates * 4);  // no collisions either
  for (const auto& task : AllTasks()) {
    for (int i = 0; i < 1000; ++i) {
      ASSERT_EQ(eval.count(InitStateSeed(task, SeedStream::kTrain, i, 0)), 0u) << task.id << i;
    }
  }
  const TaskSpec& task = FindTask("libero_goal/7");
  EXPECT_NE(TrainingInitState(task, 0).qpos, LoadEvalInitStates(task)[0].qpos);
}

TEST(InitStateTest, StoredStatesFollowTheSpecSpreads) {
  const TaskSpec& task = FindTask("libero_spatial/0");
  const std::vector<InitState> states = LoadEvalInitStates(task);
  const auto scene = TaskScene::Build(task, states[0].fixtures);
  const mjModel* m = scene->model()->raw();
  const RobotIds& robot = scene->model()->robot();
  const int plate = m->jnt_qposadr[scene->model()->RequireId(mjOBJ_JOINT, "plate_1/joint")];
  double plate_dx = 0, joint_dev = 0;
  std::set<double> distinct;
  for (const auto& s : states) {
    // Plate region x 0.05..0.07 shrunk by r = 0.025 (the clamped asset radius): the inverted
    // window 0.06 +- 0.015, plus what settling moves.
    plate_dx = std::max(plate_dx, std::fabs(s.qpos[plate] - 0.06));
    for (int j = 0; j < 7; ++j) {
      joint_dev =
          std::max(joint_dev, std::fabs(s.qpos[robot.arm_qpos_adr[j]] - kRobotStartJoints[j]));
    }
    // Cabinet: region x 0.02..0.04, yaw 2.6614..2.7242.
    const FixturePose& f = s.fixtures[0];
    EXPECT_GE(f.pos_m[0], 0.02);
    EXPECT_LE(f.pos_m[0], 0.04);
    EXPECT_GE(f.yaw_rad, 2.6614);
    EXPECT_LE(f.yaw_rad, 2.7242);
    distinct.insert(f.yaw_rad);
  }
  EXPECT_LE(plate_dx, 0.015 + 0.005);
  EXPECT_GT(plate_dx, 0.005);  // it does vary
  EXPECT_LE(joint_dev, 0.05 + 1e-9);
  EXPECT_GT(joint_dev, 0.03);
  EXPECT_EQ(distinct.size(), states.size());  // fixture poses vary per state
}

TEST(InitStateTest, StorageRoundTripsAndRejectsStaleFiles) {
  const TaskSpec& task = FindTask("libero_goal/7");
  const std::vector<InitState> states = LoadEvalInitStates(task);
  const auto scene = TaskScene::Build(task, states[0].fixtures);
  const std::string path = ::testing::TempDir() + "init_roundtrip.json";
  WriteInitStates(path, task, scene->shape(), {states[0], states[1]});
  const InitStateFile back = ReadInitStates(path, task);
  ASSERT_EQ(back.states.size(), 2u);
  EXPECT_EQ(back.states[1].qpos, states[1].qpos);
  EXPECT_NO_THROW(CheckInitStateShape(back, task, scene->shape()));
  try {
    CheckInitStateShape(back, task, {scene->shape().nq + 7, scene->shape().nv + 6});
    FAIL() << "expected a shape error";
  } catch (const Error& e) {
    EXPECT_HAS(e.what(), path);
    EXPECT_HAS(e.what(), "nq=");
    EXPECT_HAS(e.what(), "foresight tasks make-init-states");
  }
  try {
    ReadInitStates(path, FindTask("libero_goal/6"));
    FAIL() << "expected a task mismatch";
  } catch (const Error& e) {
    EXPECT_HAS(e.what(), "holds states of task 'libero_goal/07_turn_on_stove'");
  }
  std::ofstream(::testing::TempDir() + "broken.json") << "{\"format\": 1";
  EXPECT_THROW(ReadInitStates(::testing::TempDir() + "broken.json", task), Error);
  EXPECT_THROW(ReadInitStates(::testing::TempDir() + "missing.json", task), Error);
  // A state with the wrong qpos size is refused before it reaches the Env.
  InitState bad = states[0];
  bad.qpos.pop_back();
  EXPECT_THROW(scene->MakeSimState(bad), Error);
}

}  // namespace
}  // namespace foresight::sim
