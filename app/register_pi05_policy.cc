// Adds "pi05" to the policy factory: a checkpoint trained by `foresight train` (or exported in
// its layout), run with libtorch on the CPU (default) or a CUDA device. The factory itself stays
// torch-free; only this binary links both.
//
//   policy: {name: pi05, config: {checkpoint: checkpoints/base_small, threads: 1}}
//     checkpoint  directory with model.safetensors (+ correction.safetensors), required
//     threads     intra-op threads for libtorch, process-wide (default 1: sweeps parallelise
//                 over episodes, one worker per core)
//     device      cpu (default), cuda or cuda:N: on a GPU, run the sweep with `batch` > 1 so
//                 that parallel environments share one forward
//     dtype       fp32 (default) or bf16
//     future      predicted (default): the correction module's future tokens; current:
//                 reducer(H_t) of the observation itself, foresight without future correction
//                 (an ablation; Pi05Policy::FutureSource)
#include <filesystem>
#include <string>

#include "bench/runner/policy_factory.h"
#include "core/error.h"
#include "core/paths.h"

#if defined(FORESIGHT_WITH_TRAIN)
#include <torch/torch.h>

#include "policy/engine/cpu_threads.h"
#include "policy/pi05/pi05_policy.h"
#include "policy/train/checkpoint.h"

namespace foresight::app {
namespace {

std::unique_ptr<Policy> MakePi05FromCheckpoint(const YamlFields& f) {
  f.RejectUnknown({"checkpoint", "threads", "device", "dtype", "future"});
  const std::string dir = f.Get<std::string>("checkpoint");
  const int threads = f.Get<int>("threads", 1);
  FS_CHECK(threads >= 1, f.Where("threads"), ": must be >= 1, got ", threads);
  engine::SetCpuThreads(threads);
  const pi05::DeviceOptions dev = pi05::ParseDeviceOptions(f.Get<std::string>("device", "cpu"),
                                                           f.Get<std::string>("dtype", "fp32"),
                                                           f.Where("device"), f.Where("dtype"));
  const std::string future = f.Get<std::string>("future", "predicted");
  FS_CHECK(future == "predicted" || future == "current", f.Where("future"),
           ": expected predicted or current, got '", future, "'");
  std::unique_ptr<pi05::Pi05Policy> policy;
  try {
    policy = train::LoadTrainedPolicy(RepoPath(dir), dev);
  } catch (const Error& e) {
    throw Error(StrCat(f.Where("checkpoint"), ": ", e.what()));
  }
  if (future == "current") {
    FS_CHECK(policy->capabilities().future_correction, f.Where("future"),
             ": 'current' needs a checkpoint with a correction module (", dir, " has none)");
    policy->set_future_source(pi05::Pi05Policy::FutureSource::kCurrent);
  }
  return policy;
}

// The checkpoint's weight and statistics files. A delta checkpoint's metadata pins its base's
// model.safetensors hash (checkpoint.h), so a retrained base changes this too, transitively.
std::string Pi05Fingerprint(const YamlFields& f) {
  const std::string dir = RepoPath(f.Get<std::string>("checkpoint"));
  std::string out;
  for (const char* name : {"model.safetensors", "correction.safetensors", "norm_stats.json"}) {
    const std::string path = dir + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    out += StrCat(out.empty() ? "" : " ", name, ":", train::FileFnv64(path));
  }
  return out;
}

const bool kRegistered = [] {
  RegisterPolicy({"pi05", "trained pi0.5 checkpoint (libtorch, CPU or CUDA)", /*needs_images=*/true,
                  /*reusable=*/true, &MakePi05FromCheckpoint, &Pi05Fingerprint});
  return true;
}();

}  // namespace
}  // namespace foresight::app

#endif  // FORESIGHT_WITH_TRAIN
