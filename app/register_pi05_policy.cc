// Adds "pi05" to the policy factory: a checkpoint trained by `foresight train` (or exported in
// its layout), run on the CPU with libtorch. The factory itself stays torch-free; only this
// binary links both.
//
//   policy: {name: pi05, config: {checkpoint: checkpoints/base_small, threads: 1}}
//     checkpoint  directory with model.safetensors (+ correction.safetensors), required
//     threads     intra-op threads for libtorch, process-wide (default 1: sweeps parallelise
//                 over episodes, one worker per core)
#include <string>

#include "bench/runner/policy_factory.h"
#include "core/error.h"
#include "core/paths.h"

#if defined(FORESIGHT_WITH_TRAIN)
#include <torch/torch.h>

#include "policy/engine/cpu_threads.h"
#include "policy/train/checkpoint.h"

namespace foresight::app {
namespace {

std::unique_ptr<Policy> MakePi05FromCheckpoint(const YamlFields& f) {
  f.RejectUnknown({"checkpoint", "threads"});
  const std::string dir = f.Get<std::string>("checkpoint");
  const int threads = f.Get<int>("threads", 1);
  FS_CHECK(threads >= 1, f.Where("threads"), ": must be >= 1, got ", threads);
  engine::SetCpuThreads(threads);
  try {
    return train::LoadTrainedPolicy(RepoPath(dir));
  } catch (const Error& e) {
    throw Error(StrCat(f.Where("checkpoint"), ": ", e.what()));
  }
}

const bool kRegistered = [] {
  RegisterPolicy({"pi05", "trained pi0.5 checkpoint (libtorch, CPU)", /*needs_images=*/true,
                  /*reusable=*/true, &MakePi05FromCheckpoint});
  return true;
}();

}  // namespace
}  // namespace foresight::app

#endif  // FORESIGHT_WITH_TRAIN
