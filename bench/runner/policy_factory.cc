#include "bench/runner/policy_factory.h"

#include <mutex>

#include "bench/runner/delayed_policy.h"
#include "core/error.h"
#include "policy/fake/scripted_policy.h"

namespace foresight {
namespace {

std::unique_ptr<Policy> MakeScripted(const YamlFields& f) {
  f.RejectUnknown({"chunk_len", "noise_scale", "confidence_per_step"});
  ScriptedPolicyConfig cfg;
  cfg.capabilities.chunk_len = f.Get<int>("chunk_len", 10);
  FS_CHECK(cfg.capabilities.chunk_len >= 1 && cfg.capabilities.chunk_len <= 100,
           f.Where("chunk_len"), ": must be in [1, 100], got ", cfg.capabilities.chunk_len);
  cfg.noise_scale = f.Get<double>("noise_scale", 0.01);
  FS_CHECK(cfg.noise_scale >= 0, f.Where("noise_scale"), ": must be >= 0, got ", cfg.noise_scale);
  // kappa = confidence_per_step * horizon: confidence falls the further ahead it predicts, so
  // foresight_sched alternates expert-only rounds and VLM calls as theta dictates.
  const double per_step = f.Get<double>("confidence_per_step", -0.1);
  cfg.confidence = [per_step](int, int horizon) { return per_step * horizon; };
  return std::make_unique<ScriptedPolicy>(cfg);
}

struct Registry {
  std::mutex mu;
  std::vector<PolicyEntry> entries = {
      {"scripted",
       "deterministic torch-free fake (policy/fake); actions ignore the images, for smoke runs",
       /*needs_images=*/false, /*reusable=*/false, MakeScripted, /*fingerprint=*/{}},
  };
};

Registry& TheRegistry() {
  static Registry r;
  return r;
}

}  // namespace

PolicySpec ParsePolicySpec(const YamlFields& f) {
  f.RejectUnknown({"name", "config", "emulate_latency_ms"});
  PolicySpec s;
  s.where = f.file();
  s.name = f.Get<std::string>("name");
  FindPolicy(s.name);  // unknown names fail here, at parse time
  if (f.Has("config")) {
    s.config = f.node()["config"];
    FS_CHECK(s.config.IsMap(), f.Where("config"), ": must be a mapping");
  }
  if (f.Has("emulate_latency_ms")) {
    const YamlFields e = f.Child("emulate_latency_ms");
    e.RejectUnknown({"vlm_ms", "expert_ms", "correction_ms"});
    s.emulate_vlm_ms = e.Get<double>("vlm_ms", 0.0);
    s.emulate_expert_ms = e.Get<double>("expert_ms", 0.0);
    s.emulate_correction_ms = e.Get<double>("correction_ms", 0.0);
    for (const char* k : {"vlm_ms", "expert_ms", "correction_ms"}) {
      FS_CHECK(e.Get<double>(k, 0.0) >= 0, e.Where(k), ": must be >= 0 ms");
    }
  }
  // The policy's own config is checked when it is created (ValidateSweep does so before any
  // episode runs); parsing alone must stay cheap, since reports and merges parse configs too.
  return s;
}

YAML::Node PolicySpecToYaml(const PolicySpec& s) {
  YAML::Node n;
  n["name"] = s.name;
  n["config"] = s.config.IsDefined() ? YAML::Clone(s.config) : YAML::Node(YAML::NodeType::Map);
  if (s.emulate_vlm_ms > 0 || s.emulate_expert_ms > 0 || s.emulate_correction_ms > 0) {
    n["emulate_latency_ms"]["vlm_ms"] = s.emulate_vlm_ms;
    n["emulate_latency_ms"]["expert_ms"] = s.emulate_expert_ms;
    n["emulate_latency_ms"]["correction_ms"] = s.emulate_correction_ms;
  }
  return n;
}

std::vector<PolicyEntry> PolicyRegistry() {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mu);
  return r.entries;
}

std::vector<std::string> PolicyNames() {
  std::vector<std::string> out;
  for (const auto& e : PolicyRegistry()) out.push_back(e.name);
  return out;
}

PolicyEntry FindPolicy(const std::string& name) {
  std::string known;
  for (const auto& e : PolicyRegistry()) {
    if (e.name == name) return e;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw Error(StrCat("unknown policy '", name, "' (known: ", known, ")"));
}

void RegisterPolicy(PolicyEntry entry) {
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> lock(r.mu);
  for (const auto& e : r.entries) {
    FS_CHECK(e.name != entry.name, "RegisterPolicy: policy '", entry.name, "' already exists");
  }
  FS_CHECK(static_cast<bool>(entry.create), "RegisterPolicy: '", entry.name, "' has no factory");
  r.entries.push_back(std::move(entry));
}

namespace {
YAML::Node ConfigOf(const PolicySpec& spec) {
  YAML::Node cfg = spec.config;
  if (!cfg.IsDefined() || cfg.IsNull()) cfg = YAML::Node(YAML::NodeType::Map);
  return cfg;
}
}  // namespace

std::string PolicyFingerprint(const PolicySpec& spec) {
  const PolicyEntry entry = FindPolicy(spec.name);
  if (!entry.fingerprint) return "";
  return entry.fingerprint(YamlFields(ConfigOf(spec), spec.where, "policy.config"));
}

std::unique_ptr<Policy> CreatePolicy(const PolicySpec& spec) {
  const PolicyEntry entry = FindPolicy(spec.name);
  std::unique_ptr<Policy> p = entry.create(YamlFields(ConfigOf(spec), spec.where, "policy.config"));
  FS_CHECK(p != nullptr, "policy '", spec.name, "' factory returned nothing");
  if (spec.emulate_vlm_ms > 0 || spec.emulate_expert_ms > 0 || spec.emulate_correction_ms > 0) {
    p = std::make_unique<DelayedPolicy>(
        std::move(p),
        LatencyProfile{spec.emulate_vlm_ms, spec.emulate_expert_ms, spec.emulate_correction_ms});
  }
  return p;
}

}  // namespace foresight
