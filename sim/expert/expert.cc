// The expert's control loop (segments to actions) and the plan's order of subgoals; the
// skills that expand each subgoal into phases are in skills.cc.
#include "sim/expert/expert.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/expert/primitives.h"
#include "sim/predicates/articulation.h"

namespace foresight::sim {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using expert::V3;
using expert::WrapHalf;

double HandYawOf(const mjtNum* xmat) { return std::atan2(xmat[3], xmat[0]); }

Matrix3d DownRotation(double yaw_rad, const Vector3d& tilt) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Matrix3d r;
  r.col(0) = Vector3d(c, s, 0);
  r.col(1) = Vector3d(s, -c, 0);
  r.col(2) = Vector3d(0, 0, -1);
  const double angle = tilt.norm();
  if (angle > 1e-12) r = Eigen::AngleAxisd(angle, tilt / angle).toRotationMatrix() * r;
  return r;
}

std::array<double, 6> PoseAction(const Vector3d& pos, const Matrix3d& rot,
                                 const Vector3d& target_pos, const Matrix3d& target_rot,
                                 double pos_gain, double rot_gain, double max_action) {
  Vector3d dp = pos_gain * (target_pos - pos) / 0.05;
  const Eigen::AngleAxisd err(target_rot * rot.transpose());
  Vector3d dr = rot_gain * err.angle() * err.axis() / 0.5;
  const double mp = dp.cwiseAbs().maxCoeff(), mr = dr.cwiseAbs().maxCoeff();
  if (mp > max_action) dp *= max_action / mp;
  if (mr > 1.0) dr *= 1.0 / mr;
  return {dp[0], dp[1], dp[2], dr[0], dr[1], dr[2]};
}

ScriptedExpert::ScriptedExpert(std::shared_ptr<const TaskScene> scene, ExpertOptions options)
    : scene_(std::move(scene)), options_(options) {
  m_ = scene_->model()->raw();
  grip_site_ = scene_->model()->robot().grip_site;
}

Vector3d ScriptedExpert::Grip(const mjData* d) const { return V3(d->site_xpos + 3 * grip_site_); }

double ScriptedExpert::HandYaw(const mjData* d) const {
  return HandYawOf(d->site_xmat + 9 * grip_site_);
}

void ScriptedExpert::Reset(const mjData* d) {
  segments_.clear();
  segment_ = 0;
  segment_steps_ = 0;
  last_yaw_ = WrapHalf(HandYaw(d));
  PlanAtoms(d);
}

std::string ScriptedExpert::phase() const {
  return finished() ? std::string("done") : segments_[segment_].name;
}

Action ScriptedExpert::Act(const mjData* d) {
  // Advance past finished segments (at most a few per step).
  while (!finished()) {
    const ExpertSegment& s = segments_[segment_];
    const Vector3d target = s.target(d);
    const double yaw = s.yaw ? s.yaw(d) : last_yaw_;
    const bool reached = (target - Grip(d)).norm() < s.tol_m &&
                         std::abs(WrapHalf(yaw - HandYaw(d))) < options_.yaw_tol_rad;
    bool end = false;
    if (segment_steps_ >= s.max_steps) {
      end = true;
    } else if (segment_steps_ >= s.min_steps) {
      if (s.done && s.done(d)) end = true;
      if (s.require_reach && reached) end = true;
    }
    if (!end) break;
    last_yaw_ = yaw;
    ++segment_;
    segment_steps_ = 0;
    if (!(s.precise && segment_ < segments_.size() && segments_[segment_].precise)) {
      integral_.setZero();
    }
  }
  Action a{0, 0, 0, 0, 0, 0, -1};
  if (finished()) return a;
  const ExpertSegment& s = segments_[segment_];
  Vector3d target = s.target(d);
  if (s.precise) {
    Vector3d e = target - Grip(d);
    e[2] = 0;
    integral_ += 0.3 * e;
    const double n = integral_.norm();
    if (n > 0.02) integral_ *= 0.02 / n;
    target += integral_;
  }
  const double yaw = s.yaw ? s.yaw(d) : last_yaw_;
  const Vector3d tilt = s.tilt ? s.tilt(d) : Vector3d::Zero();
  Matrix3d rot;
  const mjtNum* xm = d->site_xmat + 9 * grip_site_;
  rot << xm[0], xm[1], xm[2], xm[3], xm[4], xm[5], xm[6], xm[7], xm[8];
  // Of the two equivalent yaws (the gripper is symmetric) take the one nearer the hand's.
  // Past +-2 rad the wrist (joint 7, +-2.9 rad) runs into its limit and the hand stops
  // tracking: take the other one there.
  double y = HandYaw(d) + WrapHalf(yaw - HandYaw(d));
  if (!s.exact_yaw && y > 2.0) y -= M_PI;
  if (!s.exact_yaw && y < -2.0) y += M_PI;
  const auto arm = PoseAction(Grip(d), rot, target, DownRotation(y, tilt), options_.pos_gain,
                              options_.rot_gain, s.max_action);
  for (int k = 0; k < 6; ++k) a[k] = arm[k];
  a[6] = s.gripper > 0 ? 1.0 : -1.0;
  ++segment_steps_;
  return a;
}

