// OSC_POSE tracking: a 5 cm step and a 0.3 rad rotation settle fast and without oscillation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "sim_test_util.h"

namespace foresight::sim {
namespace {

using testing::SimTest;

class ControllerTest : public SimTest {};

Eigen::Vector3d GripPos(const Env& env) {
  const mjtNum* p = env.data()->site_xpos + 3 * env.model().robot().grip_site;
  return {p[0], p[1], p[2]};
}

Eigen::Matrix3d GripRot(const Env& env) {
  const mjtNum* r = env.data()->site_xmat + 9 * env.model().robot().grip_site;
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return m;
}

// Commands a fixed world target each step: with the goal re-anchored to the current pose,
// a = (target - p) / 0.05 makes the OSC goal equal the target exactly (|a| <= 1).
Action TowardTarget(const Env& env, const Eigen::Vector3d& target) {
  const Eigen::Vector3d a = (target - GripPos(env)) / 0.05;
  return {std::clamp(a.x(), -1.0, 1.0),
          std::clamp(a.y(), -1.0, 1.0),
          std::clamp(a.z(), -1.0, 1.0),
          0,
          0,
          0,
          -1};
}

// Tolerances: within 2 mm after 1 s (20 steps) and for the rest of the 2 s; overshoot below
// 4 mm (8% of the step; the x axis, which reconfigures the elbow most, overshoots ~3 mm); the
// error crosses the +-0.5 mm band at most once (a single overshoot, no ringing); under 0.5 mm
// at 2 s.
TEST_F(ControllerTest, TracksFiveCentimetreStepsWithoutOscillation) {
  auto model = Scene();
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      SCOPED_TRACE(::testing::Message() << "axis " << axis << " sign " << sign);
      Env env(model);
      const Eigen::Vector3d start = GripPos(env);
      const Eigen::Matrix3d r0 = GripRot(env);
      Eigen::Vector3d target = start;
      target[axis] += sign * 0.05;
      double overshoot = 0;
      int crossings = 0;
      int side = 1;  // +1: error has the sign of the step, -1: overshot
      double max_err_after_1s = 0;
      for (int t = 0; t < 40; ++t) {
        ASSERT_TRUE(env.Step(TowardTarget(env, target)).ok);
        const Eigen::Vector3d p = GripPos(env);
        const double err = (target[axis] - p[axis]) * sign;
        overshoot = std::max(overshoot, -err);
        if (side > 0 && err < -5e-4) side = -1, ++crossings;
        if (side < 0 && err > 5e-4) side = 1, ++crossings;
        if (t >= 19) max_err_after_1s = std::max(max_err_after_1s, (target - p).norm());
      }
      EXPECT_LT(max_err_after_1s, 2e-3);
      EXPECT_LT((target - GripPos(env)).norm(), 5e-4);
      EXPECT_LT(overshoot, 4e-3);
      EXPECT_LE(crossings, 1);
      // Orientation holds while translating.
      EXPECT_LT(Eigen::AngleAxisd(GripRot(env) * r0.transpose()).angle(), 0.02);
    }
  }
}

// A single unit action is a 5 cm goal that is re-anchored next step: the hand moves toward it
// but (finite stiffness, 50 ms) far less than 5 cm, as in robosuite. A critically damped
// kp = 150 axis starting at rest covers 1 - (1 + w t) exp(-w t) = 12.7% of the step in 50 ms
// (w = sqrt(150)), i.e. ~6.4 mm.
TEST_F(ControllerTest, OneUnitActionMovesTowardButShortOfFiveCentimetres) {
  Env env(Scene());
  const Eigen::Vector3d start = GripPos(env);
  ASSERT_TRUE(env.Step({0, 0, 1, 0, 0, 0, -1}).ok);
  const double dz = GripPos(env).z() - start.z();
  EXPECT_GT(dz, 0.0045);
  EXPECT_LT(dz, 0.0085);
}

TEST_F(ControllerTest, ZeroActionHoldsThePose) {
  Env env(Scene());
  const Eigen::Vector3d start = GripPos(env);
  const Eigen::Matrix3d r0 = GripRot(env);
  for (int t = 0; t < 40; ++t) ASSERT_TRUE(env.Step(NoOpAction()).ok);
  EXPECT_LT((GripPos(env) - start).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(GripRot(env) * r0.transpose()).angle(), 5e-3);
}

TEST_F(ControllerTest, TracksRotationAboutWorldZ) {
  Env env(Scene());
  const Eigen::Vector3d start = GripPos(env);
  const Eigen::Matrix3d target =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() * GripRot(env);
  for (int t = 0; t < 30; ++t) {
    const Eigen::AngleAxisd err(target * GripRot(env).transpose());
    const Eigen::Vector3d rot = err.angle() * err.axis() / 0.5;
    Action a = TowardTarget(env, start);
    for (int i = 0; i < 3; ++i) a[3 + i] = std::clamp(rot[i], -1.0, 1.0);
    ASSERT_TRUE(env.Step(a).ok);
  }
  EXPECT_LT(Eigen::AngleAxisd(target * GripRot(env).transpose()).angle(), 0.01);
  EXPECT_LT((GripPos(env) - start).norm(), 3e-3);
}

TEST_F(ControllerTest, ActionsAreClippedToUnitRange) {
  auto model = Scene();
  Env a(model), b(model);
  ASSERT_TRUE(a.Step({5, 0, 0, 0, 0, 0, -1}).ok);
  ASSERT_TRUE(b.Step({1, 0, 0, 0, 0, 0, -1}).ok);
  EXPECT_EQ(a.GetState(), b.GetState());
}

}  // namespace
}  // namespace foresight::sim
