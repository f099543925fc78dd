// Device profiles (configs/devices/*.yaml): per-device latencies of pi0.5's parts, turned into
// the harness's latency in control steps.
//
// A profile lists execution paths (naive, graph_reuse, optimized, ...), each with vit_ms,
// llm_ms, expert_ms and total_ms. The VLM call is vit + llm; correction_ms (the future
// correction module, not in the paper's breakdown) is added from the sweep config.
#ifndef FORESIGHT_BENCH_RUNNER_DEVICE_PROFILE_H_
#define FORESIGHT_BENCH_RUNNER_DEVICE_PROFILE_H_

#include <map>
#include <string>

#include "policy/schedulers/latency.h"

namespace foresight {

struct DevicePath {
  double vit_ms = 0.0;
  double llm_ms = 0.0;
  double expert_ms = 0.0;
  double total_ms = 0.0;
};

struct DeviceProfile {
  std::string file;
  std::string device;       // e.g. "orin_30w"
  std::string description;  // human-readable
  std::map<std::string, DevicePath> paths;
};

// Reads a profile; throws foresight::Error with file:line:field for missing or bad fields
// (negative times, total_ms below vit + llm + expert by more than 1 ms, no paths).
DeviceProfile LoadDeviceProfile(const std::string& path);

// The LatencyProfile of one execution path; throws Error naming the known paths otherwise.
LatencyProfile PathLatency(const DeviceProfile& profile, const std::string& path,
                           double correction_ms = 0.0);

// Delta and Delta_ae for `profile` on `path` at `control_hz` (LatencyFromProfile's ceilings).
LatencyModel DeviceLatency(const DeviceProfile& profile, const std::string& path, double control_hz,
                           double correction_ms = 0.0);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_DEVICE_PROFILE_H_
