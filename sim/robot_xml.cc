#include "sim/robot_xml.h"

#include <sstream>

namespace foresight::sim {

const char* const RobotNames::kArmJoints[RobotNames::kArmDof] = {
    "robot0/joint1", "robot0/joint2", "robot0/joint3", "robot0/joint4",
    "robot0/joint5", "robot0/joint6", "robot0/joint7"};
const char* const RobotNames::kArmActuators[RobotNames::kArmDof] = {
    "robot0/torque_j1", "robot0/torque_j2", "robot0/torque_j3", "robot0/torque_j4",
    "robot0/torque_j5", "robot0/torque_j6", "robot0/torque_j7"};

namespace {

// Arm geoms use contype 2 / conaffinity 1: they touch the world and objects (contype 1) but never
// each other, so coarse link capsules cannot create self-contacts. Joint damping follows LIBERO
// (0.1 for joints 1-5, 0.01 for 6-7); a small armature keeps the 500 Hz torque loop well
// conditioned. Defaults sit in a class so they never reach objects' freejoints.
constexpr const char* kDefaults = R"(
    <default class="robot0/arm">
      <joint type="hinge" axis="0 0 1" armature="0.1" damping="0.1"/>
      <geom type="capsule" contype="2" conaffinity="1" group="1" rgba="0.95 0.95 0.95 1"
            density="0" friction="1 0.005 0.0001"/>
      <default class="robot0/dark">
        <geom rgba="0.25 0.25 0.27 1"/>
      </default>
      <default class="robot0/finger">
        <joint type="slide" axis="0 1 0" damping="100" armature="1"/>
        <geom type="box" rgba="0.3 0.3 0.32 1"/>
      </default>
      <default class="robot0/pad">
        <geom type="box" condim="4" friction="1.2 0.02 0.0005" solref="0.01 1"
              rgba="0.08 0.08 0.08 1"/>
      </default>
    </default>
)";

// Link frames follow Franka's modified-DH convention (as in MuJoCo Menagerie's panda): every
// joint rotates about its body's z axis. Inertial values are Franka's published estimates,
// rounded, as principal moments.
constexpr const char* kArmBody = R"(
        <inertial pos="-0.041 0 0.05" mass="0.63" diaginertia="0.0032 0.0030 0.0028"/>
        <geom class="robot0/dark" name="robot0/base_geom" type="cylinder" size="0.07 0.07"
              pos="0 0 0.07"/>
        <body name="robot0/link1" pos="0 0 0.333">
          <inertial pos="0.0039 0.0021 -0.0476" mass="4.97" diaginertia="0.70 0.70 0.0091"/>
          <joint name="robot0/joint1" range="-2.8973 2.8973"/>
          <geom fromto="0 0 -0.19 0 0 -0.01" size="0.06"/>
          <body name="robot0/link2" quat="0.70710678 -0.70710678 0 0">
            <inertial pos="-0.0031 -0.0287 0.0035" mass="0.65"
                      diaginertia="0.0080 0.0281 0.0260"/>
            <joint name="robot0/joint2" range="-1.7628 1.7628"/>
            <geom class="robot0/dark" fromto="0 0 -0.07 0 0 0.07" size="0.06"/>
            <geom fromto="0 -0.02 0 0 -0.21 0" size="0.06"/>
            <body name="robot0/link3" pos="0 -0.316 0" quat="0.70710678 0.70710678 0 0">
              <inertial pos="0.0275 0.0393 -0.0665" mass="3.23"
                        diaginertia="0.0372 0.0362 0.0108"/>
              <joint name="robot0/joint3" range="-2.8973 2.8973"/>
              <geom fromto="0 0 -0.11 0 0 -0.02" size="0.055"/>
              <geom class="robot0/dark" fromto="0.0825 0 -0.06 0.0825 0 0.06" size="0.055"/>
              <body name="robot0/link4" pos="0.0825 0 0" quat="0.70710678 0.70710678 0 0">
                <inertial pos="-0.0532 0.1044 0.0275" mass="3.59"
                          diaginertia="0.0259 0.0196 0.0283"/>
                <joint name="robot0/joint4" range="-3.0718 -0.0698"/>
                <geom fromto="-0.02 0.02 0 -0.0825 0.1 0" size="0.055"/>
                <body name="robot0/link5" pos="-0.0825 0.384 0" quat="0.70710678 -0.70710678 0 0">
                  <inertial pos="-0.0120 0.0411 -0.0384" mass="1.23"
                            diaginertia="0.0355 0.0295 0.0086"/>
                  <joint name="robot0/joint5" range="-2.8973 2.8973"/>
                  <geom fromto="0 0 -0.27 0 0 -0.05" size="0.05"/>
                  <geom fromto="0 0.07 -0.05 0 0.07 -0.16" size="0.035"/>
                  <body name="robot0/link6" quat="0.70710678 0.70710678 0 0">
                    <inertial pos="0.0601 -0.0141 -0.0105" mass="1.67"
                              diaginertia="0.0020 0.0044 0.0054"/>
                    <joint name="robot0/joint6" range="-0.0175 3.7525" damping="0.01"/>
                    <geom class="robot0/dark" fromto="0 0 -0.05 0 0 0.03" size="0.05"/>
                    <geom fromto="0.02 0 0 0.088 0 0" size="0.045"/>
                    <body name="robot0/link7" pos="0.088 0 0" quat="0.70710678 0.70710678 0 0">
                      <inertial pos="0.0105 -0.0043 0.0616" mass="0.74"
                                diaginertia="0.0125 0.0100 0.0048"/>
                      <joint name="robot0/joint7" range="-2.8973 2.8973" damping="0.01"/>
                      <geom class="robot0/dark" fromto="0 0 -0.03 0 0 0.085" size="0.045"/>
                      <body name="robot0/hand" pos="0 0 0.1065"
                            quat="0.92387953 0 0 -0.38268343">
                        <inertial pos="-0.01 0 0.03" mass="0.73"
                                  diaginertia="0.0010 0.0025 0.0017"/>
                        <geom class="robot0/dark" name="robot0/hand_geom" type="box"
                              size="0.025 0.1 0.025" pos="0 0 0.03"/>
                        <site name="robot0/grip_site" pos="0 0 0.097" size="0.005"
                              rgba="1 0 0 0" group="3"/>
                        <camera name="robot0/eye_in_hand" pos="0.05 0 0"
                                quat="0 0.70710678 0.70710678 0" fovy="75"/>
                        <body name="robot0/left_finger" pos="0 0 0.0584">
                          <inertial pos="0 0.01 0.025" mass="0.05"
                                    diaginertia="2e-5 2e-5 1e-5"/>
                          <joint name="robot0/finger_joint1" class="robot0/finger"
                                 range="0 0.04"/>
                          <geom class="robot0/finger" size="0.01 0.005 0.026"
                                pos="0 0.013 0.024"/>
                          <geom class="robot0/pad" name="robot0/left_pad"
                                size="0.0085 0.004 0.0125" pos="0 0.004 0.037"/>
                        </body>
                        <body name="robot0/right_finger" pos="0 0 0.0584">
                          <inertial pos="0 -0.01 0.025" mass="0.05"
                                    diaginertia="2e-5 2e-5 1e-5"/>
                          <joint name="robot0/finger_joint2" class="robot0/finger"
                                 range="-0.04 0"/>
                          <geom class="robot0/finger" size="0.01 0.005 0.026"
                                pos="0 -0.013 0.024"/>
                          <geom class="robot0/pad" name="robot0/right_pad"
                                size="0.0085 0.004 0.0125" pos="0 -0.004 0.037"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
)";

