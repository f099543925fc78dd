// Stove knob turn and microwave door close.
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "core/error.h"
#include "sim/assets/asset_library.h"
#include "sim/expert/expert.h"
#include "sim/expert/grasps.h"
#include "sim/expert/primitives.h"
#include "sim/expert/skill_geometry.h"
#include "sim/predicates/articulation.h"

namespace foresight::sim {

using Eigen::Vector3d;
using expert::BodyAxis;
using expert::BodyYaw;
using expert::FromStart;
using expert::HandleGeom;
using expert::kDrawerSlideOutM;
using expert::Latch;
using expert::Nudge;
using expert::Offset;
using expert::Phase;
using expert::PointSegmentDistance;
using expert::TargetFn;
using expert::TiltToward;
using expert::V3;
using expert::WrapHalf;
using expert::WrapPi;
using expert::YawForClosingAxis;

void ScriptedExpert::AddTurnOn(const mjData* d, const std::string& stove) {
  const Model& model = *scene_->model();
  const int knob_body = model.RequireId(mjOBJ_BODY, stove + "/knob_body");
  const int fin = model.RequireId(mjOBJ_GEOM, stove + "/knob_fin");
  const int qadr = m_->jnt_qposadr[model.RequireId(mjOBJ_JOINT, stove + "/knob")];
  // Fin long axis = knob local x: close across it (along knob local y).
  const Vector3d fy = BodyAxis(d, knob_body, 1);
  const double yaw0 = YawForClosingAxis(std::atan2(fy[1], fy[0]));
  const Vector3d centre = V3(d->xpos + 3 * knob_body);
  const Vector3d grasp(centre[0], centre[1], d->geom_xpos[3 * fin + 2] + 0.002);
  auto turned = [qadr](const mjData* d) { return d->qpos[qadr] > 0.75; };
  segments_.push_back(
      Phase("knob: above", expert::Fixed(grasp + Vector3d(0, 0, 0.08))).Yaw(yaw0).Tol(0.01));
  segments_.push_back(
      Phase("knob: descend", expert::Fixed(grasp)).Yaw(yaw0).Clip(0.6).Tol(0.006).Steps(40));
  segments_.push_back(Phase("knob: pinch", expert::Fixed(grasp))
                          .Yaw(yaw0)
                          .Closed()
                          .Hold(options_.grasp_close_steps));
  segments_.push_back(Phase("knob: turn", expert::Fixed(grasp))
                          .Yaw(yaw0 + 1.0)
                          .ExactYaw()
                          .Closed()
                          .Until(turned)
                          .Steps(60));
  last_yaw_ = WrapPi(yaw0 + 1.0);
  AddRetreat(0.08);
}

void ScriptedExpert::AddCloseDoor(const mjData* d, const std::string& microwave) {
  const Model& model = *scene_->model();
  const int door = model.RequireId(mjOBJ_BODY, microwave + "/door_body");
  const int qadr = m_->jnt_qposadr[model.RequireId(mjOBJ_JOINT, microwave + "/door")];
  const double r = 0.22;  // push point along the door, m from the hinge
  // The door's inner face is its local +y side; closing moves it along local +y. The push
  // point leads the door by `ahead_rad` about the hinge and stands `off` off its inner face.
  auto point = [door, r](double ahead_rad, double off) {
    return [door, r, ahead_rad, off](const mjData* d) {
      const Eigen::AngleAxisd rot(ahead_rad, Vector3d(0, 0, 1));
      const Vector3d u = rot * BodyAxis(d, door, 0), v = rot * BodyAxis(d, door, 1);
      return Vector3d(V3(d->xpos + 3 * door) + r * u + off * v + Vector3d(0, 0, -0.02));
    };
  };
  const Vector3d u0 = BodyAxis(d, door, 0);
  const double yaw = YawForClosingAxis(std::atan2(u0[1], u0[0]) + M_PI / 2);
  auto shut = [qadr](const mjData* d) { return d->qpos[qadr] > -0.003; };
  segments_.push_back(Phase("door: above", Offset(point(0, 0.05), Vector3d(0, 0, 0.16)))
                          .Yaw(yaw)
                          .Closed()
                          .Tol(0.015));
  segments_.push_back(
      Phase("door: down", point(0, 0.05)).Yaw(yaw).Closed().Clip(0.6).Tol(0.01).Steps(50));
  segments_.push_back(
      Phase("door: push", point(0.35, 0.0)).Closed().Clip(0.7).Until(shut).Steps(150));
  last_yaw_ = yaw;
  AddRetreat(0.08);
}

}  // namespace foresight::sim
