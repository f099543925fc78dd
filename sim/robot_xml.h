// The Panda-like robot (7-DoF arm + parallel-jaw gripper) as MJCF text.
//
// Written from Franka's public kinematics (modified DH: d1 0.333, d3 0.316, a4 0.0825,
// a5 -0.0825, d5 0.384, a7 0.088), joint limits and approximate link masses. Every name carries
// the "robot0/" prefix. Named elements other code may look up (see RobotNames below):
//   joints   robot0/joint1..7 (arm, hinge), robot0/finger_joint1 (0..0.04 m),
//            robot0/finger_joint2 (-0.04..0 m)
//   actuators robot0/torque_j1..7 (motors, N m), robot0/gripper_finger1/2 (position, m)
//   bodies   robot0/base, robot0/link1..7, robot0/hand, robot0/left_finger, robot0/right_finger
//   sites    robot0/grip_site (0.097 m beyond the hand, = robosuite's eef site)
//   cameras  robot0/eye_in_hand (on the hand; looks along hand +z, image-up = hand +x)
#ifndef FORESIGHT_SIM_ROBOT_XML_H_
#define FORESIGHT_SIM_ROBOT_XML_H_

#include <array>
#include <string>

namespace foresight::sim {

// Names of the robot's MJCF elements, shared by the XML writer and the id lookups.
struct RobotNames {
  static constexpr int kArmDof = 7;
  static const char* const kArmJoints[kArmDof];
  static const char* const kArmActuators[kArmDof];
  static constexpr const char* kFingerJoint1 = "robot0/finger_joint1";
  static constexpr const char* kFingerJoint2 = "robot0/finger_joint2";
  static constexpr const char* kFingerActuator1 = "robot0/gripper_finger1";
  static constexpr const char* kFingerActuator2 = "robot0/gripper_finger2";
  static constexpr const char* kBase = "robot0/base";
  static constexpr const char* kHand = "robot0/hand";
  static constexpr const char* kLeftFinger = "robot0/left_finger";
  static constexpr const char* kRightFinger = "robot0/right_finger";
  static constexpr const char* kGripSite = "robot0/grip_site";
  static constexpr const char* kEyeInHandCamera = "robot0/eye_in_hand";
};

// The nominal start pose, rad (libero-spec.md section 3.1).
inline constexpr std::array<double, 7> kRobotStartJoints = {
    0.0, -0.161037389, 0.0, -2.44459747, 0.0, 2.22675220, 0.78539816339744831};
// Finger travel per finger, m: 0 closed, 0.04 fully open.
inline constexpr double kFingerOpenM = 0.04;

// MJCF pieces of the robot, to be placed into the named sections of a scene.
struct RobotXml {
  std::string defaults;   // children of <default>
  std::string worldbody;  // children of <worldbody>: optional pedestal + the arm
  std::string contacts;   // children of <contact>
  std::string actuators;  // children of <actuator>
};

// The robot with its base (link0) at `base_pos` (world, m), facing +x. When `with_mount` is true
// a static pedestal is drawn from the floor up to the base (it also collides with objects).
RobotXml MakeRobotXml(const std::array<double, 3>& base_pos, bool with_mount);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_ROBOT_XML_H_
