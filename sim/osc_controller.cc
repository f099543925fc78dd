#include "sim/osc_controller.h"

#include <algorithm>
#include <cmath>

namespace foresight::sim {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat67 = Eigen::Matrix<double, 6, 7>;

// numpy.linalg.pinv with its default rcond (1e-15 relative to the largest singular value).
template <typename M>
M PseudoInverse(const M& a) {
  Eigen::JacobiSVD<M> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  const double cutoff = 1e-15 * (s.size() > 0 ? s(0) : 0.0);
  typename Eigen::JacobiSVD<M>::SingularValuesType inv = s;
  for (int i = 0; i < s.size(); ++i) inv(i) = s(i) > cutoff ? 1.0 / s(i) : 0.0;
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

Mat3 SiteRotation(const mjData* d, int site) {
  const mjtNum* r = d->site_xmat + 9 * site;  // row-major
  Mat3 out;
  out << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return out;
}

double Clip1(double x) { return std::clamp(x, -1.0, 1.0); }
double Sign(double x) { return (x > 0) - (x < 0); }

}  // namespace

OscController::OscController(const Model& model, OscConfig config)
    : model_(&model), config_(config) {
  const int nv = model.raw()->nv;
  jacp_.resize(3 * nv);
  jacr_.resize(3 * nv);
  full_m_.resize(static_cast<size_t>(nv) * nv);
}

void OscController::SetGoal(const mjData* d, const Action& action) {
  const int site = model_->robot().grip_site;
  const mjtNum* p = d->site_xpos + 3 * site;
  goal_pos_ = Vec3(p[0], p[1], p[2]) +
              config_.pos_scale_m * Vec3(Clip1(action[0]), Clip1(action[1]), Clip1(action[2]));
  const Vec3 rot =
      config_.rot_scale_rad * Vec3(Clip1(action[3]), Clip1(action[4]), Clip1(action[5]));
  const double angle = rot.norm();
  Mat3 delta = Mat3::Identity();
  if (angle > 1e-12) delta = Eigen::AngleAxisd(angle, rot / angle).toRotationMatrix();
  goal_rot_ = delta * SiteRotation(d, site);
}

std::array<double, 2> OscController::FingerTargets(double gripper_command) {
  // robosuite maps the normalised command onto each actuator's ctrlrange: finger 1 gets
  // -command on [0, 0.04], finger 2 +command on [-0.04, 0].
  const double half = kFingerOpenM / 2;
  return {half - half * gripper_command, -half + half * gripper_command};
}

void OscController::ComputeAndApply(mjData* d, double gripper_action, ControllerState* state) {
  const mjModel* m = model_->raw();
  const RobotIds& ids = model_->robot();
  const int nv = m->nv;
  const int site = ids.grip_site;

  mj_jacSite(m, d, jacp_.data(), jacr_.data(), site);
  mj_fullM(m, full_m_.data(), d->qM);
  Mat67 j;
  Mat7 mass;
  Vec7 q, qd, bias;
  for (int c = 0; c < 7; ++c) {
    const int dc = ids.arm_dof_adr[c];
    for (int r = 0; r < 3; ++r) {
      j(r, c) = jacp_[r * nv + dc];
      j(r + 3, c) = jacr_[r * nv + dc];
    }
    for (int r = 0; r < 7; ++r) mass(r, c) = full_m_[ids.arm_dof_adr[r] * nv + dc];
    q(c) = d->qpos[ids.arm_qpos_adr[c]];
    qd(c) = d->qvel[dc];
    bias(c) = d->qfrc_bias[dc];
  }
  const auto jp = j.topRows<3>();
  const auto jr = j.bottomRows<3>();

  const mjtNum* p = d->site_xpos + 3 * site;
  const Vec3 pos(p[0], p[1], p[2]);
  const Mat3 rot = SiteRotation(d, site);
  const Vec3 pos_err = goal_pos_ - pos;
  const Vec3 ori_err =
      0.5 * (rot.col(0).cross(goal_rot_.col(0)) + rot.col(1).cross(goal_rot_.col(1)) +
             rot.col(2).cross(goal_rot_.col(2)));
  const Vec3 vel = jp * qd;
  const Vec3 ang_vel = jr * qd;

  const double kd = 2.0 * std::sqrt(config_.kp) * config_.damping_ratio;
  const Vec3 force = config_.kp * pos_err - kd * vel;
  const Vec3 torque = config_.kp * ori_err - kd * ang_vel;

  const Mat7 mass_inv = mass.llt().solve(Mat7::Identity());
  const Eigen::Matrix<double, 6, 6> lambda_full =
      PseudoInverse<Eigen::Matrix<double, 6, 6>>(j * mass_inv * j.transpose());
  const Mat3 lambda_pos = PseudoInverse<Mat3>(jp * mass_inv * jp.transpose());
  const Mat3 lambda_ori = PseudoInverse<Mat3>(jr * mass_inv * jr.transpose());

  Eigen::Matrix<double, 6, 1> wrench;
  wrench << lambda_pos * force, lambda_ori * torque;
  Vec7 tau = j.transpose() * wrench + bias;

  // Null-space posture torque (robosuite nullspace_torques).
  const Eigen::Matrix<double, 7, 6> jbar = mass_inv * j.transpose() * lambda_full;
  const Mat7 nullspace = Mat7::Identity() - jbar * j;
  Vec7 q0;
  for (int i = 0; i < 7; ++i) q0(i) = state->posture_target[i];
  const double null_kd = 2.0 * std::sqrt(config_.null_kp);
  const Vec7 posture = mass * (config_.null_kp * (q0 - q) - null_kd * qd);
  tau += nullspace.transpose() * posture;

  for (int i = 0; i < 7; ++i) {
    const int a = ids.arm_actuators[i];
    const mjtNum* range = m->actuator_ctrlrange + 2 * a;
    d->ctrl[a] = m->actuator_ctrllimited[a] ? std::clamp(tau(i), range[0], range[1]) : tau(i);
  }

  state->gripper_command =
      Clip1(state->gripper_command + config_.gripper_speed * Sign(gripper_action));
  const auto targets = FingerTargets(state->gripper_command);
  d->ctrl[ids.finger_actuators[0]] = targets[0];
  d->ctrl[ids.finger_actuators[1]] = targets[1];
}

std::array<double, 3> QuatToAxisAngle(const mjtNum quat_wxyz[4]) {
  const double w = std::clamp(static_cast<double>(quat_wxyz[0]), -1.0, 1.0);
  const double den = std::sqrt(1.0 - w * w);
  // numpy.isclose(den, 0.0) with its default atol 1e-8.
  if (den <= 1e-8) return {0.0, 0.0, 0.0};
  const double s = 2.0 * std::acos(w) / den;
  return {quat_wxyz[1] * s, quat_wxyz[2] * s, quat_wxyz[3] * s};
}

}  // namespace foresight::sim
