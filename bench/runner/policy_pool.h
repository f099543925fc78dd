// PolicyPool: the policies of one sweep worker: a default policy plus per-method ones (VLASH's
// state-conditioned model, foresight's correction checkpoint), each built on first use.
//
// Shared by the episode runners of a worker's batched members (policy_batcher.h), so that their
// calls reach the same Policy instance and can share a batch. Not thread-safe: the members of a
// batcher take turns, and only one runs at a time.
#ifndef FORESIGHT_BENCH_RUNNER_POLICY_POOL_H_
#define FORESIGHT_BENCH_RUNNER_POLICY_POOL_H_

#include <map>
#include <memory>
#include <string>

#include "bench/runner/policy_factory.h"

namespace foresight {

class PolicyPool {
 public:
  // Checks every spec's policy name; builds the default policy now (its config errors show up
  // before any episode runs), the per-method ones on first use.
  PolicyPool(PolicySpec policy, const std::map<std::string, PolicySpec>& method_policies);

  // The policy for the next episode of `method` (its method_policies entry, else the default):
  // the pool's instance, or a fresh one owned by the caller when the entry is not reusable.
  std::shared_ptr<Policy> ForEpisode(const std::string& method);

  // Whether any policy of the pool reads camera images.
  bool needs_images() const { return needs_images_; }

 private:
  struct Slot {
    PolicySpec spec;
    PolicyEntry entry;
    std::shared_ptr<Policy> policy;  // built on first use
    bool used = false;
  };

  std::map<std::string, Slot> slots_;  // "" = the default policy
  bool needs_images_ = false;
};

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_POLICY_POOL_H_
