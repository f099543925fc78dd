// ScriptedExpert: a privileged-state demonstrator for the LIBERO-like tasks.
//
// It reads object, site and joint poses from the Env's mjData (privileged) but acts exactly like
// a policy: one 7-D OSC delta action per 20 Hz control step, arm part in [-1, 1]
// (x 0.05 m, 0.5 rad per unit, osc_controller.h), gripper -1 open / +1 close.
//
// The plan is derived from the task's goal atoms and the asset naming contract
// (asset_library.h), not from per-task scripts:
//   On/In(obj, target)  -> pick (approach above, descend, close, lift) + carry + place (lower,
//                          open) + retreat; the grasp point per category comes from a table of
//                          grasps that work with the 8 cm parallel gripper;
//   Open(drawer)        -> grasp the handle bar, pull along the cabinet's local -y;
//   Close(drawer)       -> push the handle bar along local +y with the closed gripper;
//   TurnOn(stove)       -> pinch the knob fin and rotate it (daz);
//   In(mug, microwave)  -> turn the mug's handle toward the opening, take it by the handle
//                          with the hand pointing into the oven and slide it in (no room
//                          above the mug for a hand pointing down);
//   Close(microwave)    -> sweep the door shut by pushing its outer face along its arc;
// atoms already true at the start are skipped, In(obj, closed drawer) opens the drawer first
// (In(obj, open lower drawer) pulls it out to its stop, hooking the bar from above),
// and Close atoms run last (put the bowl in, then close the drawer). A few task oddities
// (plate pushed rather than carried, book turned to fit the caddy) are handled per category.
// Every motion is closed-loop P control on the grip-site pose with clipped actions; the hand
// points down with a yaw chosen for the grasp.
//
// Deterministic: the same state sequence gives bitwise-identical actions.
#ifndef FORESIGHT_SIM_EXPERT_EXPERT_H_
#define FORESIGHT_SIM_EXPERT_EXPERT_H_

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "sim/tasks/task_scene.h"

namespace foresight::sim {

// Gains and tolerances of the expert's motions (defaults tuned on the 40 tasks).
struct ExpertOptions {
  double pos_gain = 1.6;       // action = gain * position error / 0.05 m (then clipped)
  double rot_gain = 1.2;       // action = gain * rotation error / 0.5 rad (then clipped)
  double max_action = 1.0;     // clip of the arm action's largest component, free moves
  double fine_action = 0.6;    // clip for descents, grasps and placements
  double reach_tol_m = 0.008;  // a waypoint is reached within this distance ...
  double yaw_tol_rad = 0.08;   // ... and this yaw error
  int grasp_close_steps = 9;   // gripper close duration (a full swing takes ~8 steps)
  int release_steps = 8;       // gripper open duration before retreating
};

// One motion segment of the plan: a grip-site target (re-evaluated every step, so it can track
// moving objects), a hand yaw, a gripper command and an end condition.
struct ExpertSegment {
  std::string name;
  // Grip-site target position, world m, given the current data.
  std::function<Eigen::Vector3d(const mjData*)> target;
  // Hand yaw target (rad, about world z; 0 = fingers close along world y).
  std::function<double(const mjData*)> yaw;
  // Optional hand tilt away from pointing down: world axis * angle (rad), applied after the yaw.
  std::function<Eigen::Vector3d(const mjData*)> tilt;
  double gripper = -1;      // -1 open, +1 close
  double max_action = 1.0;  // clip of the arm action
  double tol_m = 0.008;     // reach tolerance
  int min_steps = 0;        // stay at least this many steps
  int max_steps = 80;       // give up (move on) after this many steps
  // Optional: the segment ends as soon as this holds (after min_steps).
  std::function<bool(const mjData*)> done;
  bool require_reach = true;  // false: only min_steps / done / max_steps end it
  // Precise segments integrate the xy error (removes the OSC's steady-state offset).
  bool precise = false;
  // The yaw is a turn to make (a knob), not a grasp yaw: never swap it for the equivalent one
  // half a turn away that keeps the wrist off its limit.
  bool exact_yaw = false;
};

class ScriptedExpert {
 public:
  explicit ScriptedExpert(std::shared_ptr<const TaskScene> scene, ExpertOptions options = {});

