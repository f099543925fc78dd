// Push: slide a flat object (the plate) across the table to a region.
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

void ScriptedExpert::AddPush(const mjData* d, const std::string& object,
                             const std::string& region) {
  const SceneIndex& index = scene_->index();
  const int obj = index.Entity(object).body_id;
  const int site = index.Region(region).site_id;
  const double radius = GetAssetInfo(index.CategoryOf(object)).horizontal_radius_m;
  const Vector3d p0 = V3(d->xpos + 3 * obj), goal = V3(d->site_xpos + 3 * site);
  Vector3d dir = goal - p0;
  dir[2] = 0;
  dir.normalize();
  const double yaw = YawForClosingAxis(std::atan2(dir[1], dir[0]) + M_PI / 2);
  const double tip_z = p0[2] + 0.012 + 0.011;  // fingertips 1.2 cm above the plate base
  const double back = radius + 0.018;
  auto behind = [obj, dir, back, tip_z](const mjData* d) {
    const Vector3d p = V3(d->xpos + 3 * obj) - back * dir;
    return Vector3d(p[0], p[1], tip_z);
  };
  // Aim the hand at the spot behind the goal; correct sideways drift of the plate.
  auto push = [obj, goal, back, tip_z](const mjData* d) {
    const Vector3d p = V3(d->xpos + 3 * obj);
    Vector3d to = goal - p;
    to[2] = 0;
    const double dist = to.norm();
    const Vector3d u = dist > 1e-6 ? Vector3d(to / dist) : Vector3d(1, 0, 0);
    const Vector3d step = p - back * u + u * std::min(dist, 0.04);
    return Vector3d(step[0], step[1], tip_z);
  };
  auto arrived = [obj, goal](const mjData* d) {
    return (V3(d->xpos + 3 * obj).head<2>() - goal.head<2>()).norm() < 0.01;
  };
  segments_.push_back(Phase("push: behind", Offset(behind, Vector3d(0, 0, 0.08)))
                          .Yaw(yaw)
                          .Closed()
                          .Tol(0.015)
                          .Steps(70));
  segments_.push_back(
      Phase("push: down", behind).Yaw(yaw).Closed().Clip(options_.fine_action).Steps(40));
  segments_.push_back(Phase("push", push).Yaw(yaw).Closed().Clip(0.5).Until(arrived).Steps(150));
  AddRetreat(0.08);
}

}  // namespace foresight::sim
