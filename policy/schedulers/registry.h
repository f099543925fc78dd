// The scheduler registry: ONE table of {name, summary, config parser, factory}.
//
// Adding a scheduler: a folder policy/schedulers/<name>/ with its class (Config struct,
// ParseConfig, Create, timing diagram in the header) and one row in registry.cc.
#ifndef FORESIGHT_POLICY_SCHEDULERS_REGISTRY_H_
#define FORESIGHT_POLICY_SCHEDULERS_REGISTRY_H_

#include <any>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/yaml_fields.h"
#include "policy/policy.h"
#include "policy/schedulers/scheduler.h"

namespace foresight {

struct SchedulerEntry {
  std::string name;
  std::string summary;
  // Parses the scheduler's YAML section into its typed Config (held in the std::any).
  std::function<std::any(const YamlFields&)> parse_config;
  // Builds a scheduler from a parsed Config; throws if the policy lacks a needed capability.
  std::function<std::unique_ptr<Scheduler>(const std::any&, Policy&)> create;
};

// All registered schedulers, in table order (sync first).
const std::vector<SchedulerEntry>& SchedulerRegistry();
std::vector<std::string> SchedulerNames();
// The entry named `name`; throws foresight::Error listing the known names otherwise.
const SchedulerEntry& FindScheduler(const std::string& name);

// Parses `config` (a YAML mapping; null or missing means all defaults) and creates the
// scheduler. `where` names the config's origin for error messages.
std::unique_ptr<Scheduler> CreateScheduler(const std::string& name, const YAML::Node& config,
                                           Policy& policy,
                                           const std::string& where = "<scheduler config>");

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_REGISTRY_H_
