#include "policy/schedulers/latency.h"

#include <cmath>

#include "core/error.h"

namespace foresight {
namespace {

// Milliseconds to whole control steps, rounding up. The tolerance keeps exact multiples
// (100 ms at 10 Hz) from rounding up through floating-point noise.
int MsToSteps(double ms, double control_hz) {
  const double steps = ms * control_hz / 1000.0;
  return static_cast<int>(std::ceil(steps - 1e-9));
}

}  // namespace

int DefaultExpertLatencySteps(int latency_steps) { return (latency_steps + 2) / 3; }

LatencyModel MakeLatencyModel(int latency_steps, int expert_latency_steps) {
  FS_CHECK(latency_steps >= 0, "latency_steps must be >= 0, got ", latency_steps);
  LatencyModel m;
  m.latency_steps = latency_steps;
  m.expert_latency_steps =
      expert_latency_steps < 0 ? DefaultExpertLatencySteps(latency_steps) : expert_latency_steps;
  return m;
}

LatencyModel LatencyFromProfile(const LatencyProfile& p, double control_hz) {
  FS_CHECK(std::isfinite(control_hz) && control_hz > 0, "control_hz must be > 0, got ", control_hz);
  for (double ms : {p.vlm_ms, p.expert_ms, p.correction_ms}) {
    FS_CHECK(std::isfinite(ms) && ms >= 0, "latency profile times must be finite and >= 0 ms, got ",
             ms);
  }
  LatencyModel m;
  m.latency_steps = MsToSteps(p.vlm_ms + p.correction_ms + p.expert_ms, control_hz);
  m.expert_latency_steps = MsToSteps(p.correction_ms + p.expert_ms, control_hz);
  return m;
}

}  // namespace foresight
