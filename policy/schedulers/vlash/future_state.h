// The VLASH future-state estimate: the proprio at t advanced by the committed actions.
//
// VLASH conditions on s_{t+Delta} = s_t + a_t + ... + a_{t+Delta-1}. LIBERO actions are OSC
// deltas, so "+" is read through the controller's scaling (core/types.h):
//   position:    p += pos_scale_m * clip(a[0:3], -1, 1)         per action, world frame, m;
//   orientation: R = Exp(rot_scale_rad * clip(a[3:6], -1, 1)) * R per action (robosuite's OSC
//                applies the delta rotation in the world frame), written back as axis-angle;
//   fingers:     unchanged. Finger motion depends on contact and the gripper's speed, so any
//                kinematic guess is worse than the measured value.
// The estimate ignores tracking lag (the OSC reaches only part of each commanded delta in one
// step) and contact; it is an estimate, exactly as VLASH's sum is.
#ifndef FORESIGHT_POLICY_SCHEDULERS_VLASH_FUTURE_STATE_H_
#define FORESIGHT_POLICY_SCHEDULERS_VLASH_FUTURE_STATE_H_

#include "core/types.h"

namespace foresight {

struct FutureStateConfig {
  double pos_scale_m = 0.05;   // metres per unit of action[0:3]
  double rot_scale_rad = 0.5;  // radians per unit of action[3:6]
};

// Proprio `now` advanced by `committed` (in execution order). Returns `now` unchanged, bit for
// bit, when `committed` is empty.
Proprio EstimateFutureProprio(const Proprio& now, const ActionChunk& committed,
                              const FutureStateConfig& config = {});

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_VLASH_FUTURE_STATE_H_
