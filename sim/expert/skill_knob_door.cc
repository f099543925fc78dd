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
using expert::Latch;
using expert::Offset;
using expert::Phase;
using expert::V3;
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
  const int gs = grip_site_;
  // Closing turns the door toward its inner face (local +y): the fingers push its outer face,
  // 22 cm out from the hinge (clear of the handle bar at 30 cm), with the fingertips 2.5 cm
  // below the door's top edge and the hand body above the door and the oven's top; a hand
  // reaching lower would end up in the opening (or on the mug inside) as the door shuts.
  const double r = 0.22;
  const double grip_z = V3(d->xpos + 3 * door)[2] + 0.094 - 0.025 + 0.011;
  // A point `off` out from the door's plane (negative: outside), `ahead_rad` along its arc.
  auto point = [door, r, grip_z](double ahead_rad, double off) {
    return [door, r, grip_z, ahead_rad, off](const mjData* d) {
      const Eigen::AngleAxisd rot(ahead_rad, Vector3d(0, 0, 1));
      const Vector3d u = rot * BodyAxis(d, door, 0), v = rot * BodyAxis(d, door, 1);
      Vector3d p = V3(d->xpos + 3 * door) + r * u + off * v;
      p[2] = grip_z;
      return p;
    };
  };
  // The hand's thin side faces the door (closing axis along it), turning with it.
  auto yaw = [door](const mjData* d) {
    const Vector3d u = BodyAxis(d, door, 0);
    return YawForClosingAxis(std::atan2(u[1], u[0]));
  };
  auto with_yaw = [yaw](Phase p) {
    ExpertSegment s = p;
    s.yaw = yaw;
    return s;
  };
  auto shut = [qadr](const mjData* d) { return d->qpos[qadr] > -0.003; };
  auto clear = [gs, grip_z](const mjData* d) {
    Vector3d p = V3(d->site_xpos + 3 * gs);
    p[2] = std::max(p[2], grip_z + 0.10);
    return p;
  };
  segments_.push_back(with_yaw(Phase("door: clear", Latch(clear)).Closed().Tol(0.03).Steps(30)));
  segments_.push_back(with_yaw(Phase("door: above", Offset(point(0, -0.045), Vector3d(0, 0, 0.10)))
                                   .Closed()
                                   .Tol(0.015)
                                   .Steps(60)));
  segments_.push_back(
      with_yaw(Phase("door: down", point(0, -0.045)).Closed().Clip(0.6).Tol(0.01).Steps(40)));
  segments_.push_back(
      with_yaw(Phase("door: push", point(0.3, -0.02)).Closed().Clip(0.7).Until(shut).Steps(150)));
  // Shut, the door lies along the oven's x axis.
  const Vector3d ox = BodyAxis(d, model.RequireId(mjOBJ_BODY, microwave), 0);
  last_yaw_ = YawForClosingAxis(std::atan2(ox[1], ox[0]));
  AddRetreat(0.08);
}

}  // namespace foresight::sim
