// The episode protocol (libero-spec.md 2.2) and task-scene runtime on real task scenes.
#include "sim/tasks/episode.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

struct Loaded {
  std::shared_ptr<const TaskScene> scene;
  InitState init;
};

Loaded Load(const std::string& key) {
  const TaskSpec& task = FindTask(key);
  InitState init = LoadEvalInitStates(task).at(0);
  return {TaskScene::Build(task, init.fixtures), init};
}

TEST(EpisodeTest, SettleStepsCountAgainstTheLimitAndTheEpisodeTimesOut) {
  Loaded l = Load("libero_goal/7");  // turn on the stove: no-ops never solve it
  Episode ep(l.scene, l.init);
  ASSERT_EQ(ep.Reset(), EpisodeStatus::kRunning);
  EXPECT_EQ(ep.total_steps(), 10);
  EXPECT_EQ(ep.policy_steps(), 0);
  EXPECT_EQ(ep.step_limit(), 300 + 10);
  int steps = 0;
  while (!ep.done()) {
    ep.Step(kWaitAction);
    ++steps;
  }
  EXPECT_EQ(ep.status(), EpisodeStatus::kTimeout);
  EXPECT_EQ(steps, 300);
  EXPECT_EQ(ep.total_steps(), 310);
  EXPECT_THROW(ep.Step(kWaitAction), Error);
  // Reset starts over from the same state.
  ep.Reset();
  EXPECT_EQ(ep.status(), EpisodeStatus::kRunning);
  EXPECT_EQ(ep.total_steps(), 10);
}

TEST(EpisodeTest, EndsAtTheFirstStepWhoseGoalHoldsAndLightsTheBurner) {
  Loaded l = Load("libero_goal/7");
  Episode ep(l.scene, l.init);
  ep.Reset();
  const mjModel* m = l.scene->model()->raw();
  const int glow = m->body_mocapid[l.scene->model()->RequireId(mjOBJ_BODY, "flat_stove_1/glow")];
  EXPECT_LT(ep.env().data()->mocap_pos[3 * glow + 2], 0.0);  // off: hidden under the floor
  EXPECT_EQ(ep.Step(kWaitAction), EpisodeStatus::kRunning);
  // Turn the knob by hand (privileged), as a policy would by rotating it past 0.5 rad.
  const int knob = m->jnt_qposadr[l.scene->model()->RequireId(mjOBJ_JOINT, "flat_stove_1/knob")];
  ep.mutable_env().mutable_data()->qpos[knob] = 1.0;
  EXPECT_EQ(ep.Step(kWaitAction), EpisodeStatus::kSuccess);
  EXPECT_TRUE(ep.success());
  EXPECT_EQ(ep.policy_steps(), 2);
  EXPECT_GT(ep.env().data()->mocap_pos[3 * glow + 2], 0.9);  // on: lying on the burner
}

TEST(EpisodeTest, StartsOpenDrawerAndStoveOnFromTheirInitAtoms) {
  {
    Loaded l = Load("libero_spatial/4");  // bowl in the open top drawer
    Episode ep(l.scene, l.init);
    ep.Reset();
    const auto open = BindAtom({"Open", {"wooden_cabinet_1/top_region"}}, l.scene->index());
    EXPECT_TRUE(open->Holds(l.scene->model()->raw(), ep.env().data()));
    const auto in =
        BindAtom({"In", {"akita_black_bowl_1", "wooden_cabinet_1/top_region"}}, l.scene->index());
    EXPECT_TRUE(in->Holds(l.scene->model()->raw(), ep.env().data()));
  }
  {
    Loaded l = Load("libero_10/8");  // stove starts on
    Episode ep(l.scene, l.init);
    ep.Reset();
    const auto on = BindAtom({"TurnOn", {"flat_stove_1"}}, l.scene->index());
    EXPECT_TRUE(on->Holds(l.scene->model()->raw(), ep.env().data()));
  }
  {
    Loaded l = Load("libero_10/9");  // microwave door starts open
    Episode ep(l.scene, l.init);
    ep.Reset();
    const auto open = BindAtom({"Open", {"microwave_1"}}, l.scene->index());
    EXPECT_TRUE(open->Holds(l.scene->model()->raw(), ep.env().data()));
  }
}

TEST(EpisodeTest, KeepsEachGoalAtomAtTheEndAndTheStepItFirstHeld) {
  Loaded l = Load("libero_10/8");  // both moka pots on the stove, stove on (it starts on)
  Episode ep(l.scene, l.init);
  ep.Reset();
  EXPECT_TRUE(ep.goal_atoms().empty());  // settle steps do not count
  ASSERT_EQ(ep.Step(kWaitAction), EpisodeStatus::kRunning);
  EXPECT_EQ(ep.goal_atoms(), (std::vector<bool>{false, false, true}));
  EXPECT_EQ(ep.goal_atoms_first_step(), (std::vector<int>{-1, -1, 1}));
  const mjModel* m = l.scene->model()->raw();
  const int knob = m->jnt_qposadr[l.scene->model()->RequireId(mjOBJ_JOINT, "flat_stove_1/knob")];
  ep.mutable_env().mutable_data()->qpos[knob] = 0.0;  // turn the stove off by hand
  ASSERT_EQ(ep.Step(kWaitAction), EpisodeStatus::kRunning);
  EXPECT_EQ(ep.goal_atoms(), (std::vector<bool>{false, false, false}));
  EXPECT_EQ(ep.goal_atoms_first_step(), (std::vector<int>{-1, -1, 1}));  // it did hold once
  ep.mutable_env().mutable_data()->qpos[knob] = 1.0;  // on again: the first step stays 1
  ASSERT_EQ(ep.Step(kWaitAction), EpisodeStatus::kRunning);
  EXPECT_EQ(ep.goal_atoms_first_step(), (std::vector<int>{-1, -1, 1}));
  ep.Reset();
  EXPECT_TRUE(ep.goal_atoms_first_step().empty());
}

TEST(EpisodeTest, RejectsAStateOfAnotherScene) {
  Loaded a = Load("libero_goal/7");
  InitState other = LoadEvalInitStates(FindTask("libero_goal/7")).at(1);
  EXPECT_THROW(Episode(a.scene, other), Error);  // different fixture poses
}

}  // namespace
}  // namespace foresight::sim
