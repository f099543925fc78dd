// Pick-and-place: grasp an object and put it on or in a region (drawers, baskets, racks).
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
using expert::kDrawerSlideOutM;
using expert::Latch;
using expert::Offset;
using expert::Phase;
using expert::PointSegmentDistance;
using expert::TargetFn;
using expert::V3;
using expert::WrapHalf;
using expert::WrapPi;
using expert::YawForClosingAxis;

void ScriptedExpert::AddPickPlace(const mjData* d, const std::string& object, const Atom& atom,
                                  const Vector3d* staging) {
  const SceneIndex& index = scene_->index();
  const TaskSpec& task = scene_->task();
  const std::string obj_cat = index.CategoryOf(object);
  const int obj = index.Entity(object).body_id;
  const expert::GraspSpec g = expert::GraspFor(obj_cat);
  const AssetInfo& obj_info = GetAssetInfo(obj_cat);
  const std::string& dest = atom.args[1];
  const bool in = !staging && (atom.predicate == "In" || atom.predicate == "in");
  const double table_z = scene_->arena_frame().support_top_z_m;

  // Grasp point and yaw, fixed at planning time in the object's frame (the object does not
  // move before it is grasped).
  const Vector3d obj_pos0 = V3(d->xpos + 3 * obj);
  const double obj_yaw0 = BodyYaw(d, obj);
  double hand_yaw = last_yaw_;
  Vector3d local = g.point;
  // Candidate grasps are scored by how far the hand's footprint (a 20 cm bar along the
  // closing axis, 4 cm above the grip) stays from taller neighbours.
  const double grip_top = obj_pos0[2] + g.point[2] + 0.03;
  std::vector<std::pair<Eigen::Vector2d, double>> obstacles;
  for (const auto* list : {&task.fixtures, &task.objects}) {
    for (const auto& inst : *list) {
      if (inst.name == object) continue;
      const int b = index.Entity(inst.name).body_id;
      const AssetInfo& info = GetAssetInfo(inst.category);
      const Vector3d q = V3(d->xpos + 3 * b);
      if (q[2] + info.height_m < grip_top) continue;
      if (q[2] < obj_pos0[2] - 0.01 &&
          (q.head<2>() - obj_pos0.head<2>()).norm() < info.horizontal_radius_m) {
        continue;  // the support under the object
      }
      obstacles.push_back({q.head<2>(), info.horizontal_radius_m});
    }
  }
  auto clearance_of = [&](const Eigen::Vector2d& p, double yaw, double radius_scale = 0.7) {
    const Eigen::Vector2d c(std::sin(yaw), -std::cos(yaw));
    double clearance = 0.3;
    for (const auto& [o, rad] : obstacles) {
      const double t = std::clamp((o - p).dot(c), -0.10, 0.10);
      clearance = std::min(clearance, (p + t * c - o).norm() - radius_scale * rad);
    }
    return clearance;
  };
  // A rim pinch off a high support (a cabinet top) is at the edge of the arm's reach: on the
  // way down the hand drifts outward, the elbow straightens past its singular point onto the
  // limit of joint 4, and from there the arm cannot pull the hand back in: it stays ~1 cm past
  // the rim point (a poor pinch) and past the carry waypoint over the destination, and the
  // phases run to their step limits (libero_spatial/9). There the hand takes the rim on the
  // side facing the robot with the hand leant outward, comes in slowly, and turns the object
  // on the way so that it holds the rim on the robot's side at the release too. (Not in an open
  // drawer: the drawer brings the object out to the robot.)
  const bool far_reach = g.rim_radius > 0 && obj_pos0[2] > table_z + 0.15 &&
                         !DrawerPullDirection(d, obj_pos0).has_value();
  const Eigen::Vector2d base =
      V3(d->xpos + 3 * scene_->model()->RequireId(mjOBJ_BODY, "robot0/base")).head<2>();
  if (g.rim_radius > 0 || g.free_yaw) {
    // Round objects: any yaw (and, for a rim pinch, either side of the rim); ties go to the
    // yaw nearest the current one (at the far reach: to the rim point nearest the robot).
    std::vector<double> yaws = {0.0, M_PI / 4, -M_PI / 4, M_PI / 2};
    if (far_reach) {
      const Eigen::Vector2d to_base = (base - obj_pos0.head<2>()).normalized();
      yaws.push_back(std::atan2(-to_base[0], to_base[1]));  // closing axis toward the robot
    }
    double best = -1e9;
    for (double yaw : yaws) {
      const double y = WrapHalf(yaw);
      const Eigen::Vector2d c(std::sin(y), -std::cos(y));
      for (double sgn : {1.0, -1.0}) {
        if (g.rim_radius <= 0 && sgn < 0) continue;
        const Eigen::Vector2d p = obj_pos0.head<2>() + sgn * g.rim_radius * c;
        const double score =
            clearance_of(p, y) -
            (far_reach ? (p - base).norm() : 0.02 * std::abs(WrapHalf(y - last_yaw_)));
        if (score > best) {
          best = score;
          hand_yaw = y;
          local = Vector3d(sgn * g.rim_radius * c[0], sgn * g.rim_radius * c[1], g.point[2]);
        }
      }
    }
  } else {
    const double max_skew = expert::MaxGraspSkew(obj_cat);
    const double nominal = WrapHalf(obj_yaw0 + g.yaw_local);
    hand_yaw = nominal;
    if (max_skew > 0) {
      double best = -1e9;
      for (double off : {0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45, 0.6, -0.6}) {
        if (std::abs(off) > max_skew + 1e-9) continue;
        const double y = WrapHalf(nominal + off);
        const double score =
            std::min(clearance_of(obj_pos0.head<2>(), y), 0.02) - 0.01 * std::abs(off);
        if (score > best) {
          best = score;
          hand_yaw = y;
        }
      }
    }
    const double cy = std::cos(obj_yaw0), sy = std::sin(obj_yaw0);
    local =
        Vector3d(cy * g.point[0] - sy * g.point[1], sy * g.point[0] + cy * g.point[1], g.point[2]);
    // A tall neighbour in line with the hand bar that the skew does not clear (the hand box
    // is 2.5 cm wide on each side of the bar; a carton's corner reaches its full radius): pinch
    // the box off centre along its long side, which moves the bar sideways past it
    // (libero_10/1: the milk carton behind the cream cheese or the butter).
    const double max_shift = expert::MaxGraspShift(obj_cat);
    const Eigen::Vector2d along(std::cos(nominal), std::sin(nominal));
    auto hand_clearance = [&](const Eigen::Vector2d& p, double y) {
      return clearance_of(p, y, 1.0) - 0.025;
    };
    if (max_shift > 0 && hand_clearance(obj_pos0.head<2>(), hand_yaw) < 0.005) {
      double best = -1e9;
      double best_shift = 0;
      for (double frac : {0.0, 0.5, -0.5, 1.0, -1.0}) {
        for (double off : {0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45}) {
          if (std::abs(off) > max_skew + 1e-9) continue;
          const double y = WrapHalf(nominal + off);
          const Eigen::Vector2d p = obj_pos0.head<2>() + frac * max_shift * along;
          const double score =
              std::min(hand_clearance(p, y), 0.01) - 0.01 * std::abs(off) - 0.005 * std::abs(frac);
          if (score > best) {
            best = score;
            hand_yaw = y;
            best_shift = frac * max_shift;
          }
        }
      }
      local.head<2>() += best_shift * along;
    }
  }
  const Vector3d grasp_offset = local;  // world-aligned offset from the object origin
  const double grasp_z = g.point[2];    // grip height above the object origin
  // At the far reach the fingers also lean 0.15 rad away from the robot (about the hand's x
  // axis, as the closing axis points at the robot): that brings the wrist, 21 cm above the
  // grip, 3 cm nearer the shoulder, clear of the elbow's singular point.
  const double kTilt = 0.15;
  auto tilt_at = [&](const Eigen::Vector2d& p) {
    if (!far_reach) return Vector3d(Vector3d::Zero());
    const Eigen::Vector2d o = (p - base).normalized();
    return Vector3d(kTilt * Vector3d(o[0], o[1], 0).cross(Vector3d::UnitZ()));
  };
  const Vector3d pick_tilt = tilt_at((obj_pos0 + grasp_offset).head<2>());

  // Where the object's origin should be released.
  TargetFn release;
  std::string dest_instance;
  bool drawer_dest = false;
  if (staging) {
    // Set down on the table where it was, only elsewhere.
    release = expert::Fixed(Vector3d(staging->x(), staging->y(), obj_pos0[2] + 0.008));
  } else if (IsRegionName(dest)) {
    dest_instance = InstanceOf(dest);
    const int site = index.Region(dest).site_id;
    const mjModel* m = m_;
    const ArticulationRule* rule = FindArticulationRule(index.CategoryOf(dest_instance));
    // Only a drawer with drawers above it (their handles overhang it).
    drawer_dest =
        in && rule && rule->per_region && dest.substr(dest_instance.size() + 1) != "top_region";
    // The closed drawers above stick their handles out 3.7 cm: lower the object just inside
    // the open drawer's front wall (7.9 cm out from the region centre), so it passes in front
    // of them.
    const double front_gap = 0.079 - obj_info.horizontal_radius_m + 0.001;
    const Vector3d drawer_shift =
        drawer_dest ? Vector3d(-front_gap * BodyAxis(d, index.Entity(dest_instance).body_id, 1))
                    : Vector3d::Zero();
    release = [site, m, in, drawer_shift](const mjData* d) {
      const Vector3d c = V3(d->site_xpos + 3 * site);
      const mjtNum* xm = d->site_xmat + 9 * site;
      const mjtNum* s = m->site_size + 3 * site;
      // World z half-extent of the (possibly rotated) site box.
      const double hz = std::abs(xm[6]) * s[0] + std::abs(xm[7]) * s[1] + std::abs(xm[8]) * s[2];
      const double z = in ? c[2] - hz + 0.02 : c[2] + s[2] + 0.015;
      return Vector3d(Vector3d(c[0], c[1], z) + drawer_shift);
    };
  } else {
    dest_instance = dest;
    const int b = index.Entity(dest).body_id;
    const double h = GetAssetInfo(index.CategoryOf(dest)).height_m;
    release = [b, h](const mjData* d) {
      const Vector3d c = V3(d->xpos + 3 * b);
      return Vector3d(c[0], c[1], c[2] + h + 0.008);
    };
  }
  const Vector3d rel0 = release(d);
  // Obstacle tops along the carry path and at both ends set the carry height.
  double top = std::max(obj_pos0[2], rel0[2]);
  const std::string dest_cat = staging ? std::string() : index.CategoryOf(dest_instance);
  double container_top = -1e9;  // the hand must stay above a container's walls
  for (const auto* list : {&task.fixtures, &task.objects}) {
    for (const auto& inst : *list) {
      if (inst.name == object) continue;
      const AssetInfo& info = GetAssetInfo(inst.category);
      const Vector3d q = V3(d->xpos + 3 * index.Entity(inst.name).body_id);
      const double inst_top = q[2] + info.height_m;
      if (inst.name == dest_instance) {
        if (dest_cat != "microwave") top = std::max(top, inst_top);
        if (in && dest_cat != "microwave" && dest_cat != "wooden_cabinet" &&
            dest_cat != "white_cabinet") {
          container_top = inst_top;
        }
        continue;
      }
      const double dist = PointSegmentDistance(q.head<2>(), obj_pos0.head<2>(), rel0.head<2>());
      if (dist < 0.6 * info.horizontal_radius_m + obj_info.horizontal_radius_m + 0.02) {
        top = std::max(top, inst_top);
      }
    }
  }
  // Carry with the object's bottom 4 cm above every obstacle (at least 8 cm above the table).
  const double carry_z = std::max(top + 0.04, table_z + 0.08);
  // Release no lower than where the hand stays above the container's walls.
  const double min_release_z = container_top - 0.03 - grasp_z;

  const int site = grip_site_;
  auto grasp_world = [obj, grasp_offset](const mjData* d) {
    return Vector3d(V3(d->xpos + 3 * obj) + grasp_offset);
  };
  const double yaw0 = hand_yaw;

  // Rise first when the hand is low (after a previous subgoal), high enough that the open
  // fingers pass over everything between the hand and the grasp point (a container the hand
  // just left included: dragging a finger over its wall shoves it).
  auto transit_z = std::make_shared<double>(NAN);
  {
    const double min_z = std::max(obj_pos0[2] + grasp_z + 0.10, table_z + 0.12);
    std::vector<std::pair<int, std::pair<double, double>>> others;  // body, (height, radius)
    for (const auto* list : {&task.fixtures, &task.objects}) {
      for (const auto& inst : *list) {
        if (inst.name == object) continue;
        const AssetInfo& info = GetAssetInfo(inst.category);
        others.push_back(
            {index.Entity(inst.name).body_id, {info.height_m, info.horizontal_radius_m}});
      }
    }
    auto start = std::make_shared<Vector3d>(Vector3d::Constant(NAN));
    auto rise = [start, site, min_z, transit_z, others, grasp_world](const mjData* d) {
      if (std::isnan((*start)[0])) {
        *start = V3(d->site_xpos + 3 * site);
        const Eigen::Vector2d a = start->head<2>(), b = grasp_world(d).head<2>();
        double top = -1e9;
        for (const auto& [body, hr] : others) {
          const Vector3d q = V3(d->xpos + 3 * body);
          if (PointSegmentDistance(q.head<2>(), a, b) < 0.7 * hr.second + 0.06) {
            top = std::max(top, q[2] + hr.first);
          }
        }
        *transit_z = std::max(min_z, top + 0.05);
      }
      return Vector3d((*start)[0], (*start)[1], std::max((*start)[2], *transit_z));
    };
    segments_.push_back(Phase("rise", rise).Tol(0.03).Steps(30));
  }
  // Above the grasp point at the transit height, then straight down, and close.
  auto above = [grasp_world, transit_z](const mjData* d) {
    const Vector3d g = grasp_world(d);
    const double z = std::isnan(*transit_z) ? g[2] + 0.08 : std::max(g[2] + 0.08, *transit_z);
    return Vector3d(g[0], g[1], z);
  };
  // At the far reach the hand settles above the rim point before going down (it would carry
  // its speed outward, past the elbow's singular point).
  segments_.push_back(Phase("approach " + object, above)
                          .Yaw(yaw0)
                          .Tilt(pick_tilt)
                          .Tol(far_reach ? 0.005 : 0.015)
                          .Steps(70));
  // The descent's action clip scales the xy correction down with the large z error, and the
  // hand still carries the approach's speed: it can come down over 1 cm off, landing a finger on
  // the object's top (a can knocked over, a box shoved). The fingertips (1.1 cm below the grip)
  // wait 1.2 cm above the top until the xy error is under the phase's 6 mm tolerance (so the
  // phase cannot end there), going back up over 8 mm; for 1 s at most, since at the far reach
  // the hand can settle just over 6 mm off. A rim pinch goes straight down, as before: its
  // fingers straddle a thin wall (and with the hover, libero_10/3's bowl more often sat where
  // the bottom drawer then jammed on closing).
  const double hover_z = g.rim_radius > 0 ? -1e9 : obj_pos0[2] + obj_info.height_m + 0.023;
  auto hovering = std::make_shared<bool>(true);
  auto hover_until = std::make_shared<double>(NAN);
  auto descend = [grasp_world, site, hover_z, hovering, hover_until, far_reach](const mjData* d) {
    if (std::isnan(*hover_until)) *hover_until = d->time + 1.0;
    Vector3d g = grasp_world(d);
    const Vector3d hand = V3(d->site_xpos + 3 * site);
    const double e = (hand - g).head<2>().norm();
    // At the far reach the hand drifts outward on a fast way down (and the clip scales the
    // xy correction down): a target at most 1.5 cm below keeps the correction at full strength.
    if (far_reach) g[2] = std::max(g[2], hand[2] - 0.015);
    if (e > 0.008) *hovering = true;
    if (e < 0.006) *hovering = false;
    if (*hovering && d->time < *hover_until) g[2] = std::max(g[2], hover_z);
    return g;
  };
  segments_.push_back(Phase("descend", descend)
                          .Yaw(yaw0)
                          .Tilt(pick_tilt)
                          .Clip(options_.fine_action)
                          .Tol(0.006)
                          .Steps(g.rim_radius > 0 ? 40 : 50));
  segments_.push_back(Phase("grasp", Latch(grasp_world))
                          .Yaw(yaw0)
                          .Tilt(pick_tilt)
                          .Closed()
                          .Clip(options_.fine_action)
                          .Hold(options_.grasp_close_steps));

  // Object-space control: the hand goes to `goal` minus the object's offset from the grip site,
  // measured once when the grasp closes (a fixed offset: a slipped or missed grasp cannot make
  // the target run away). A round object may be turned in the hand on the way: its offset turns
  // with the hand.
  auto offset = std::make_shared<Vector3d>(Vector3d::Constant(NAN));
  auto grasp_hand_yaw = std::make_shared<double>(NAN);
  auto object_target = [obj, site, offset, grasp_hand_yaw](const mjData* d, const Vector3d& goal) {
    const double yaw = HandYawOf(d->site_xmat + 9 * site);
    if (std::isnan((*offset)[0])) {
      *offset = V3(d->xpos + 3 * obj) - V3(d->site_xpos + 3 * site);
      *grasp_hand_yaw = yaw;
    }
    const Eigen::AngleAxisd turn(WrapPi(yaw - *grasp_hand_yaw), Vector3d::UnitZ());
    return Vector3d(goal - turn * *offset);
  };
  // An object in an open drawer may sit partly under the cabinet's top: lifted straight up,
  // its far rim catches under the panel and it slips out of the fingers (libero_spatial/4).
  // It first slides toward the drawer front.
  const TargetFn object_pos = [obj](const mjData* d) { return V3(d->xpos + 3 * obj); };
  if (const std::optional<Vector3d> out = DrawerPullDirection(d, obj_pos0)) {
    const TargetFn slid = Offset(Latch(object_pos), kDrawerSlideOutM * *out + Vector3d(0, 0, 0.01));
    auto slide_out = [slid, object_target](const mjData* d) { return object_target(d, slid(d)); };
    segments_.push_back(Phase("lift: slide out", slide_out)
                            .Yaw(yaw0)
                            .Closed()
                            .Clip(options_.fine_action)
                            .Tol(0.01)
                            .Steps(30));
  }
  const TargetFn lift_start = Latch(object_pos);
  auto lift = [lift_start, object_target, carry_z](const mjData* d) {
    const Vector3d start = lift_start(d);
    return object_target(d, Vector3d(start[0], start[1], carry_z));
  };
  segments_.push_back(Phase("lift", lift).Yaw(yaw0).Tilt(pick_tilt).Closed().Tol(0.02).Steps(50));

  // The yaw the object should have when placed.
  double place_yaw = yaw0;
  if (obj_cat == "black_book" && dest_cat == "desk_caddy") {
    // Book thickness (local x) along the caddy's local x: closing axis along caddy x.
    place_yaw = YawForClosingAxis(BodyYaw(d, index.Entity(dest_instance).body_id));
  }
  if (drawer_dest && (g.free_yaw || g.rim_radius > 0)) {
    // Into an open drawer below closed ones: the hand bar runs along the drawer front, so the
    // hand stays clear of the handles above.
    const Vector3d lx = BodyAxis(d, index.Entity(dest_instance).body_id, 0);
    place_yaw = YawForClosingAxis(std::atan2(lx[1], lx[0]));
  }
  if (far_reach && !drawer_dest) {
    const Eigen::Vector2d held = grasp_offset.head<2>();
    const Eigen::Vector2d want = base - rel0.head<2>();
    place_yaw += std::atan2(held[0] * want[1] - held[1] * want[0], held.dot(want));
  }
  const Vector3d place_tilt = tilt_at(rel0.head<2>());
  auto over_release = [release, object_target, carry_z](const mjData* d) {
    const Vector3d r = release(d);
    return object_target(d, Vector3d(r[0], r[1], carry_z));
  };
  auto at_release = [release, object_target, min_release_z](const mjData* d) {
    Vector3d r = release(d);
    r[2] = std::max(r[2], min_release_z);
    return object_target(d, r);
  };
  segments_.push_back(Phase("carry", over_release)
                          .Yaw(place_yaw)
                          .Tilt(place_tilt)
                          .Closed()
                          .Tol(drawer_dest ? 0.006 : 0.012)
                          .Precise(drawer_dest)
                          .Steps(90));
  segments_.push_back(Phase("lower", at_release)
                          .Yaw(place_yaw)
                          .Tilt(place_tilt)
                          .Closed()
                          .Clip(options_.fine_action)
                          .Precise(drawer_dest)
                          .Steps(50));
  segments_.push_back(Phase("release", FromStart(site))
                          .Yaw(place_yaw)
                          .Tilt(place_tilt)
                          .Hold(options_.release_steps));
  last_yaw_ = place_yaw;
  AddRetreat(0.10);
}

}  // namespace foresight::sim
