// SimState: everything needed to resume an episode bit for bit.
#ifndef FORESIGHT_SIM_SIM_STATE_H_
#define FORESIGHT_SIM_SIM_STATE_H_

#include <vector>

#include "sim/osc_controller.h"

namespace foresight::sim {

// The mutable state of one episode: MuJoCo's integration state plus the controller's.
// Env::SetState(Env::GetState()) followed by the same actions reproduces the same trajectory
// exactly (warm-start and ctrl are included because mj_step reads them).
struct SimState {
  double time = 0;                     // s
  std::vector<double> qpos;            // nq
  std::vector<double> qvel;            // nv
  std::vector<double> act;             // na
  std::vector<double> ctrl;            // nu (last applied controls)
  std::vector<double> qacc_warmstart;  // nv (constraint solver warm start)
  ControllerState controller;

  bool operator==(const SimState& o) const {
    return time == o.time && qpos == o.qpos && qvel == o.qvel && act == o.act && ctrl == o.ctrl &&
           qacc_warmstart == o.qacc_warmstart && controller == o.controller;
  }
  bool operator!=(const SimState& o) const { return !(*this == o); }
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_SIM_STATE_H_
