// Gripper: robosuite's sign integration at 0.01 per substep gives a full swing in 8 steps.
#include <gtest/gtest.h>

#include "sim/robot_xml.h"
#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using testing::SimTest;

class GripperTest : public SimTest {};

Action Grip(double g) { return {0, 0, 0, 0, 0, 0, g}; }

TEST_F(GripperTest, CommandIntegratesAtQuarterPerStep) {
  Env env(Scene());
  EXPECT_DOUBLE_EQ(env.controller_state().gripper_command, -1.0);
  for (int t = 1; t <= 8; ++t) {
    ASSERT_TRUE(env.Step(Grip(0.3)).ok);  // only the sign matters
    EXPECT_NEAR(env.controller_state().gripper_command, -1.0 + 0.25 * t, 1e-9) << "step " << t;
  }
  ASSERT_TRUE(env.Step(Grip(1)).ok);
  EXPECT_DOUBLE_EQ(env.controller_state().gripper_command, 1.0);  // clipped
  ASSERT_TRUE(env.Step(Grip(0)).ok);                              // zero: no change
  EXPECT_DOUBLE_EQ(env.controller_state().gripper_command, 1.0);
}

// Fingers follow the command: closed (< 2 mm) within 8 + 3 steps and not before step 6; then
// open again (> 38 mm) within 11 steps. Fingers move symmetrically.
TEST_F(GripperTest, FullSwingTakesAboutEightSteps) {
  Env env(Scene());
  const int f1 = env.model().robot().finger_qpos_adr[0];
  const int f2 = env.model().robot().finger_qpos_adr[1];
  EXPECT_NEAR(env.data()->qpos[f1], kFingerOpenM, 1e-9);
  int closed_at = -1;
  for (int t = 1; t <= 15 && closed_at < 0; ++t) {
    ASSERT_TRUE(env.Step(Grip(1)).ok);
    EXPECT_NEAR(env.data()->qpos[f1], -env.data()->qpos[f2], 1e-4);
    if (env.data()->qpos[f1] < 0.002) closed_at = t;
  }
  EXPECT_GE(closed_at, 6);
  EXPECT_LE(closed_at, 11);
  int open_at = -1;
  for (int t = 1; t <= 15 && open_at < 0; ++t) {
    ASSERT_TRUE(env.Step(Grip(-1)).ok);
    if (env.data()->qpos[f1] > 0.038) open_at = t;
  }
  EXPECT_GE(open_at, 6);
  EXPECT_LE(open_at, 11);
  const Observation obs = env.Observe(false);
  EXPECT_NEAR(obs.proprio[6], env.data()->qpos[f1], 0);
  EXPECT_NEAR(obs.proprio[7], env.data()->qpos[f2], 0);
}

// A grasped 4 cm cube is held while the arm lifts (pads have enough friction).
TEST_F(GripperTest, HoldsALiftedCube) {
  const ArenaInfo info = GetArenaInfo(Arena::kTabletop);
  XmlFragment cube;
  cube.worldbody =
      "<body name=\"cube\" pos=\"-0.2085 0 0.9\"><freejoint name=\"cube/joint\"/>"
      "<geom type=\"box\" size=\"0.02 0.02 0.02\" pos=\"0 0 0.02\" density=\"400\""
      " friction=\"0.95 0.3 0.1\"/></body>\n";
  auto model = Scene(Arena::kTabletop, {cube});
  Env env(model);
  const int body = model->RequireId(mjOBJ_BODY, "cube");
  auto move_to = [&](double z, double g, int steps) {
    for (int t = 0; t < steps; ++t) {
      const Observation obs = env.Observe(false);
      Action a{};
      a[0] = std::clamp((-0.2085 - obs.proprio[0]) / 0.05, -1.0, 1.0);
      a[1] = std::clamp(-obs.proprio[1] / 0.05, -1.0, 1.0);
      a[2] = std::clamp((z - obs.proprio[2]) / 0.05 * 0.6, -1.0, 1.0);
      a[6] = g;
      ASSERT_TRUE(env.Step(a).ok);
    }
  };
  move_to(info.support_top_z + 0.02, -1, 40);
  move_to(info.support_top_z + 0.02, 1, 12);
  move_to(info.support_top_z + 0.22, 1, 30);
  EXPECT_GT(env.data()->xpos[3 * body + 2], info.support_top_z + 0.15);
}

}  // namespace
}  // namespace foresight::sim
