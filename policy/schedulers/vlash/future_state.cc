#include "policy/schedulers/vlash/future_state.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace foresight {
namespace {

using Quat = std::array<double, 4>;  // w, x, y, z

double Clip1(double v) { return std::clamp(v, -1.0, 1.0); }

Quat FromAxisAngle(double x, double y, double z) {
  const double angle = std::sqrt(x * x + y * y + z * z);
  if (angle < 1e-12) return {1, 0.5 * x, 0.5 * y, 0.5 * z};  // first order; renormalised below
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), x * s, y * s, z * s};
}

Quat Mul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

std::array<double, 3> ToAxisAngle(Quat q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q) v /= n;
  // No flip to w >= 0: the observation writes robosuite's 2 acos(w) (angles up to 2 pi, sign as
  // MuJoCo's quaternion has it), and a gripper pointing down sits near pi, where the shorter
  // rotation would flip the axis. Mul(dq, q_now) stays in q_now's hemisphere, so the estimate
  // keeps the observation's representation, the one the model was trained on.
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s < 1e-12) return {2 * q[1], 2 * q[2], 2 * q[3]};
  const double angle = 2.0 * std::atan2(s, q[0]);
  return {q[1] / s * angle, q[2] / s * angle, q[3] / s * angle};
}

}  // namespace

Proprio EstimateFutureProprio(const Proprio& now, const ActionChunk& committed,
                              const FutureStateConfig& config) {
  Proprio out = now;
  if (committed.empty()) return out;
  Quat q = FromAxisAngle(now[3], now[4], now[5]);
  for (const Action& a : committed) {
    for (int k = 0; k < 3; ++k) out[k] += config.pos_scale_m * Clip1(a[k]);
    const Quat dq =
        FromAxisAngle(config.rot_scale_rad * Clip1(a[3]), config.rot_scale_rad * Clip1(a[4]),
                      config.rot_scale_rad * Clip1(a[5]));
    q = Mul(dq, q);
  }
  const auto aa = ToAxisAngle(q);
  for (int k = 0; k < 3; ++k) out[3 + k] = aa[k];
  return out;
}

}  // namespace foresight
