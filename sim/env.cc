#include "sim/env.h"

#include <cmath>
#include <exception>

#include "core/error.h"
#include "sim/mujoco_errors.h"
#include "sim/robot_xml.h"
#include "sim/scene_xml.h"

namespace foresight::sim {
namespace {

bool AllFinite(const mjtNum* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

void CopyIn(const std::vector<double>& src, mjtNum* dst, int n, const char* field,
            const std::string& model_name) {
  FS_CHECK(static_cast<int>(src.size()) == n, model_name, ": SimState.", field, " has ", src.size(),
           " values, the model needs ", n);
  for (int i = 0; i < n; ++i) dst[i] = src[i];
}

std::vector<double> CopyOut(const mjtNum* src, int n) { return std::vector<double>(src, src + n); }

}  // namespace

Env::Env(std::shared_ptr<const Model> model, EnvOptions options)
    : model_(std::move(model)), options_(options), controller_(*model_, options_.osc) {
  InstallMujocoHandlers();
  FS_CHECK(options_.substeps > 0, "Env: substeps must be positive, got ", options_.substeps);
  data_ = mj_makeData(model_->raw());
  FS_CHECK(data_ != nullptr, model_->source_name(), ": mj_makeData failed");
  Reset(DefaultState());
}

Env::~Env() {
  renderer_.reset();
  if (data_ != nullptr) mj_deleteData(data_);
}

Env::Env(const Env& other)
    : model_(other.model_),
      options_(other.options_),
      controller_(other.controller_),
      controller_state_(other.controller_state_),
      failed_(other.failed_),
      failure_reason_(other.failure_reason_) {
  data_ = mj_makeData(model_->raw());
  FS_CHECK(data_ != nullptr, model_->source_name(), ": mj_makeData failed");
  mj_copyData(data_, model_->raw(), other.data_);
}

Env& Env::operator=(const Env& other) {
  if (this == &other) return *this;
  if (model_ != other.model_) {
    renderer_.reset();
    mj_deleteData(data_);
    model_ = other.model_;
    data_ = mj_makeData(model_->raw());
    FS_CHECK(data_ != nullptr, model_->source_name(), ": mj_makeData failed");
  }
  options_ = other.options_;
  controller_ = other.controller_;
  controller_state_ = other.controller_state_;
  failed_ = other.failed_;
  failure_reason_ = other.failure_reason_;
  mj_copyData(data_, model_->raw(), other.data_);
  if (renderer_ && (renderer_->width() != options_.image_width ||
                    renderer_->height() != options_.image_height)) {
    renderer_.reset();
  }
  return *this;
}

SimState Env::DefaultState() const {
  const mjModel* m = model_->raw();
  const RobotIds& ids = model_->robot();
  SimState s;
  s.time = 0;
  s.qpos = CopyOut(m->qpos0, m->nq);
  for (int i = 0; i < 7; ++i) s.qpos[ids.arm_qpos_adr[i]] = kRobotStartJoints[i];
  s.qpos[ids.finger_qpos_adr[0]] = kFingerOpenM;
  s.qpos[ids.finger_qpos_adr[1]] = -kFingerOpenM;
  s.qvel.assign(m->nv, 0.0);
  s.act.assign(m->na, 0.0);
  s.ctrl.assign(m->nu, 0.0);
  s.qacc_warmstart.assign(m->nv, 0.0);
  s.controller.gripper_command = -1.0;
  s.controller.posture_target = kRobotStartJoints;
  const auto fingers = OscController::FingerTargets(-1.0);
  s.ctrl[ids.finger_actuators[0]] = fingers[0];
  s.ctrl[ids.finger_actuators[1]] = fingers[1];
  return s;
}

void Env::Reset(const SimState& state) {
  const mjModel* m = model_->raw();
  const std::string& name = model_->source_name();
  FS_CHECK(std::isfinite(state.time), name, ": SimState.time is not finite");
  // Validate every size before touching mjData so a bad state leaves the Env unchanged.
  FS_CHECK(static_cast<int>(state.qpos.size()) == m->nq, name, ": SimState.qpos has ",
           state.qpos.size(), " values, the model needs ", m->nq);
  FS_CHECK(static_cast<int>(state.qvel.size()) == m->nv, name, ": SimState.qvel has ",
           state.qvel.size(), " values, the model needs ", m->nv);
  FS_CHECK(static_cast<int>(state.act.size()) == m->na, name, ": SimState.act has ",
           state.act.size(), " values, the model needs ", m->na);
  FS_CHECK(state.ctrl.empty() || static_cast<int>(state.ctrl.size()) == m->nu, name,
           ": SimState.ctrl has ", state.ctrl.size(), " values, the model needs ", m->nu,
           " (or none)");
  FS_CHECK(state.qacc_warmstart.empty() || static_cast<int>(state.qacc_warmstart.size()) == m->nv,
           name, ": SimState.qacc_warmstart has ", state.qacc_warmstart.size(),
           " values, the model needs ", m->nv, " (or none)");
  // mj_resetData also clears the warning counters and the stack left by an aborted step.
  mj_resetData(m, data_);
  data_->time = state.time;
  CopyIn(state.qpos, data_->qpos, m->nq, "qpos", name);
  CopyIn(state.qvel, data_->qvel, m->nv, "qvel", name);
  CopyIn(state.act, data_->act, m->na, "act", name);
  if (!state.ctrl.empty()) CopyIn(state.ctrl, data_->ctrl, m->nu, "ctrl", name);
  if (!state.qacc_warmstart.empty()) {
    CopyIn(state.qacc_warmstart, data_->qacc_warmstart, m->nv, "qacc_warmstart", name);
  }
  controller_state_ = state.controller;
  failed_ = false;
  failure_reason_.clear();
  try {
    mj_forward(m, data_);
  } catch (const Error& e) {
    failed_ = true;
    failure_reason_ = e.what();
  }
  // mj_forward's constraint solve rewrites the warm start; put back the saved one so the next
  // Step starts exactly where the saved trajectory would have.
  if (!state.qacc_warmstart.empty()) {
    CopyIn(state.qacc_warmstart, data_->qacc_warmstart, m->nv, "qacc_warmstart", name);
  }
}

SimState Env::GetState() const {
  const mjModel* m = model_->raw();
  SimState s;
  s.time = data_->time;
  s.qpos = CopyOut(data_->qpos, m->nq);
  s.qvel = CopyOut(data_->qvel, m->nv);
  s.act = CopyOut(data_->act, m->na);
  s.ctrl = CopyOut(data_->ctrl, m->nu);
  s.qacc_warmstart = CopyOut(data_->qacc_warmstart, m->nv);
  s.controller = controller_state_;
  return s;
}

std::string Env::CheckHealth() const {
  const mjModel* m = model_->raw();
  // Visual-scene overflow (mjWARN_VGEOMFULL) is a rendering matter, not a physics failure.
  for (int i = 0; i < mjNWARNING; ++i) {
    if (i == mjWARN_VGEOMFULL) continue;
    if (data_->warning[i].number > 0) {
      return StrCat("MuJoCo warning: ", mju_warningText(i, data_->warning[i].lastinfo), " (time ",
                    data_->time, " s)");
    }
  }
  if (!AllFinite(data_->qpos, m->nq)) return StrCat("non-finite qpos at time ", data_->time);
  if (!AllFinite(data_->qvel, m->nv)) return StrCat("non-finite qvel at time ", data_->time);
  if (!AllFinite(data_->qacc, m->nv)) return StrCat("non-finite qacc at time ", data_->time);
  return "";
}

StepResult Env::Step(const Action& action) {
  if (failed_) return {false, failure_reason_};
  for (double a : action) {
    if (!std::isfinite(a)) {
      failed_ = true;
      failure_reason_ = "non-finite action";
      return {false, failure_reason_};
    }
  }
  const mjModel* m = model_->raw();
  try {
    for (int k = 0; k < options_.substeps; ++k) {
      // mj_step1 brings kinematics, mass matrix and bias forces up to date for the current
      // state (robosuite calls sim.forward() before each controller update), then mj_step2
      // applies the new controls and integrates: together exactly one mj_step.
      mj_step1(m, data_);
      if (k == 0) controller_.SetGoal(data_, action);
      controller_.ComputeAndApply(data_, action[6], &controller_state_);
      mj_step2(m, data_);
      std::string problem = CheckHealth();
      if (!problem.empty()) {
        failed_ = true;
        failure_reason_ = std::move(problem);
        return {false, failure_reason_};
      }
    }
    // Leave derived quantities (poses, contacts) consistent with the new state for observers.
    mj_forward(m, data_);
    std::string problem = CheckHealth();
    if (!problem.empty()) {
      failed_ = true;
      failure_reason_ = std::move(problem);
      return {false, failure_reason_};
    }
  } catch (const Error& e) {
    failed_ = true;
    failure_reason_ = e.what();
    return {false, failure_reason_};
  }
  return {true, ""};
}

Renderer& Env::renderer() {
  if (!renderer_) {
    RenderOptions ro;
    ro.width = options_.image_width;
    ro.height = options_.image_height;
    ro.backend = options_.backend;
    renderer_ = std::make_unique<Renderer>(*model_, ro);
  }
  return *renderer_;
}

Observation Env::Observe(bool render_images) {
  const RobotIds& ids = model_->robot();
  Observation obs;
  const mjtNum* p = data_->site_xpos + 3 * ids.grip_site;
  const auto aa = QuatToAxisAngle(data_->xquat + 4 * ids.hand_body);
  for (int i = 0; i < 3; ++i) {
    obs.proprio[i] = p[i];
    obs.proprio[3 + i] = aa[i];
  }
  obs.proprio[6] = data_->qpos[ids.finger_qpos_adr[0]];
  obs.proprio[7] = data_->qpos[ids.finger_qpos_adr[1]];
  for (int i = 0; i < 7; ++i) obs.joint_pos[i] = data_->qpos[ids.arm_qpos_adr[i]];
  if (render_images) {
    FS_CHECK(ids.agentview_camera >= 0, model_->source_name(), ": no camera named '",
             kAgentviewCamera, "'");
    Renderer& r = renderer();
    r.Render(data_, ids.agentview_camera, &obs.agentview);
    r.Render(data_, ids.eye_in_hand_camera, &obs.wrist);
  }
  return obs;
}

}  // namespace foresight::sim
