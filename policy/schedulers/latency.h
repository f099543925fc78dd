// The latency model: inference latency counted in control steps on a virtual clock.
//
// A request issued at control step t with latency L computes its result immediately from the
// observation at t, but the result is released only at step t + L; meanwhile the robot keeps
// executing actions it had already committed to. Two latencies exist: a full request (vision
// encoder + VLM + action expert, optionally the correction module) takes `latency_steps` (the
// paper's Delta), an action-expert-only request (correction module + expert, the VLM skipped)
// takes `expert_latency_steps` (Delta_ae). Everything is integer and deterministic.
#ifndef FORESIGHT_POLICY_SCHEDULERS_LATENCY_H_
#define FORESIGHT_POLICY_SCHEDULERS_LATENCY_H_

namespace foresight {

// Device latencies of the three policy parts, in milliseconds (e.g. from a device profile).
struct LatencyProfile {
  double vlm_ms = 0.0;         // vision encoder + VLM prefix (the EncodePrefix call)
  double expert_ms = 0.0;      // the full denoising loop of the action expert (one Denoise)
  double correction_ms = 0.0;  // the future correction module (one PredictFuture)
};

// Latencies in control steps.
struct LatencyModel {
  int latency_steps = 0;         // Delta: a request that runs the VLM
  int expert_latency_steps = 0;  // Delta_ae: a request that skips the VLM
};

// The paper's estimate Delta_ae = ceil(Delta / 3); 0 for Delta = 0.
int DefaultExpertLatencySteps(int latency_steps);

// Delta given explicitly; Delta_ae = ceil(Delta / 3) when expert_latency_steps < 0.
// Throws foresight::Error for a negative Delta.
LatencyModel MakeLatencyModel(int latency_steps, int expert_latency_steps = -1);

// Converts a device profile to steps by ceiling at `control_hz`:
//   Delta    = ceil((vlm_ms + correction_ms + expert_ms) * control_hz / 1000)
//   Delta_ae = ceil((correction_ms + expert_ms) * control_hz / 1000)
// (a result that lands mid-period is used at the next control step). Throws foresight::Error
// for negative or non-finite times or a non-positive control_hz.
LatencyModel LatencyFromProfile(const LatencyProfile& profile, double control_hz);

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_LATENCY_H_
