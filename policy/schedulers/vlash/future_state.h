// The VLASH future-state estimate: the proprio at t advanced by the committed actions.
//
// VLASH conditions on s_{t+Delta} = s_t + a_t + ... + a_{t+Delta-1}. LIBERO actions are OSC
// deltas, so "+" is read through the controller's effective scaling (FutureStateConfig):
//   position:    p += pos_scale_m * clip(a[0:3], -1, 1)         per action, world frame, m;
//   orientation: R = Exp(rot_scale_rad * clip(a[3:6], -1, 1)) * R per action (robosuite's OSC
//                applies the delta rotation in the world frame), written back as axis-angle;
//   fingers:     unchanged. Finger motion depends on contact and the gripper's speed, so any
//                kinematic guess is worse than the measured value.
// The estimate ignores contact and the lag's dependence on speed; it is an estimate, exactly
// as VLASH's sum is.
#ifndef FORESIGHT_POLICY_SCHEDULERS_VLASH_FUTURE_STATE_H_
#define FORESIGHT_POLICY_SCHEDULERS_VLASH_FUTURE_STATE_H_

#include "core/types.h"

namespace foresight {

// The OSC's nominal scaling is 0.05 m and 0.5 rad per unit action, but in one 50 ms control
// step the arm covers only about 23% of each commanded delta (least squares of the measured
// end-effector motion over k = 1..9 steps against the summed actions, on expert demos of 38
// tasks: 0.229-0.238 for position, 0.224-0.232 for rotation). With the nominal scale the
// estimate overshot ~4x and the VLASH model, trained on measured future states, failed every
// episode of the default sweep. tests/expert/future_state_calibration_test.cc re-measures it.
struct FutureStateConfig {
  double pos_scale_m = 0.0117;   // metres of end-effector motion per unit of action[0:3]
  double rot_scale_rad = 0.115;  // radians of end-effector rotation per unit of action[3:6]
};

// Proprio `now` advanced by `committed` (in execution order). Returns `now` unchanged, bit for
// bit, when `committed` is empty.
Proprio EstimateFutureProprio(const Proprio& now, const ActionChunk& committed,
                              const FutureStateConfig& config = {});

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_VLASH_FUTURE_STATE_H_