  // Builds the plan from the current (settled) state. Call after Episode::Reset.
  void Reset(const mjData* d);

  // The action for the current state; advances the plan.
  Action Act(const mjData* d);

  // Name of the running segment ("done" when the plan is exhausted).
  std::string phase() const;
  bool finished() const { return segment_ >= segments_.size(); }
  const std::vector<ExpertSegment>& segments() const { return segments_; }

 private:
  void PlanAtoms(const mjData* d);
  // `staging`: set the object down there on the table instead (to clear a drawer's path).
  // The pull-out direction of the drawer `obj_pos` lies in (an object inside a cabinet's
  // footprint, below its top), or nothing.
  std::optional<Eigen::Vector3d> DrawerPullDirection(const mjData* d,
                                                     const Eigen::Vector3d& obj_pos) const;
  void AddPickPlace(const mjData* d, const std::string& object, const Atom& atom,
                    const Eigen::Vector3d* staging = nullptr);
  // A free table spot near `object` outside the path of the drawer of `drawer_region`, when
  // the open drawer would roof the object over; false when the object is clear already.
  bool StagingSpot(const mjData* d, const std::string& object, const std::string& drawer_region,
                   Eigen::Vector3d* spot) const;
  void AddPush(const mjData* d, const std::string& object, const std::string& region);
  void AddOpenDrawer(const mjData* d, const std::string& region_name);
  void AddCloseDrawer(const mjData* d, const std::string& region_name);
  // Pulls an open drawer out to its stop unless it is there already: a bowl lowered into a
  // lower drawer passes the handles of the closed drawers above only then (libero_10/3 starts
  // with the bottom drawer 14-16 cm out; short of 15.8 cm the rim caught on the top handle).
  void AddWidenDrawer(const mjData* d, const std::string& region_name);
  void AddTurnOn(const mjData* d, const std::string& stove);
  void AddCloseDoor(const mjData* d, const std::string& microwave);
  // In(mug, microwave region): the mug goes in sideways, held by its handle.
  void AddPlaceInMicrowave(const mjData* d, const std::string& object, const std::string& region);
  void AddRetreat(double up_m);

  Eigen::Vector3d Grip(const mjData* d) const;
  double HandYaw(const mjData* d) const;

  std::shared_ptr<const TaskScene> scene_;
  ExpertOptions options_;
  const mjModel* m_ = nullptr;
  int grip_site_ = -1;
  std::vector<ExpertSegment> segments_;
  size_t segment_ = 0;
  int segment_steps_ = 0;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();  // xy error integral of precise moves
  // Yaw the hand holds when a segment does not care (the last commanded yaw).
  double last_yaw_ = 0;
};

// The hand yaw (rad) of a grip-site rotation matrix (row-major 3x3): angle of the hand x axis
// about world z.
double HandYawOf(const mjtNum* xmat);

// The arm action that drives the grip site toward (target_pos, pointing down with target_yaw):
// P control on the position error (gain * err / 0.05 m) and on the rotation error
// (gain * axis-angle / 0.5 rad), each scaled so its largest component is at most max_action.
std::array<double, 6> PoseAction(const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot,
                                 const Eigen::Vector3d& target_pos,
                                 const Eigen::Matrix3d& target_rot, double pos_gain,
                                 double rot_gain, double max_action);

// The hand pointing straight down with yaw `yaw_rad`, then tilted by `tilt` (world axis-angle).
Eigen::Matrix3d DownRotation(double yaw_rad, const Eigen::Vector3d& tilt = Eigen::Vector3d::Zero());

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_EXPERT_EXPERT_H_
