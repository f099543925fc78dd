// The skills' shared parts: retreat, staging spots in drawers, drawer pull directions. Each
// skill (skill_*.cc) expands one subgoal into a short list of phases (primitives.h) and leaves
// the hand where the next skill can start from.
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
using expert::Phase;
using expert::V3;

void ScriptedExpert::AddRetreat(double up_m) {
  segments_.push_back(
      Phase("retreat", FromStart(grip_site_, Vector3d(0, 0, up_m))).Tol(0.02).Steps(30));
}

bool ScriptedExpert::StagingSpot(const mjData* d, const std::string& object,
                                 const std::string& drawer_region, Vector3d* spot) const {
  const SceneIndex& index = scene_->index();
  const TaskSpec& task = scene_->task();
  const std::string cab = InstanceOf(drawer_region);
  const int cab_body = index.Entity(cab).body_id;
  const Eigen::Vector2d out = -BodyAxis(d, cab_body, 1).head<2>().normalized();
  const Eigen::Vector2d side = BodyAxis(d, cab_body, 0).head<2>().normalized();
  const Vector3d h = V3(d->geom_xpos + 3 * HandleGeom(*scene_, drawer_region));
  const Vector3d p = V3(d->xpos + 3 * index.Entity(object).body_id);
  const std::string category = index.CategoryOf(object);
  const AssetInfo& info = GetAssetInfo(category);
  // Drawer bottom 2.7 cm below its handle: a drawer above the object's top is no roof.
  if (h[2] - 0.027 < p[2] || h[2] - 0.027 > p[2] + info.height_m + 0.15) return false;
  // Distance from the open drawer's outside part (from the carcass front to the handle).
  auto sweep_gap = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d r = q - h.head<2>();
    const double u = r.dot(out), v = std::abs(r.dot(side));
    return std::hypot(std::max({-0.031 - u, u - 0.17, 0.0}), std::max(v - 0.115, 0.0));
  };
  const double need = info.horizontal_radius_m + 0.015;
  if (sweep_gap(p.head<2>()) >= need) return false;
  // The nearest free spot of a 2 cm grid.
  double best = 1e9;
  for (int i = -12; i <= 12; ++i) {
    for (int j = -12; j <= 12; ++j) {
      const Eigen::Vector2d q = p.head<2>() + 0.02 * Eigen::Vector2d(i, j);
      if (sweep_gap(q) < need) continue;
      bool free = true;
      for (const auto* list : {&task.fixtures, &task.objects}) {
        for (const auto& inst : *list) {
          if (inst.name == object || inst.name == cab) continue;
          const Vector3d o = V3(d->xpos + 3 * index.Entity(inst.name).body_id);
          const double r = GetAssetInfo(inst.category).horizontal_radius_m;
          if ((q - o.head<2>()).norm() < 0.8 * r + info.horizontal_radius_m + 0.005) {
            free = false;
          }
        }
      }
      const double cost = (q - p.head<2>()).norm();
      if (free && cost < best) {
        best = cost;
        *spot = Vector3d(q[0], q[1], p[2]);
      }
    }
  }
  return best < 1e8;
}

std::optional<Vector3d> ScriptedExpert::DrawerPullDirection(const mjData* d,
                                                            const Vector3d& obj_pos) const {
  const SceneIndex& index = scene_->index();
  for (const auto& f : scene_->task().fixtures) {
    if (f.category != "wooden_cabinet" && f.category != "white_cabinet") continue;
    const int b = index.Entity(f.name).body_id;
    const AssetInfo& info = GetAssetInfo(f.category);
    const Vector3d q = V3(d->xpos + 3 * b);
    const bool under_top = obj_pos[2] < q[2] + info.height_m - 0.02;
    const bool over_footprint =
        (obj_pos.head<2>() - q.head<2>()).norm() < info.horizontal_radius_m + 0.10;
    if (under_top && over_footprint && obj_pos[2] > q[2] + 0.01) {
      return Vector3d(-BodyAxis(d, b, 1));  // drawers pull out toward the cabinet's local -y
    }
  }
  return std::nullopt;
}

}  // namespace foresight::sim
