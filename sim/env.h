// sim::Env: one episode's mutable state (mjData + controller) over a shared read-only Model.
//
// Typical use:
//   auto model = Model::FromXmlString(ComposeSceneXml(opts, fragments), "task name");
//   Env env(model);
//   env.Reset(stored_initial_state);            // or env.Reset(env.DefaultState())
//   for (...) { Observation obs = env.Observe(/*render_images=*/true);
//               StepResult r = env.Step(action); if (!r.ok) break; }
// Step applies one 20 Hz control step: 25 physics substeps of 0.002 s under the OSC (see
// osc_controller.h). Determinism: the same state and actions give bitwise-identical qpos/qvel
// and images. Copying an Env copies the physics and controller state and shares the Model; the
// copy renders with its own GL context, created lazily on the first Observe(true) by the thread
// that calls it (so copies may run on other threads).
#ifndef FORESIGHT_SIM_ENV_H_
#define FORESIGHT_SIM_ENV_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "core/types.h"
#include "sim/model.h"
#include "sim/osc_controller.h"
#include "sim/renderer.h"
#include "sim/sim_state.h"

namespace foresight::sim {

struct EnvOptions {
  int image_width = 224;                               // px, both cameras
  int image_height = 224;                              // px
  RenderBackendKind backend = DefaultRenderBackend();  // FORESIGHT_GL, default osmesa
  OscConfig osc;
  int substeps = 25;  // physics steps per control step (20 Hz at 0.002 s)
};

struct StepResult {
  bool ok = true;              // false: physics diverged or MuJoCo failed; the episode is over
  std::string failure_reason;  // why, when !ok
};

class Env {
 public:
  explicit Env(std::shared_ptr<const Model> model, EnvOptions options = {});
  ~Env();
  Env(const Env& other);
  Env& operator=(const Env& other);

  // The model's default configuration (qpos0: objects where the XML puts them) with the arm in
  // the start pose (kRobotStartJoints), fingers fully open, gripper command -1, zero velocity.
  SimState DefaultState() const;

  // Starts an episode from `state` (sizes must match the model; throws Error otherwise) and
  // runs mj_forward so observations are valid. Clears any failure.
  void Reset(const SimState& state);

  // One control step. After a failure every further Step returns the same failure until Reset.
  StepResult Step(const Action& action);

  // Proprio (grip-site pos, hand axis-angle, finger qpos), joint angles, and, when
  // render_images, both camera images (else the images are left empty).
  Observation Observe(bool render_images);

  SimState GetState() const;
  // Restores a state captured by GetState (same as Reset).
  void SetState(const SimState& state) { Reset(state); }

  const Model& model() const { return *model_; }
  const std::shared_ptr<const Model>& shared_model() const { return model_; }
  const EnvOptions& options() const { return options_; }
  const mjData* data() const { return data_; }
  // Direct access for scene code (e.g. task predicates, placing objects). Call mj_forward after
  // editing qpos by hand.
  mjData* mutable_data() { return data_; }
  const ControllerState& controller_state() const { return controller_state_; }
  bool failed() const { return failed_; }
  const std::string& failure_reason() const { return failure_reason_; }
  // The Env's renderer (created on first use by the calling thread).
  Renderer& renderer();

 private:
  // Returns "" when qpos/qvel/qacc are finite and MuJoCo raised no warning.
  std::string CheckHealth() const;

  std::shared_ptr<const Model> model_;
  EnvOptions options_;
  mjData* data_ = nullptr;
  OscController controller_;
  ControllerState controller_state_;
  std::unique_ptr<Renderer> renderer_;
  bool failed_ = false;
  std::string failure_reason_;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_ENV_H_
