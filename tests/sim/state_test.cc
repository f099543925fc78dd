// Determinism and state save/restore.
#include <gtest/gtest.h>

#include <cstring>

#include "core/error.h"
#include "core/rng.h"
#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using testing::RenderSized;
using testing::SimTest;
using testing::Sized;

class StateTest : public SimTest {};

std::vector<Action> RandomActions(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Action> out(n);
  for (auto& a : out) {
    for (int i = 0; i < 6; ++i) a[i] = rng.Uniform(-1.0, 1.0);
    a[6] = rng.Uniform(-1.0, 1.0) > 0 ? 1.0 : -1.0;
  }
  return out;
}

XmlFragment Cube() {
  XmlFragment f;
  f.worldbody =
      "<body name=\"cube\" pos=\"-0.15 0.03 0.9\"><freejoint name=\"cube/joint\"/>"
      "<geom type=\"box\" size=\"0.02 0.02 0.02\" pos=\"0 0 0.02\"/></body>\n";
  return f;
}

bool BitwiseEqual(const mjtNum* a, const mjtNum* b, int n) {
  return std::memcmp(a, b, sizeof(mjtNum) * n) == 0;
}

TEST_F(StateTest, SameActionsGiveBitwiseIdenticalTrajectoriesAndImages) {
  auto model = Scene(Arena::kTabletop, {Cube()});
  const mjModel* m = model->raw();
  Env a(model, Sized(96)), b(model, Sized(96));
  const auto actions = RandomActions(30, 7);
  for (const Action& act : actions) {
    ASSERT_TRUE(a.Step(act).ok);
    ASSERT_TRUE(b.Step(act).ok);
    ASSERT_TRUE(BitwiseEqual(a.data()->qpos, b.data()->qpos, m->nq));
    ASSERT_TRUE(BitwiseEqual(a.data()->qvel, b.data()->qvel, m->nv));
  }
  const Observation oa = a.Observe(true), ob = b.Observe(true);
  EXPECT_EQ(oa.agentview.pixels, ob.agentview.pixels);
  EXPECT_EQ(oa.wrist.pixels, ob.wrist.pixels);
  EXPECT_EQ(oa.proprio, ob.proprio);
  // The random actions did move the robot.
  EXPECT_NE(a.GetState().qpos, a.DefaultState().qpos);
}

TEST_F(StateTest, SaveRestoreRoundTripResumesExactly) {
  auto model = Scene(Arena::kTabletop, {Cube()});
  Env env(model);
  const auto actions = RandomActions(20, 11);
  for (int t = 0; t < 10; ++t) ASSERT_TRUE(env.Step(actions[t]).ok);
  const SimState saved = env.GetState();
  std::vector<SimState> continued;
  for (int t = 10; t < 20; ++t) {
    ASSERT_TRUE(env.Step(actions[t]).ok);
    continued.push_back(env.GetState());
  }
  // Restore into the same Env and into a fresh one.
  Env fresh(model);
  for (Env* e : {&env, &fresh}) {
    e->SetState(saved);
    const SimState restored = e->GetState();
    EXPECT_EQ(restored.qpos, saved.qpos);
    EXPECT_EQ(restored.qvel, saved.qvel);
    EXPECT_EQ(restored.ctrl, saved.ctrl);
    EXPECT_EQ(restored.qacc_warmstart, saved.qacc_warmstart);
    EXPECT_EQ(restored.time, saved.time);
    EXPECT_EQ(restored.controller, saved.controller);
    for (int t = 10; t < 20; ++t) {
      ASSERT_TRUE(e->Step(actions[t]).ok);
      ASSERT_EQ(e->GetState(), continued[t - 10]) << "step " << t;
    }
  }
  EXPECT_DOUBLE_EQ(saved.time, 10 * 25 * 0.002);
}

TEST_F(StateTest, CopiedEnvContinuesIdenticallyAndIndependently) {
  auto model = Scene(Arena::kTabletop, {Cube()});
  Env env(model);
  const auto actions = RandomActions(10, 3);
  for (int t = 0; t < 5; ++t) ASSERT_TRUE(env.Step(actions[t]).ok);
  Env copy = env;
  EXPECT_EQ(copy.GetState(), env.GetState());
  for (int t = 5; t < 10; ++t) {
    ASSERT_TRUE(env.Step(actions[t]).ok);
    ASSERT_TRUE(copy.Step(actions[t]).ok);
  }
  EXPECT_EQ(copy.GetState(), env.GetState());
  ASSERT_TRUE(copy.Step(actions[0]).ok);
  EXPECT_NE(copy.GetState(), env.GetState());
  Env assigned(model);
  assigned = env;
  EXPECT_EQ(assigned.GetState(), env.GetState());
}

TEST_F(StateTest, ResetRejectsStatesOfTheWrongSize) {
  Env env(Scene());
  SimState s = env.DefaultState();
  s.qpos.pop_back();
  EXPECT_THROW(env.Reset(s), Error);
  s = env.DefaultState();
  s.qvel.push_back(0);
  EXPECT_THROW(env.Reset(s), Error);
  EXPECT_FALSE(env.failed());
}

TEST_F(StateTest, DefaultStateIsTheStartPoseWithGripperOpen) {
  Env env(Scene());
  const Observation obs = env.Observe(false);
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(obs.joint_pos[i], kRobotStartJoints[i]);
  EXPECT_DOUBLE_EQ(obs.proprio[6], 0.04);
  EXPECT_DOUBLE_EQ(obs.proprio[7], -0.04);
  // robosuite quat2axisangle of the hand: a ~pi rotation about x (sign convention may flip).
  EXPECT_NEAR(std::abs(obs.proprio[3]), 3.14, 0.01);
  EXPECT_NEAR(std::abs(obs.proprio[5]), 0.09, 0.01);
}

}  // namespace
}  // namespace foresight::sim
