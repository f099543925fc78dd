// The policy factory: ONE table of {name, summary, factory} turning a YAML section into a
// foresight::Policy, so the runner, the sweeps and the real-time executor plug in any policy.
//
// Built in: "scripted" (policy/fake: deterministic, torch-free, for smoke runs and tests).
// A torch policy (policy/pi05) registers itself from code that links it, without this library
// ever including torch:
//
//   foresight::RegisterPolicy({"pi05", "pi0.5 libtorch policy", /*needs_images=*/true,
//                              /*reusable=*/true,
//                              [](const YamlFields& f) { return MakePi05Policy(f); }});
//
// Any policy can additionally be wrapped in an emulated device latency (delayed_policy.h) with
// the policy section's `emulate_latency_ms: {vlm_ms, expert_ms, correction_ms}` key.
#ifndef FORESIGHT_BENCH_RUNNER_POLICY_FACTORY_H_
#define FORESIGHT_BENCH_RUNNER_POLICY_FACTORY_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/yaml_fields.h"
#include "policy/policy.h"

namespace foresight {

struct PolicyEntry {
  std::string name;
  std::string summary;
  // Whether the policy reads camera images (false: the runner skips rendering, the scheduler
  // still gets an Observation with empty images and real proprio / joints).
  bool needs_images = true;
  // Whether one instance may serve many episodes (false: the runner makes a fresh one per
  // episode, e.g. because the policy keeps a per-call log).
  bool reusable = true;
  // Builds a policy from its config section (`config:` of the policy spec; an empty mapping
  // when absent). Throws foresight::Error naming the field on bad values.
  std::function<std::unique_ptr<Policy>(const YamlFields& config)> create;
  // Optional: a content fingerprint of what the policy loads from disk (e.g. a checkpoint's
  // weight files), so a sweep resumed after a checkpoint was retrained in place fails instead
  // of mixing records of two models (sweep_run.h). Unset or "" = the config says it all.
  std::function<std::string(const YamlFields& config)> fingerprint;
};

// A policy choice as written in a sweep config:
//   policy: {name: scripted, config: {...}, emulate_latency_ms: {vlm_ms: 120, expert_ms: 40}}
struct PolicySpec {
  std::string name = "scripted";
  YAML::Node config;  // the `config:` mapping (may be undefined)
  // Emulated device latency added as a real sleep in every call (0 = none), ms.
  double emulate_vlm_ms = 0.0;
  double emulate_expert_ms = 0.0;
  double emulate_correction_ms = 0.0;
  std::string where = "<policy>";  // origin for error messages
};

// Parses a `policy:` section; throws Error with file:line:field for unknown keys or values.
// Does not build the policy (CreatePolicy checks the policy's own config section).
PolicySpec ParsePolicySpec(const YamlFields& fields);
// The spec as YAML (for config.resolved.yaml).
YAML::Node PolicySpecToYaml(const PolicySpec& spec);

// Registered policies (built-ins first, then RegisterPolicy order). Thread-safe.
std::vector<PolicyEntry> PolicyRegistry();
std::vector<std::string> PolicyNames();
// Throws foresight::Error listing the known names for an unknown one.
PolicyEntry FindPolicy(const std::string& name);
// Adds an entry; throws if the name exists.
void RegisterPolicy(PolicyEntry entry);

// The entry's fingerprint of `spec`'s config ("" when the entry has none).
std::string PolicyFingerprint(const PolicySpec& spec);

// Builds the policy of `spec` (wrapped in a DelayedPolicy when it emulates latency).
std::unique_ptr<Policy> CreatePolicy(const PolicySpec& spec);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_POLICY_FACTORY_H_
