#include "sim/tasks/task_scene.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "sim/assets/asset_library.h"
#include "sim/robot_xml.h"

namespace foresight::sim {
namespace {

constexpr double kZoneHalfHeightM = 0.007;  // LIBERO TargetZone half-height
constexpr double kZoneBelowTopM = 0.005;    // zone centre below the support top
constexpr double kGlowRadiusM = 0.0625;     // burner disc radius (libero-spec.md 1.5)
constexpr double kHiddenZM = -10.0;         // where an unlit glow disc waits

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

ArenaFrame FrameOf(const TaskSpec& task) {
  const ArenaInfo info = GetArenaInfo(ParseArena(task.arena));
  return {info.workspace_offset, info.support_top_z};
}

// A pose for an object's default configuration (qpos0). Stored states overwrite it; it only
// has to be sane: on the table at the region centre, or above its support.
AssetPose DefaultObjectPose(const TaskSpec& task, const InstanceSpec& o,
                            const std::vector<FixturePose>& fixtures, const ArenaFrame& frame,
                            int depth = 0) {
  if (o.placement.kind == Placement::Kind::kOnTableRegion) {
    const TableRegion& r = *task.FindRegion(o.placement.target);
    return {{0.5 * (r.x_m[0] + r.x_m[1]) + frame.workspace_offset_m[0],
             0.5 * (r.y_m[0] + r.y_m[1]) + frame.workspace_offset_m[1], frame.support_top_z_m},
            0.0};
  }
  const std::string support = InstanceOf(o.placement.target);
  for (const auto& f : fixtures) {
    if (f.name == support) return {{f.pos_m[0], f.pos_m[1], f.pos_m[2] + 0.3}, 0.0};
  }
  const InstanceSpec* s = task.FindInstance(support);
  FS_CHECK(s != nullptr && depth < 16, task.file, ": bad support for '", o.name, "'");
  AssetPose p = DefaultObjectPose(task, *s, fixtures, frame, depth + 1);
  p.pos[2] += GetAssetInfo(s->category).height_m + 0.01;
  return p;
}

}  // namespace

PlacementGeometry AssetPlacementGeometry(const std::string& category) {
  const AssetInfo& info = GetAssetInfo(category);
  return {info.horizontal_radius_m, info.height_m};
}

std::map<std::string, double> RobotHomeJoints() {
  std::map<std::string, double> home;
  for (int i = 0; i < RobotNames::kArmDof; ++i)
    home[RobotNames::kArmJoints[i]] = kRobotStartJoints[i];
  home[RobotNames::kFingerJoint1] = kFingerOpenM;
  home[RobotNames::kFingerJoint2] = -kFingerOpenM;
  return home;
}

std::string TaskScene::BuildXml(const TaskSpec& task, const std::vector<FixturePose>& fixtures,
                                const TaskSceneOptions& options) {
  FS_CHECK(fixtures.size() == task.fixtures.size(), task.id, ": ", fixtures.size(),
           " fixture poses for ", task.fixtures.size(), " fixtures");
  const ArenaFrame frame = FrameOf(task);
  std::vector<XmlFragment> fragments;
  for (size_t i = 0; i < task.fixtures.size(); ++i) {
    FS_CHECK(fixtures[i].name == task.fixtures[i].name, task.id, ": fixture pose ", i, " is for '",
             fixtures[i].name, "', expected '", task.fixtures[i].name, "'");
    fragments.push_back(BuildAsset(task.fixtures[i].category, task.fixtures[i].name,
                                   {fixtures[i].pos_m, fixtures[i].yaw_rad}));
  }
  int stacked = 0;
  for (const auto& o : task.objects) {
    AssetPose pose = DefaultObjectPose(task, o, fixtures, frame);
    // Stacked objects sharing a support would overlap in qpos0 (Env's default state): raise
    // each one by its own 25 cm.
    if (o.placement.kind != Placement::Kind::kOnTableRegion) pose.pos[2] += 0.25 * stacked++;
    fragments.push_back(BuildAsset(o.category, o.name, pose));
  }
  XmlFragment own;
  for (const auto& r : task.regions) {
    const double cx = 0.5 * (r.x_m[0] + r.x_m[1]) + frame.workspace_offset_m[0];
    const double cy = 0.5 * (r.y_m[0] + r.y_m[1]) + frame.workspace_offset_m[1];
    own.worldbody += "<site name=\"" + task.table + "/" + r.name + "\" type=\"box\" pos=\"" +
                     Num(cx) + " " + Num(cy) + " " + Num(frame.support_top_z_m - kZoneBelowTopM) +
                     "\" size=\"" + Num(0.5 * (r.x_m[1] - r.x_m[0])) + " " +
                     Num(0.5 * (r.y_m[1] - r.y_m[0])) + " " + Num(kZoneHalfHeightM) +
                     "\" rgba=\"0 0 0 0\" group=\"4\"/>\n";
  }
  for (const auto& f : task.fixtures) {
    const ArticulationRule* rule = FindArticulationRule(f.category);
    if (rule == nullptr || !rule->is_knob) continue;
    own.worldbody += "<body name=\"" + f.name + "/glow\" mocap=\"true\" pos=\"0 0 " +
                     Num(kHiddenZM) + "\"><geom name=\"" + f.name +
                     "/glow_disc\" type=\"cylinder\" size=\"" + Num(kGlowRadiusM) +
                     " 0.0008\" rgba=\"1 0.22 0.05 1\" contype=\"0\" conaffinity=\"0\" "
                     "group=\"1\"/></body>\n";
  }
  fragments.push_back(own);
  SceneXmlOptions opts;
  opts.arena = ParseArena(task.arena);
  opts.offscreen_width = options.offscreen_width;
  opts.offscreen_height = options.offscreen_height;
  return ComposeSceneXml(opts, fragments);
}

std::shared_ptr<const TaskScene> TaskScene::Build(const TaskSpec& task,
                                                  const std::vector<FixturePose>& fixtures,
                                                  const TaskSceneOptions& options) {
  std::shared_ptr<TaskScene> scene(new TaskScene());
  scene->task_ = task;
  scene->fixtures_ = fixtures;
  scene->arena_frame_ = FrameOf(task);
  try {
    scene->model_ = Model::FromXmlString(BuildXml(task, fixtures, options), task.id);
  } catch (const Error& e) {
    throw Error(StrCat(task.file, ": cannot build the scene: ", e.what()));
  }
  const mjModel* m = scene->model_->raw();
  scene->index_ = std::make_unique<SceneIndex>(m, task.Categories());
  try {
    scene->goal_ = Conjunction(task.goal, *scene->index_);
  } catch (const Error& e) {
    throw Error(StrCat(task.file, ": goal: ", e.what()));
  }
  // Glow discs: the burner position is fixed (stoves are welded), read it once.
  mjData* d = mj_makeData(m);
  FS_CHECK(d != nullptr, task.id, ": mj_makeData failed");
  mj_kinematics(m, d);
  for (const auto& f : task.fixtures) {
    const ArticulationRule* rule = FindArticulationRule(f.category);
    if (rule == nullptr || !rule->is_knob) continue;
    Glow g;
    g.knob_qpos_adr = scene->index_->Articulation(f.name).qpos_adr.at(0);
    g.on_at_least = rule->on_at_least;
    g.mocap_id = m->body_mocapid[scene->model_->RequireId(mjOBJ_BODY, f.name + "/glow")];
    const int burner = scene->model_->RequireId(mjOBJ_GEOM, f.name + "/burner_glow");
    for (int k = 0; k < 3; ++k) g.burner_pos[k] = d->geom_xpos[3 * burner + k];
    // Just above the asset's (transparent) burner disc, to avoid z-fighting with it.
    g.burner_pos[2] += m->geom_size[3 * burner + 1] + 0.0005;
    scene->glows_.push_back(g);
  }
  mj_deleteData(d);
  return scene;
}

void TaskScene::UpdateVisuals(mjData* d) const {
  for (const Glow& g : glows_) {
    const bool on = d->qpos[g.knob_qpos_adr] >= g.on_at_least;
    double* p = d->mocap_pos + 3 * g.mocap_id;
    p[0] = g.burner_pos[0];
    p[1] = g.burner_pos[1];
    p[2] = on ? g.burner_pos[2] : kHiddenZM;
  }
}

SimState TaskScene::MakeSimState(const InitState& init) const {
  const mjModel* m = model_->raw();
  FS_CHECK(static_cast<int>(init.qpos.size()) == m->nq, task_.id, ": init state has ",
           init.qpos.size(), " qpos values, the model needs ", m->nq);
  FS_CHECK(init.fixtures.size() == fixtures_.size(), task_.id, ": init state has ",
           init.fixtures.size(), " fixture poses, the scene ", fixtures_.size());
  for (size_t i = 0; i < fixtures_.size(); ++i) {
    FS_CHECK(init.fixtures[i].pos_m == fixtures_[i].pos_m &&
                 init.fixtures[i].yaw_rad == fixtures_[i].yaw_rad,
             task_.id, ": init state's pose of '", fixtures_[i].name,
             "' differs from the scene's: build the scene from the state's fixtures");
  }
  SimState s;
  s.qpos = init.qpos;
  s.qvel.assign(m->nv, 0.0);
  s.act.assign(m->na, 0.0);
  // Controller at its defaults: gripper open, posture target the nominal start pose (LIBERO
  // resets the controller at env.reset() before set_init_state overwrites the joints).
  s.controller = ControllerState{};
  const RobotIds& ids = model_->robot();
  s.ctrl.assign(m->nu, 0.0);
  const auto fingers = OscController::FingerTargets(-1.0);
  s.ctrl[ids.finger_actuators[0]] = fingers[0];
  s.ctrl[ids.finger_actuators[1]] = fingers[1];
  return s;
}

}  // namespace foresight::sim
