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
using expert::Offset;
using expert::Phase;
using expert::TiltToward;
using expert::V3;
using expert::WrapPi;
using expert::YawForClosingAxis;

namespace {
// Leg 1 (away from a fixture): the hand tilted so the wrist leans 0.5 rad ahead of the
// fingertips; its 20 cm body and the forearm then stay over the plate, clear of the cabinet's
// drawer handles. Grip site 2.5 cm above the plate base: the tilted fingertips 1 cm above the
// table, below the rim's outer lip (1.55 to 1.9 cm).
constexpr double kTiltRad = 0.5;
constexpr double kLeg1GripZ = 0.025;
// Leg 2 (toward the goal): vertical fingers, tips 6.6 mm above the table.
constexpr double kLeg2GripZ = 0.018;
// Grip site behind the plate's edge; the hand backs off this much more to turn between legs.
constexpr double kBackM = 0.010;
constexpr double kTurnBackM = 0.015;
// A fixture whose footprint comes this close to the hand's first spot gets leg 1, which
// moves the plate this far.
constexpr double kFixtureMarginM = 0.05;
constexpr double kLeg1M = 0.035;
// End points keep this far inside the region (pushes land within ~1.5 cm), and more room
// than a plate radius from other objects is worth nothing more.
constexpr double kRegionMarginM = 0.025;
constexpr double kEnoughRoomM = 0.069;
// Lateral offset of the hand from the plate-goal line at which it stops pushing on.
constexpr double kLateralM = 0.015;
}  // namespace

