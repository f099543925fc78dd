// Mug into a microwave: the cavity (17 cm tall) leaves 7 cm over a 10 cm mug, too little for a
// hand pointing down (hand and wrist reach 12 cm and more above a rim pinch), so the mug goes in
// sideways, held by its handle with the hand pointing into the oven. The mug is first set down
// in front of the oven with its handle turned toward the opening (rim pinch, turned in the
// hand), then taken by the handle, lifted over the oven floor, pushed in, set down and let go.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "sim/assets/asset_library.h"
#include "sim/expert/expert.h"
#include "sim/expert/grasps.h"
#include "sim/expert/primitives.h"
#include "sim/expert/skill_geometry.h"

namespace foresight::sim {

using Eigen::Vector3d;
using expert::BodyAxis;
using expert::BodyYaw;
using expert::FromStart;
using expert::Latch;
using expert::Phase;
using expert::TargetFn;
using expert::TiltToward;
using expert::V3;
using expert::WrapPi;
using expert::YawForClosingAxis;

namespace {

// Mug handle (sim/assets/containers.cc, BuildMug): the vertical bar's centre 2.7 cm out from
// the wall along the mug's local +x (2.9 cm beyond the rim-pinch radius of grasps.cc), at
// 0.525 of the mug's height, midway between the bars above and below it (0.55 of the height
// apart: 4.6 cm or more between them for the fingers).
constexpr double kHandleBeyondRimPinchM = 0.029;
constexpr double kHandleUpFraction = 0.525;
// Microwave (sim/assets/microwave.cc): floor top 1.4 cm above the base, the cavity spans local
// y -0.085 (front) to 0.10 (back wall), the closed door's inner face is at y -0.088.
constexpr double kFloorTopM = 0.014;
// Where the mug's origin goes, microwave-local: the yellow-and-white mug's handle (8.5 cm in
// front of its centre) 1.8 cm behind the closed door, the hand body then 1 cm short of the
// oven's front.
constexpr double kInsideYM = 0.015;
// ... and 5 cm toward the control block, away from the open door on the hinge side (the hand
// bar reaches 10 cm to either side of the handle).
constexpr double kSideM = 0.05;
// Hand tilt from pointing down: 75 deg, short of horizontal so the hand's x axis (its yaw)
// stays well defined; the fingertips then lead 15 deg downward.
constexpr double kTiltRad = 1.3;

}  // namespace

void ScriptedExpert::AddPlaceInMicrowave(const mjData* d, const std::string& object,
                                         const std::string& region) {
  const SceneIndex& index = scene_->index();
  const int obj = index.Entity(object).body_id;
  const int oven = index.Entity(InstanceOf(region)).body_id;
  const int gs = grip_site_;
  const double table_z = scene_->arena_frame().support_top_z_m;
  const Vector3d ly = BodyAxis(d, oven, 1);  // into the oven
  const Vector3d lx = BodyAxis(d, oven, 0);
  const Vector3d oven_pos = V3(d->xpos + 3 * oven);
  const expert::GraspSpec g = expert::GraspFor(index.CategoryOf(object));

  // Turn that brings the handle (mug local +x) to face out of the oven (-ly).
  const double turn = WrapPi(std::atan2(-ly[1], -ly[0]) - BodyYaw(d, obj));
  // Rim pinch where the turn leaves the hand on the mug's side away from the door (the oven's
  // -x side would put the hand bar on the door when the door is open least); the radial
  // closing axis gives two yaws for the same pinch: the one that ends the turn inside +-2 rad
  // (past that the wrist stops at its limit).
  const double radius = g.point.head<2>().norm();
  const Vector3d dir0 = Eigen::AngleAxisd(-turn, Vector3d::UnitZ()) * -lx;
  const Vector3d grasp_offset(radius * dir0[0], radius * dir0[1], g.point[2]);
  double grasp_yaw = YawForClosingAxis(std::atan2(dir0[1], dir0[0]));
  if (grasp_yaw + turn < -2.0) grasp_yaw += M_PI;
  if (grasp_yaw + turn > 2.0) grasp_yaw -= M_PI;
  const double end_yaw = grasp_yaw + turn;
  auto grasp_world = [obj, grasp_offset](const mjData* d) {
    return Vector3d(V3(d->xpos + 3 * obj) + grasp_offset);
  };
  // A yaw reached by turning the short way round (mod 2 pi), not mod pi: with the mug in hand
  // the half turn is not equivalent.
  auto toward = [gs](double yaw) {
    return [gs, yaw](const mjData* d) {
      const double h = HandYawOf(d->site_xmat + 9 * gs);
      return h + std::clamp(WrapPi(yaw - h), -0.6, 0.6);
    };
  };
  auto turn_to = [toward](Phase p, double yaw) {
    ExpertSegment s = p.ExactYaw();
    s.yaw = toward(yaw);
    return s;
  };
  // Object-space targets: the grip goes to `goal` minus the object's offset from the grip,
  // measured when the target is first asked for (right after the grasp closes), turned with
  // the hand.
  auto held = [obj, gs]() {
    auto offset = std::make_shared<Vector3d>(Vector3d::Constant(NAN));
    auto yaw0 = std::make_shared<double>(NAN);
    return [obj, gs, offset, yaw0](const mjData* d, const Vector3d& goal) {
      const double yaw = HandYawOf(d->site_xmat + 9 * gs);
      if (std::isnan((*offset)[0])) {
        *offset = V3(d->xpos + 3 * obj) - V3(d->site_xpos + 3 * gs);
        *yaw0 = yaw;
      }
      const Eigen::AngleAxisd r(WrapPi(yaw - *yaw0), Vector3d::UnitZ());
      return Vector3d(goal - r * *offset);
    };
  };

  // 1. Pick the mug by the rim, turn it on the way and set it down 4 cm in front of the oven
  // (20 cm from its centre), handle toward the opening. The open door's top is 19 cm up: the
  // fingers pass 3.5 cm over it and the oven.
  const double transit_z = oven_pos[2] + 0.202 + 0.05;
  // The hand turns to the grasp yaw while it rises (turning over the mug sweeps it away).
  segments_.push_back(
      turn_to(Phase("mw: rise",
                    [start = Latch([gs](const mjData* d) { return V3(d->site_xpos + 3 * gs); }),
                     transit_z](const mjData* d) {
                      Vector3d s = start(d);
                      s[2] = std::max(s[2], transit_z);
                      return s;
                    })
                  .Tol(0.03)
                  .Steps(40),
              grasp_yaw));
  segments_.push_back(turn_to(Phase("mw: approach " + object,
                                    [grasp_world, transit_z](const mjData* d) {
                                      Vector3d t = grasp_world(d);
                                      t[2] = transit_z;
                                      return t;
                                    })
                                  .Tol(0.015)
                                  .Steps(70),
                              grasp_yaw));
  segments_.push_back(
      turn_to(Phase("mw: descend", grasp_world).Clip(options_.fine_action).Tol(0.006).Steps(40),
              grasp_yaw));
  segments_.push_back(turn_to(Phase("mw: grasp", Latch(grasp_world))
                                  .Closed()
                                  .Clip(options_.fine_action)
                                  .Hold(options_.grasp_close_steps),
                              grasp_yaw));
  const Vector3d stage = oven_pos - 0.20 * ly + kSideM * lx;
  const double carry_z = table_z + 0.05;
  auto rim_hold = held();
  const TargetFn start_pos = Latch([obj](const mjData* d) { return V3(d->xpos + 3 * obj); });
  segments_.push_back(turn_to(Phase("mw: lift",
                                    [rim_hold, start_pos, carry_z](const mjData* d) {
                                      const Vector3d s = start_pos(d);
                                      return rim_hold(d, Vector3d(s[0], s[1], carry_z));
                                    })
                                  .Closed()
                                  .Tol(0.02)
                                  .Steps(40),
                              grasp_yaw));
  segments_.push_back(turn_to(Phase("mw: turn mug",
                                    [rim_hold, stage, carry_z](const mjData* d) {
                                      return rim_hold(d, Vector3d(stage[0], stage[1], carry_z));
                                    })
                                  .Closed()
                                  .Tol(0.01)
                                  .Steps(80),
                              end_yaw));
  segments_.push_back(turn_to(Phase("mw: set down",
                                    [rim_hold, stage, table_z](const mjData* d) {
                                      return rim_hold(
                                          d, Vector3d(stage[0], stage[1], table_z + 0.006));
                                    })
                                  .Closed()
                                  .Clip(options_.fine_action)
                                  .Steps(40),
                              end_yaw));
  segments_.push_back(Phase("mw: let go", FromStart(gs)).Yaw(end_yaw).Hold(options_.release_steps));
  segments_.push_back(
      Phase("mw: up", FromStart(gs, Vector3d(0, 0, 0.06))).Yaw(end_yaw).Tol(0.02).Steps(20));

  // 2. Take the handle with the hand pointing into the oven, fingers closing along the oven's
  // x around the vertical bar (fingertips 1.6 cm short of the mug's wall).
  const double hand_yaw = YawForClosingAxis(std::atan2(lx[1], lx[0]));
  const Vector3d tilt = TiltToward(lx, kTiltRad, ly);
  const Vector3d approach = Eigen::AngleAxisd(tilt.norm(), tilt.normalized()) * Vector3d(0, 0, -1);
  const double handle_out = radius + kHandleBeyondRimPinchM;
  const double handle_up = kHandleUpFraction * GetAssetInfo(index.CategoryOf(object)).height_m;
  auto bar = [obj, handle_out, handle_up](const mjData* d) {
    return Vector3d(V3(d->xpos + 3 * obj) + handle_out * BodyAxis(d, obj, 0) +
                    Vector3d(0, 0, handle_up));
  };
  segments_.push_back(Phase("mw: behind handle",
                            [bar, approach, transit_z](const mjData* d) {
                              Vector3d t = bar(d) - 0.14 * approach;
                              t[2] = transit_z - 0.02;
                              return t;
                            })
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Tol(0.02)
                          .Steps(60));
  segments_.push_back(Phase("mw: face handle", expert::Offset(bar, -0.10 * approach))
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Tol(0.012)
                          .Steps(50));
  segments_.push_back(Phase("mw: fingers in", bar)
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Precise()
                          .Clip(0.4)
                          .Tol(0.008)
                          .Steps(40));
  segments_.push_back(Phase("mw: grasp handle", Latch(bar))
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Hold(options_.grasp_close_steps));

  // 3. Over the oven floor, in, down, let go, and straight back out.
  auto handle_hold = held();
  const double oven_floor = oven_pos[2] + kFloorTopM;
  const TargetFn at_grasp = Latch([obj](const mjData* d) { return V3(d->xpos + 3 * obj); });
  const Vector3d inside = oven_pos + kInsideYM * ly + kSideM * lx;
  segments_.push_back(Phase("mw: lift by handle",
                            [handle_hold, at_grasp, oven_floor](const mjData* d) {
                              const Vector3d s = at_grasp(d);
                              return handle_hold(d, Vector3d(s[0], s[1], oven_floor + 0.025));
                            })
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Clip(options_.fine_action)
                          .Tol(0.01)
                          .Steps(30));
  segments_.push_back(Phase("mw: push in",
                            [handle_hold, inside, oven_floor](const mjData* d) {
                              return handle_hold(
                                  d, Vector3d(inside[0], inside[1], oven_floor + 0.025));
                            })
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Clip(options_.fine_action)
                          .Precise()
                          .Tol(0.01)
                          .Steps(70));
  segments_.push_back(Phase("mw: set in",
                            [handle_hold, inside, oven_floor](const mjData* d) {
                              return handle_hold(
                                  d, Vector3d(inside[0], inside[1], oven_floor + 0.003));
                            })
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Closed()
                          .Clip(0.4)
                          .Tol(0.006)
                          .Steps(25));
  segments_.push_back(
      Phase("mw: release", FromStart(gs)).Yaw(hand_yaw).Tilt(tilt).Hold(options_.release_steps));
  segments_.push_back(Phase("mw: withdraw", FromStart(gs, -0.12 * ly))
                          .Yaw(hand_yaw)
                          .Tilt(tilt)
                          .Tol(0.02)
                          .Steps(30));
  last_yaw_ = hand_yaw;
}

}  // namespace foresight::sim
