#include "bench/runner/policy_pool.h"

#include <utility>

namespace foresight {

PolicyPool::PolicyPool(PolicySpec policy,
                       const std::map<std::string, PolicySpec>& method_policies) {
  Slot& def = slots_[""];
  def.entry = FindPolicy(policy.name);
  def.spec = std::move(policy);
  def.policy = CreatePolicy(def.spec);
  needs_images_ = def.entry.needs_images;
  for (const auto& [method, spec] : method_policies) {
    Slot& slot = slots_[method];
    slot.entry = FindPolicy(spec.name);
    slot.spec = spec;
    needs_images_ = needs_images_ || slot.entry.needs_images;
  }
}

std::shared_ptr<Policy> PolicyPool::ForEpisode(const std::string& method) {
  auto it = slots_.find(method);
  Slot& slot = it != slots_.end() ? it->second : slots_.at("");
  if (!slot.entry.reusable) {
    // The first episode takes the instance built up front; later ones get their own.
    std::shared_ptr<Policy> p = slot.used || !slot.policy ? CreatePolicy(slot.spec) : slot.policy;
    slot.policy.reset();
    slot.used = true;
    return p;
  }
  if (!slot.policy) slot.policy = CreatePolicy(slot.spec);
  slot.used = true;
  return slot.policy;
}

}  // namespace foresight