// ---------------------------------------------------------------------------------------------
// Planning from goal atoms.

void ScriptedExpert::PlanAtoms(const mjData* d) {
  const TaskSpec& task = scene_->task();
  const SceneIndex& index = scene_->index();
  const auto& atoms = scene_->goal().atoms();
  const auto values = scene_->goal().AtomValues(m_, d);
  // Order: TurnOn first, Open, then placements, Close last (put the bowl in, then close).
  auto rank = [](const Atom& a) {
    std::string p = a.predicate;
    std::transform(p.begin(), p.end(), p.begin(), ::tolower);
    if (p == "turnon" || p == "turnoff") return 0;
    if (p == "open") return 1;
    if (p == "close") return 3;
    return 2;
  };
  std::vector<size_t> order(atoms.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rank(atoms[a]) < rank(atoms[b]); });
  for (size_t i : order) {
    const Atom& atom = atoms[i];
    if (values[i]) continue;  // already true (e.g. "stove starts on")
    std::string p = atom.predicate;
    std::transform(p.begin(), p.end(), p.begin(), ::tolower);
    if (p == "turnon") {
      AddTurnOn(d, atom.args[0]);
    } else if (p == "open") {
      AddOpenDrawer(d, atom.args[0]);
    } else if (p == "close") {
      const std::string cat = index.CategoryOf(InstanceOf(atom.args[0]));
      if (cat == "microwave") {
        AddCloseDoor(d, atom.args[0]);
      } else {
        AddCloseDrawer(d, atom.args[0]);
      }
    } else if (p == "on" || p == "in") {
      const std::string& obj = atom.args[0];
      const std::string& dest = atom.args[1];
      const std::string obj_cat = index.CategoryOf(obj);
      if (obj_cat == "plate" && IsRegionName(dest)) {
        AddPush(d, obj, dest);
        continue;
      }
      if (IsRegionName(dest) && index.CategoryOf(InstanceOf(dest)) == "microwave" &&
          obj_cat.find("mug") != std::string::npos) {
        AddPlaceInMicrowave(d, obj, dest);
        continue;
      }
      // In(obj, drawer region) of a closed drawer: open it first.
      if (IsRegionName(dest)) {
        const std::string cat = index.CategoryOf(InstanceOf(dest));
        const ArticulationRule* rule = FindArticulationRule(cat);
        if (rule && rule->per_region && m_->nbody > 0 &&
            scene_->model()->Id(mjOBJ_JOINT, dest + "/joint") >= 0) {
          const ArticulationRef art = index.Articulation(dest);
          if (d->qpos[art.qpos_adr[0]] > -0.10) {
            // An object under the drawer's path would be roofed over by the open drawer:
            // move it aside first.
            Vector3d spot;
            if (StagingSpot(d, obj, dest, &spot)) AddPickPlace(d, obj, atom, &spot);
            AddOpenDrawer(d, dest);
          } else if (dest.substr(InstanceOf(dest).size() + 1) != "top_region") {
            AddWidenDrawer(d, dest);
          }
        }
      }
      AddPickPlace(d, obj, atom);
    } else {
      FS_CHECK(false, task.id, ": the scripted expert cannot plan ", AtomToString(atom));
    }
  }
}

}  // namespace foresight::sim
