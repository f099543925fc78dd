// Geometry the skills share (skills.cc, skill_*.cc): drawer handles, hand tilts.
#ifndef FORESIGHT_SIM_EXPERT_SKILL_GEOMETRY_H_
#define FORESIGHT_SIM_EXPERT_SKILL_GEOMETRY_H_

#include <Eigen/Geometry>
#include <string>

#include "sim/predicates/scene_index.h"
#include "sim/tasks/task_scene.h"

namespace foresight::sim::expert {

// How far an object is slid toward the drawer front before it is lifted out.
inline constexpr double kDrawerSlideOutM = 0.06;

// A drawer's handle bar geom, "<cabinet>/<region>_handle".
inline int HandleGeom(const TaskScene& scene, const std::string& region) {
  const std::string cab = InstanceOf(region);
  return scene.model()->RequireId(mjOBJ_GEOM,
                                  cab + "/" + region.substr(cab.size() + 1) + "_handle");
}

// The tilt (world axis-angle) that turns the hand's down-pointing approach axis by `angle`
// about the horizontal `axis`, toward `toward`.
inline Eigen::Vector3d TiltToward(const Eigen::Vector3d& axis, double angle,
                                  const Eigen::Vector3d& toward) {
  const Eigen::Vector3d probe = Eigen::AngleAxisd(angle, axis) * Eigen::Vector3d(0, 0, -1);
  return (probe.dot(toward) > 0 ? angle : -angle) * axis;
}

}  // namespace foresight::sim::expert

#endif  // FORESIGHT_SIM_EXPERT_SKILL_GEOMETRY_H_
