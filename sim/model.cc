#include "sim/model.h"

#include <cstring>
#include <fstream>
#include <memory>

#include "core/error.h"
#include "sim/mujoco_errors.h"
#include "sim/robot_xml.h"
#include "sim/scene_xml.h"

namespace foresight::sim {
namespace {

constexpr int kErrorLen = 1024;

std::string TrimTrailingNewlines(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

std::shared_ptr<const Model> Model::FromXmlString(const std::string& xml,
                                                  const std::string& source_name) {
  InstallMujocoHandlers();
  // mjVFS holds 2000 fixed-size names (~2 MB): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kVfsName = "foresight_scene.xml";
  FS_CHECK(mj_makeEmptyFileVFS(vfs.get(), kVfsName, static_cast<int>(xml.size())) == 0, source_name,
           ": cannot create the in-memory MJCF file");
  const int index = mj_findFileVFS(vfs.get(), kVfsName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[kErrorLen] = "";
  mjModel* m = mj_loadXML(kVfsName, vfs.get(), error, kErrorLen);
  mj_deleteVFS(vfs.get());
  FS_CHECK(m != nullptr, source_name,
           ": MuJoCo could not load the MJCF: ", TrimTrailingNewlines(error));
  return std::shared_ptr<const Model>(new Model(m, source_name));
}

std::shared_ptr<const Model> Model::FromFile(const std::string& path) {
  InstallMujocoHandlers();
  FS_CHECK(std::ifstream(path).good(), path, ": MJCF file not found or unreadable");
  char error[kErrorLen] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, kErrorLen);
  FS_CHECK(m != nullptr, path, ": MuJoCo could not load the MJCF: ", TrimTrailingNewlines(error));
  return std::shared_ptr<const Model>(new Model(m, path));
}

Model::Model(mjModel* model, std::string source_name)
    : model_(model), source_name_(std::move(source_name)) {
  const mjModel* m = model_.get();
  for (int i = 0; i < RobotNames::kArmDof; ++i) {
    const int j = RequireId(mjOBJ_JOINT, RobotNames::kArmJoints[i]);
    robot_.arm_joints[i] = j;
    robot_.arm_qpos_adr[i] = m->jnt_qposadr[j];
    robot_.arm_dof_adr[i] = m->jnt_dofadr[j];
    robot_.arm_actuators[i] = RequireId(mjOBJ_ACTUATOR, RobotNames::kArmActuators[i]);
  }
  const char* fingers[2] = {RobotNames::kFingerJoint1, RobotNames::kFingerJoint2};
  const char* finger_act[2] = {RobotNames::kFingerActuator1, RobotNames::kFingerActuator2};
  for (int i = 0; i < 2; ++i) {
    const int j = RequireId(mjOBJ_JOINT, fingers[i]);
    robot_.finger_joints[i] = j;
    robot_.finger_qpos_adr[i] = m->jnt_qposadr[j];
    robot_.finger_dof_adr[i] = m->jnt_dofadr[j];
    robot_.finger_actuators[i] = RequireId(mjOBJ_ACTUATOR, finger_act[i]);
  }
  robot_.hand_body = RequireId(mjOBJ_BODY, RobotNames::kHand);
  robot_.grip_site = RequireId(mjOBJ_SITE, RobotNames::kGripSite);
  robot_.eye_in_hand_camera = RequireId(mjOBJ_CAMERA, RobotNames::kEyeInHandCamera);
  robot_.agentview_camera = Id(mjOBJ_CAMERA, kAgentviewCamera);
}

int Model::Id(mjtObj type, const std::string& name) const {
  return mj_name2id(model_.get(), type, name.c_str());
}

int Model::RequireId(mjtObj type, const std::string& name) const {
  const int id = Id(type, name);
  FS_CHECK(id >= 0, source_name_, ": the model has no ", mju_type2Str(type), " named '", name, "'");
  return id;
}

}  // namespace foresight::sim
