// How the scripted expert picks up each object category with the 8 cm parallel gripper
// (internal to sim/expert).
#ifndef FORESIGHT_SIM_EXPERT_GRASPS_H_
#define FORESIGHT_SIM_EXPERT_GRASPS_H_

#include <Eigen/Dense>
#include <string>

namespace foresight::sim::expert {

// The grip-site point in the object's frame (m; z above the root origin), the hand yaw
// relative to the object's yaw, and its symmetry.
struct GraspSpec {
  Eigen::Vector3d point{0, 0, 0.04};
  double yaw_local = 0;   // hand yaw relative to the object (0: fingers close along local y)
  bool free_yaw = false;  // round: any yaw works (the current hand yaw is kept)
  double rim_radius = 0;  // > 0: pinch the wall at this radius, radially
};

// The grasp of `category`; throws for a category without one.
GraspSpec GraspFor(const std::string& category);

// How far (rad) a box or bottle may be pinched off its short axis, to keep the hand clear of a
// neighbour: as far as its skewed width (length * sin + width * cos) stays under 7.5 cm. 0 for
// categories that must be pinched square.
double MaxGraspSkew(const std::string& category);

// How far (m) a box may be pinched off its centre along its long side (the pads, 1.7 cm wide,
// staying over 1 cm inside its ends), to move the hand away from a neighbour that a skew alone
// does not clear. 0 for categories pinched at the centre only.
double MaxGraspShift(const std::string& category);

}  // namespace foresight::sim::expert

#endif  // FORESIGHT_SIM_EXPERT_GRASPS_H_
