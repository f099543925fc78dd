// sim::Model: the read-only scene description (MuJoCo's mjModel) plus cached element ids.
//
// A Model is immutable after construction and may be shared by many Env instances on many
// threads (hold it through std::shared_ptr<const Model>). Look up other elements with
// Id(mjOBJ_BODY, "akita_black_bowl_1/main") (returns -1 if absent) or RequireId (throws Error
// naming the element). Joint qpos/dof addresses: raw()->jnt_qposadr[id], raw()->jnt_dofadr[id].
#ifndef FORESIGHT_SIM_MODEL_H_
#define FORESIGHT_SIM_MODEL_H_

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

namespace foresight::sim {

// Ids of the robot's elements in a composed scene (see robot_xml.h for the names).
struct RobotIds {
  std::array<int, 7> arm_joints{};     // joint ids
  std::array<int, 7> arm_qpos_adr{};   // qpos addresses of the arm joints
  std::array<int, 7> arm_dof_adr{};    // dof (qvel) addresses of the arm joints
  std::array<int, 7> arm_actuators{};  // motor actuator ids
  std::array<int, 2> finger_joints{};
  std::array<int, 2> finger_qpos_adr{};
  std::array<int, 2> finger_dof_adr{};
  std::array<int, 2> finger_actuators{};  // position actuators
  int hand_body = -1;
  int grip_site = -1;
  int agentview_camera = -1;
  int eye_in_hand_camera = -1;
};

class Model {
 public:
  // Compiles MJCF text. `source_name` names the text in error messages (e.g. the task name).
  // Throws Error("<source_name>: <MuJoCo's message>") on malformed MJCF.
  static std::shared_ptr<const Model> FromXmlString(const std::string& xml,
                                                    const std::string& source_name = "<xml>");
  // Loads an MJCF file; throws Error naming the file (missing, unreadable or malformed).
  static std::shared_ptr<const Model> FromFile(const std::string& path);

  const mjModel* raw() const { return model_.get(); }
  const std::string& source_name() const { return source_name_; }

  // Robot ids, cached at construction; Throws at construction if the robot is absent.
  const RobotIds& robot() const { return robot_; }

  // Id of a named element, or -1 when absent.
  int Id(mjtObj type, const std::string& name) const;
  // Id of a named element; throws Error naming the element and the model when absent.
  int RequireId(mjtObj type, const std::string& name) const;

  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

 private:
  struct MjModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  Model(mjModel* model, std::string source_name);

  std::unique_ptr<mjModel, MjModelDeleter> model_;
  std::string source_name_;
  RobotIds robot_;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_MODEL_H_
