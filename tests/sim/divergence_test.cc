// Divergence handling: an unstable model ends the episode with a reason, nothing crashes, and
// Reset recovers.
#include <gtest/gtest.h>

#include <limits>

#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using testing::SimTest;

class DivergenceTest : public SimTest {};

// A tiny sphere on a stiff torsion spring about its own vertical axis (omega ~ 5e5 rad/s):
// the explicit spring force at 2 ms blows up within one step once displaced, while the
// undisplaced sphere (no gravity torque about that axis) stays exactly at rest.
XmlFragment StiffSpring() {
  XmlFragment f;
  f.worldbody =
      "<body name=\"bead\" pos=\"0.3 0.3 1.2\">"
      "<joint name=\"bead/slide\" type=\"hinge\" axis=\"0 0 1\" stiffness=\"1e3\"/>"
      "<geom type=\"sphere\" size=\"0.01\" mass=\"1e-4\" contype=\"0\" conaffinity=\"0\"/>"
      "</body>\n";
  return f;
}

TEST_F(DivergenceTest, UnstableModelEndsEpisodeWithReason) {
  ExpectMujocoWarnings();  // MuJoCo reports the bad acceleration through its warning handler
  auto model = Scene(Arena::kTabletop, {StiffSpring()});
  Env env(model);
  SimState s = env.DefaultState();
  const int j = model->RequireId(mjOBJ_JOINT, "bead/slide");
  s.qpos[model->raw()->jnt_qposadr[j]] = 0.1;
  env.Reset(s);
  StepResult r;
  int t = 0;
  for (; t < 5 && r.ok; ++t) r = env.Step(NoOpAction());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(t, 1) << "divergence should be caught in the first control step";
  EXPECT_FALSE(r.failure_reason.empty());
  EXPECT_TRUE(env.failed());
  // Further steps keep failing with the same reason instead of integrating garbage.
  const StepResult again = env.Step(NoOpAction());
  EXPECT_FALSE(again.ok);
  EXPECT_EQ(again.failure_reason, r.failure_reason);
  // Observing a failed env is safe.
  (void)env.Observe(false);
  // Reset to a calm state recovers.
  env.Reset(env.DefaultState());
  EXPECT_FALSE(env.failed());
  EXPECT_TRUE(env.Step(NoOpAction()).ok);
}

TEST_F(DivergenceTest, NonFiniteActionFailsCleanly) {
  Env env(Scene());
  Action a = NoOpAction();
  a[2] = std::numeric_limits<double>::quiet_NaN();
  const StepResult r = env.Step(a);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure_reason.find("action"), std::string::npos);
}

TEST_F(DivergenceTest, NonFiniteStateFailsOnFirstStep) {
  ExpectMujocoWarnings();
  Env env(Scene());
  SimState s = env.DefaultState();
  s.qvel[0] = std::numeric_limits<double>::infinity();
  env.Reset(s);
  const StepResult r = env.Step(NoOpAction());
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failure_reason.empty());
}

}  // namespace
}  // namespace foresight::sim
