// Operational-space pose controller (robosuite OSC_POSE as LIBERO configures it) and the
// robosuite PandaGripper command integrator.
//
// Per control step (20 Hz) SetGoal() re-anchors the goal to the current grip-site pose:
//   goal_pos = p + 0.05 * clip(a[0:3]),  goal_R = R(0.5 * clip(a[3:6])) * R_current.
// Per physics substep (500 Hz) ComputeTorques() writes, for the 7 arm joints,
//   tau = Jp^T Lp (kp e_p - kd v) + Jr^T Lr (kp e_r - kd w) + N^T M (kp_j (q0 - q) - kd_j qd)
//         + qfrc_bias
// with kp 150, kd = 2 sqrt(kp) (critical), Lp / Lr the decoupled position / orientation
// operational-space inertias, N = I - Jbar J the dynamically consistent null-space projector and
// q0 the posture target (robosuite: joint kp 10, kd 2 sqrt(10)). Jacobians come from
// mj_jacSite at the grip site, the mass matrix from mj_fullM (arm block).
#ifndef FORESIGHT_SIM_OSC_CONTROLLER_H_
#define FORESIGHT_SIM_OSC_CONTROLLER_H_

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "core/types.h"
#include "sim/model.h"
#include "sim/robot_xml.h"

namespace foresight::sim {

// Controller gains and scales (defaults = robosuite osc_pose.json as used by LIBERO).
struct OscConfig {
  double kp = 150.0;            // task-space stiffness, 1/s^2 (same for pos and ori)
  double damping_ratio = 1.0;   // kd = 2 sqrt(kp) * damping_ratio
  double pos_scale_m = 0.05;    // |action| = 1 -> 5 cm position delta per control step
  double rot_scale_rad = 0.5;   // |action| = 1 -> 0.5 rad rotation delta per control step
  double null_kp = 10.0;        // posture stiffness in the null space, 1/s^2
  double gripper_speed = 0.01;  // normalised gripper command change per substep
};

// Controller state that must be saved with the physics state to resume a rollout exactly.
struct ControllerState {
  // Normalised gripper closure in [-1, 1]: -1 fully open, +1 fully closed (robosuite's
  // current_action, sign-integrated by gripper_speed per substep).
  double gripper_command = -1.0;
  // Joint posture the null-space torque pulls toward, rad. robosuite uses the joint
  // configuration at env.reset(), which in LIBERO is the nominal start pose.
  std::array<double, 7> posture_target = kRobotStartJoints;
  bool operator==(const ControllerState& o) const {
    return gripper_command == o.gripper_command && posture_target == o.posture_target;
  }
};

class OscController {
 public:
  OscController(const Model& model, OscConfig config = {});

  // Sets the pose goal from the arm part of `action` (clipped to [-1, 1]) relative to the
  // current grip-site pose in `d` (kinematics must be current, e.g. after mj_forward/mj_step).
  void SetGoal(const mjData* d, const Action& action);

  // Computes arm torques and finger targets for one substep and writes them into d->ctrl;
  // advances the gripper integrator by gripper_speed * sign(gripper_action) (clipped to [-1,1]).
  // Needs current kinematics, qM and qfrc_bias (true after mj_step / mj_forward).
  void ComputeAndApply(mjData* d, double gripper_action, ControllerState* state);

  // Finger position targets (m) for a normalised gripper command.
  static std::array<double, 2> FingerTargets(double gripper_command);

  const OscConfig& config() const { return config_; }
  const Eigen::Vector3d& goal_pos() const { return goal_pos_; }
  const Eigen::Matrix3d& goal_rot() const { return goal_rot_; }

 private:
  const Model* model_;
  OscConfig config_;
  Eigen::Vector3d goal_pos_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d goal_rot_ = Eigen::Matrix3d::Identity();
  // Scratch buffers sized to the model.
  std::vector<mjtNum> jacp_, jacr_, full_m_;
};

// robosuite's quat2axisangle on a MuJoCo (w, x, y, z) quaternion: angle = 2 acos(w) with w
// clipped to [-1, 1], axis = xyz / sqrt(1 - w^2); returns zeros when sqrt(1 - w^2) ~ 0.
std::array<double, 3> QuatToAxisAngle(const mjtNum quat_wxyz[4]);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_OSC_CONTROLLER_H_