// Franka torque limits: 87 N m (joints 1-4), 12 N m (5-7). The fingers are position servos
// (kp 1000 N/m, 20 N) as in robosuite's PandaGripper.
constexpr const char* kActuators = R"(
    <motor name="robot0/torque_j1" joint="robot0/joint1" ctrlrange="-87 87"/>
    <motor name="robot0/torque_j2" joint="robot0/joint2" ctrlrange="-87 87"/>
    <motor name="robot0/torque_j3" joint="robot0/joint3" ctrlrange="-87 87"/>
    <motor name="robot0/torque_j4" joint="robot0/joint4" ctrlrange="-87 87"/>
    <motor name="robot0/torque_j5" joint="robot0/joint5" ctrlrange="-12 12"/>
    <motor name="robot0/torque_j6" joint="robot0/joint6" ctrlrange="-12 12"/>
    <motor name="robot0/torque_j7" joint="robot0/joint7" ctrlrange="-12 12"/>
    <position name="robot0/gripper_finger1" joint="robot0/finger_joint1" kp="1000"
              ctrlrange="0 0.04" forcerange="-20 20"/>
    <position name="robot0/gripper_finger2" joint="robot0/finger_joint2" kp="1000"
              ctrlrange="-0.04 0" forcerange="-20 20"/>
)";

}  // namespace

RobotXml MakeRobotXml(const std::array<double, 3>& base_pos, bool with_mount) {
  RobotXml out;
  out.defaults = kDefaults;
  std::ostringstream wb;
  wb.precision(10);
  if (with_mount && base_pos[2] > 0.02) {
    // Static pedestal (robosuite's RethinkMount stand-in); part of the world body.
    const double h = base_pos[2];
    wb << "    <geom name=\"robot0/mount\" type=\"cylinder\" size=\"0.09 " << h / 2 << "\" pos=\""
       << base_pos[0] << " " << base_pos[1] << " " << h / 2 << "\" rgba=\"0.18 0.18 0.2 1\"/>\n";
    wb << "    <geom name=\"robot0/mount_foot\" type=\"cylinder\" size=\"0.16 0.02\" pos=\""
       << base_pos[0] << " " << base_pos[1] << " 0.02\" rgba=\"0.18 0.18 0.2 1\"/>\n";
  }
  wb << "    <body name=\"robot0/base\" childclass=\"robot0/arm\" pos=\"" << base_pos[0] << " "
     << base_pos[1] << " " << base_pos[2] << "\">" << kArmBody << "    </body>\n";
  out.worldbody = wb.str();
  // The base is welded to the world, so MuJoCo's parent filter does not cover base-link1.
  out.contacts = "    <exclude body1=\"robot0/base\" body2=\"robot0/link1\"/>\n";
  out.actuators = kActuators;
  return out;
}

}  // namespace foresight::sim