void ScriptedExpert::AddPush(const mjData* d, const std::string& object,
                             const std::string& region) {
  const SceneIndex& index = scene_->index();
  const TaskSpec& task = scene_->task();
  const int obj = index.Entity(object).body_id;
  const int site = index.Region(region).site_id;
  const double radius = GetAssetInfo(index.CategoryOf(object)).horizontal_radius_m;
  const Vector3d p0 = V3(d->xpos + 3 * obj);
  // The end point: of the region's points, the one that leaves the plate most room from the
  // other objects it would shove along (the cream cheese jams between plate and stove), on
  // the shortest push.
  Vector3d goal = V3(d->site_xpos + 3 * site);
  {
    const Vector3d c = goal;
    const mjtNum* r = d->site_xmat + 9 * site;
    const Vector3d ax(r[0], r[3], r[6]), ay(r[1], r[4], r[7]);
    const double hx = std::max(0.0, m_->site_size[3 * site] - kRegionMarginM);
    const double hy = std::max(0.0, m_->site_size[3 * site + 1] - kRegionMarginM);
    double best = -1e9;
    for (int i = 0; i <= 4; ++i) {
      for (int j = 0; j <= 4; ++j) {
        const Vector3d q = c + hx * (i / 2.0 - 1) * ax + hy * (j / 2.0 - 1) * ay;
        double room = 1e9;
        for (const auto& inst : task.objects) {
          if (inst.name == object) continue;
          const int b = index.Entity(inst.name).body_id;
          room = std::min(room, (V3(d->xpos + 3 * b) - q).head<2>().norm() -
                                    GetAssetInfo(inst.category).horizontal_radius_m);
        }
        const double score = std::min(room, kEnoughRoomM) - 0.2 * (q - p0).head<2>().norm();
        if (score > best) {
          best = score;
          goal = q;
        }
      }
    }
  }
  auto flat_unit = [](Vector3d v) {
    v[2] = 0;
    return Vector3d(v.normalized());
  };
  const Vector3d dir = flat_unit(goal - p0);
  const double z1 = p0[2] + kLeg1GripZ, z2 = p0[2] + kLeg2GripZ;
  const double back = radius + kBackM;
  // Fingers closing across the push: the closed pair is a flat face toward the plate.
  auto yaw_for = [](const Vector3d& u) {
    return YawForClosingAxis(std::atan2(u[1], u[0]) + M_PI / 2);
  };
  auto behind = [obj, back](const Vector3d& u, double extra, double z) {
    return [obj, u, back, extra, z](const mjData* d) {
      const Vector3d p = V3(d->xpos + 3 * obj) - (back + extra) * u;
      return Vector3d(p[0], p[1], z);
    };
  };

  // A fixture right behind the plate (the cabinet's drawer handles leave the hand ~3 cm) leaves
  // no room for the 20 cm hand across an oblique push: first push the plate straight away from
  // it, with the hand parallel to its front, then turn toward the goal.
  Vector3d first = dir;
  const Vector3d spot = p0 - back * dir;
  for (const auto& inst : task.fixtures) {
    const Vector3d q = V3(d->xpos + 3 * index.Entity(inst.name).body_id);
    const double r = GetAssetInfo(inst.category).horizontal_radius_m;
    const Vector3d away = flat_unit(p0 - q);
    if ((spot - q).head<2>().norm() - r < kFixtureMarginM && away.dot(dir) > 0.5) {
      first = away;
      break;
    }
  }
  const bool two_legs = first != dir;
  const Vector3d tilt = TiltToward(Vector3d(-first[1], first[0], 0), kTiltRad, -first);
  // The hand turns by the angle between the legs while pushing: of the two equivalent yaws of
  // the first leg take the one from which that turn stays clear of the wrist's limit (past
  // +-2 rad the controller swaps to the other yaw, a half turn in mid-push), and wind the
  // wrist there on the way over, at most 1.2 rad at a time so that no other yaw is nearer.
  const Vector3d rest0 = flat_unit(goal - (p0 + (two_legs ? kLeg1M : 0.0) * first));
  const double turn = WrapPi(std::atan2(rest0[1], rest0[0]) - std::atan2(first[1], first[0]));
  double yaw1 = yaw_for(first);
  for (double k : {-M_PI, M_PI}) {
    if (std::abs(yaw1 + k + 0.5 * turn) < std::abs(yaw1 + 0.5 * turn)) yaw1 += k;
  }
  ExpertSegment over = Phase("push: behind", Offset(behind(first, 0, z1), Vector3d(0, 0, 0.08)))
                           .Tilt(tilt)
                           .Closed()
                           .Tol(0.015)
                           .Steps(70);
  const int grip = grip_site_;
  over.yaw = [grip, yaw1](const mjData* d) {
    const double now = HandYawOf(d->site_xmat + 9 * grip);
    return now + std::clamp(yaw1 - now, -1.2, 1.2);
  };
  segments_.push_back(over);
  segments_.push_back(Phase("push: down", behind(first, 0, z1))
                          .Yaw(yaw1)
                          .Tilt(tilt)
                          .Closed()
                          .Clip(options_.fine_action)
                          .Steps(40));
  if (two_legs) {
    auto moved = [obj, p0, first](const mjData* d) {
      return (V3(d->xpos + 3 * obj) - p0).dot(first) >= kLeg1M;
    };
    auto clear = [obj, first, back, z1](const mjData* d) {
      const Vector3d p = V3(d->xpos + 3 * obj) - (back - 0.04) * first;
      return Vector3d(p[0], p[1], z1);
    };
    segments_.push_back(
        Phase("push: clear", clear).Yaw(yaw1).Tilt(tilt).Closed().Clip(0.5).Until(moved).Steps(60));
  }
  // The flat face moves the plate along its normal whatever part of it touches the rim: the
  // hand turns to keep that normal on the plate-goal line.
  auto to_goal = [obj, goal, flat_unit](const mjData* d) {
    const Vector3d to = goal - V3(d->xpos + 3 * obj);
    return to.head<2>().norm() > 1e-6 ? flat_unit(to) : Vector3d(1, 0, 0);
  };
  auto steer = [to_goal, yaw_for](ExpertSegment s) {
    s.yaw = [to_goal, yaw_for](const mjData* d) { return yaw_for(to_goal(d)); };
    return s;
  };
  if (two_legs) {
    auto turn_spot = [obj, back, to_goal, z2](const mjData* d) {
      const Vector3d p = V3(d->xpos + 3 * obj) - (back + kTurnBackM) * to_goal(d);
      return Vector3d(p[0], p[1], z2);
    };
    segments_.push_back(steer(
        Phase("push: turn", turn_spot).Closed().Clip(options_.fine_action).Tol(0.01).Steps(25)));
  }
  // Aim the hand at the spot behind the goal. Off the plate-goal line the face slides along
  // the rim and drags the plate sideways: there it gets back on the line before pushing on.
  auto push = [obj, goal, back, z2, grip](const mjData* d) {
    const Vector3d p = V3(d->xpos + 3 * obj);
    Vector3d to = goal - p;
    to[2] = 0;
    const double dist = to.norm();
    const Vector3d u = dist > 1e-6 ? Vector3d(to / dist) : Vector3d(1, 0, 0);
    const Vector3d side(-u[1], u[0], 0);
    const double off = std::abs((V3(d->site_xpos + 3 * grip) - p).dot(side));
    const double go = std::clamp(1.0 - off / kLateralM, -0.3, 1.0);
    const Vector3d step = p - back * u + u * go * std::min(dist, 0.04);
    return Vector3d(step[0], step[1], z2);
  };
  auto arrived = [obj, goal](const mjData* d) {
    return (V3(d->xpos + 3 * obj).head<2>() - goal.head<2>()).norm() < 0.01;
  };
  segments_.push_back(steer(Phase("push", push).Closed().Clip(0.5).Until(arrived).Steps(150)));
  AddRetreat(0.08);
}

}  // namespace foresight::sim
