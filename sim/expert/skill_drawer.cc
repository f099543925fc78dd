// Drawer open and close on the cabinets.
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
using expert::FromStart;
using expert::HandleGeom;
using expert::Latch;
using expert::Nudge;
using expert::Offset;
using expert::Phase;
using expert::TiltToward;
using expert::V3;
using expert::YawForClosingAxis;

void ScriptedExpert::AddOpenDrawer(const mjData* d, const std::string& region) {
  const int handle = HandleGeom(*scene_, region);
  const int cab_body = scene_->index().Entity(InstanceOf(region)).body_id;
  const int qadr = scene_->index().Articulation(region).qpos_adr[0];
  const int gs = grip_site_;
  const Vector3d ly = BodyAxis(d, cab_body, 1);  // into the cabinet
  const Vector3d out = -ly;                      // drawers pull out toward local -y
  // The drawer fronts are flush and their bars 7 cm apart, so a hand pointing down would rest
  // its body on the bar above. The hand points horizontally into the cabinet instead, fingers
  // closing vertically around the bar (open, they straddle it 4 cm above and below, clear of
  // the neighbouring bars at 6.3 cm).
  const double yaw = YawForClosingAxis(std::atan2(ly[1], ly[0]));
  const Vector3d tilt = TiltToward(Vector3d(std::cos(yaw), std::sin(yaw), 0), M_PI / 2, ly);
  // Fingertips 1.6 cm behind the bar's centre (in its 2.5 cm gap); the grip site is 1.1 cm
  // behind the fingertips.
  auto grasp = [handle, ly](const mjData* d) {
    return Vector3d(V3(d->geom_xpos + 3 * handle) + 0.005 * ly);
  };
  // Back away from the cabinet and up before turning the hand (after a previous subgoal).
  auto start = std::make_shared<Vector3d>(Vector3d::Constant(NAN));
  auto clear = [start, gs, grasp, out](const mjData* d) {
    if (std::isnan((*start)[0])) *start = V3(d->site_xpos + 3 * gs);
    const Vector3d g = grasp(d);
    Vector3d t = *start + std::max(0.0, 0.15 - ((*start) - g).dot(out)) * out;
    t[2] = std::max(t[2], g[2] + 0.10);
    return t;
  };
  auto inserted = [grasp, gs, ly](const mjData* d) {
    const Vector3d e = grasp(d) - V3(d->site_xpos + 3 * gs);
    return std::abs(e.dot(ly)) < 0.01 && std::abs(e[2]) < 0.015;
  };
  auto open = [qadr](const mjData* d) { return d->qpos[qadr] < -0.152; };
  segments_.push_back(Phase("drawer: clear", clear).Tol(0.03).Steps(40));
  segments_.push_back(Phase("drawer: face handle", Offset(grasp, 0.12 * out))
                          .Yaw(yaw)
                          .Tilt(tilt)
                          .Tol(0.02)
                          .Steps(60));
  // The bar fits between the fingertips with 3 cm to spare vertically (where the OSC sags most
  // with the hand horizontal) and 1 cm in depth; the hand often stops ~1 cm short of the
  // target depth with the bar already between the fingers.
  Phase insert("drawer: insert", grasp);
  insert.Yaw(yaw).Tilt(tilt).Precise().Clip(0.4).Tol(0.012).Steps(18);
  ExpertSegment insert_segment = insert;
  insert_segment.done = inserted;  // either the reach test or the depth test ends it
  segments_.push_back(insert_segment);
  segments_.push_back(Phase("drawer: grasp", Latch(grasp))
                          .Yaw(yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Hold(options_.grasp_close_steps));
  segments_.push_back(Phase("drawer: pull", Nudge(gs, 0.04 * out))
                          .Yaw(yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Clip(0.6)
                          .Until(open)
                          .Steps(80));
  segments_.push_back(
      Phase("drawer: release", FromStart(gs)).Yaw(yaw).Tilt(tilt).Hold(options_.release_steps));
  // No retreat: backing off leaves the hand clear, and the next subgoal rises first.
  segments_.push_back(
      Phase("drawer: back off", FromStart(gs, 0.08 * out)).Yaw(yaw).Tilt(tilt).Tol(0.02).Steps(30));
  last_yaw_ = yaw;
}

void ScriptedExpert::AddWidenDrawer(const mjData* d, const std::string& region) {
  const int handle = HandleGeom(*scene_, region);
  const int cab_body = scene_->index().Entity(InstanceOf(region)).body_id;
  const int qadr = scene_->index().Articulation(region).qpos_adr[0];
  // The slide stops at -0.16 m; within 1.5 mm of it a bowl clears the handles above.
  constexpr double kWideM = -0.1585;
  if (d->qpos[qadr] < kWideM) return;
  const int gs = grip_site_;
  const Vector3d ly = BodyAxis(d, cab_body, 1);
  const Vector3d lx = BodyAxis(d, cab_body, 0);
  // The closed fingers (thin side toward the drawer) go down into the 2.5 cm gap between the
  // bar and the front panel, from above: the open drawer sticks out with nothing over it, and
  // near the table a hand pointing into the cabinet would drag its lower finger on the table.
  const double yaw = YawForClosingAxis(std::atan2(lx[1], lx[0]));
  // Fingertips at the bar's height, halfway between its back face and the panel; the grip
  // site is 1.1 cm above the fingertips.
  auto gap = [handle, ly](const mjData* d) {
    return Vector3d(V3(d->geom_xpos + 3 * handle) + 0.0185 * ly + Vector3d(0, 0, 0.009));
  };
  auto pull = [gs, ly, gap](const mjData* d) {
    Vector3d t = V3(d->site_xpos + 3 * gs) - 0.03 * ly;
    t[2] = gap(d)[2];
    return t;
  };
  auto wide = [qadr](const mjData* d) { return d->qpos[qadr] < kWideM; };
  segments_.push_back(Phase("widen drawer: above", Offset(gap, Vector3d(0, 0, 0.10)))
                          .Yaw(yaw)
                          .Closed()
                          .Tol(0.015)
                          .Steps(60));
  segments_.push_back(
      Phase("widen drawer: down", gap).Yaw(yaw).Closed().Clip(0.6).Precise().Tol(0.008).Steps(40));
  segments_.push_back(
      Phase("widen drawer: pull", pull).Yaw(yaw).Closed().Clip(0.4).Until(wide).Steps(40));
  last_yaw_ = yaw;
}

void ScriptedExpert::AddCloseDrawer(const mjData* d, const std::string& region) {
  const int handle = HandleGeom(*scene_, region);
  const int cab_body = scene_->index().Entity(InstanceOf(region)).body_id;
  const int qadr = scene_->index().Articulation(region).qpos_adr[0];
  const int gs = grip_site_;
  const Vector3d ly = BodyAxis(d, cab_body, 1);
  const Vector3d lx = BodyAxis(d, cab_body, 0);
  // Fingers close along the cabinet's x (the hand's thin side faces the drawer) and the hand
  // is tilted ~28 deg so the fingertips lead: the hand body then clears the drawer above.
  const double yaw = YawForClosingAxis(std::atan2(lx[1], lx[0]));
  const Vector3d tilt = TiltToward(lx.normalized(), 0.5, ly);
  // Fingertip 1.5 cm in front of the bar's face at bar height; grip site 1.1 cm behind the tip
  // along the (tilted) approach axis.
  const Vector3d approach = Eigen::AngleAxisd(tilt.norm(), tilt.normalized()) * Vector3d(0, 0, -1);
  auto tip_to_grip = [approach](const Vector3d& tip) { return Vector3d(tip - 0.011 * approach); };
  auto bar_front = [handle, ly](const mjData* d) {
    return Vector3d(V3(d->geom_xpos + 3 * handle) - 0.006 * ly);
  };
  auto ready = [bar_front, ly, tip_to_grip](const mjData* d) {
    return tip_to_grip(bar_front(d) - 0.03 * ly);
  };
  // Push along the drawer's axis while holding the bar's height.
  auto push = [gs, ly, bar_front, tip_to_grip](const mjData* d) {
    Vector3d t = V3(d->site_xpos + 3 * gs) + 0.04 * ly;
    t[2] = tip_to_grip(bar_front(d))[2];
    return t;
  };
  auto closed = [qadr](const mjData* d) { return d->qpos[qadr] > 0.004; };
  segments_.push_back(Phase("close drawer: above", Offset(ready, Vector3d(0, 0, 0.10)))
                          .Yaw(yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Tol(0.015));
  segments_.push_back(
      Phase("close drawer: down", ready).Yaw(yaw).Tilt(tilt).Closed().Clip(0.6).Steps(50));
  segments_.push_back(Phase("close drawer: push", push)
                          .Yaw(yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Clip(0.6)
                          .Until(closed)
                          .Steps(120));
  last_yaw_ = yaw;
  AddRetreat(0.08);
}

}  // namespace foresight::sim
