#include "policy/schedulers/registry.h"

#include "policy/schedulers/foresight/foresight.h"
#include "policy/schedulers/foresight_sched/foresight_sched.h"
#include "policy/schedulers/naive_async/naive_async.h"
#include "policy/schedulers/rtc/rtc.h"
#include "policy/schedulers/sync/sync.h"
#include "policy/schedulers/vlash/vlash.h"

namespace foresight {
namespace {

// Binds T::ParseConfig and T::Create into a row.
template <typename T>
SchedulerEntry Row(const char* name, const char* summary) {
  return SchedulerEntry{name, summary,
                        [](const YamlFields& f) -> std::any { return T::ParseConfig(f); },
                        [](const std::any& cfg, Policy& policy) {
                          return T::Create(std::any_cast<const typename T::Config&>(cfg), policy);
                        }};
}

}  // namespace

const std::vector<SchedulerEntry>& SchedulerRegistry() {
  static const std::vector<SchedulerEntry> kTable = {
      Row<SyncScheduler>("sync", "synchronous: the robot waits Delta steps per chunk"),
      Row<NaiveAsyncScheduler>("naive_async",
                               "switch to the new chunk, drop its stale first Delta"),
      Row<RtcScheduler>("rtc", "real-time chunking: inpaint toward the committed actions"),
      Row<VlashScheduler>("vlash", "condition on the estimated state at t + Delta"),
      Row<ForesightScheduler>("foresight", "correction module predicts the VLM state at t+Delta"),
      Row<ForesightSchedScheduler>("foresight_sched",
                                   "foresight + confidence scheduling (Algorithm 1)"),
  };
  return kTable;
}

std::vector<std::string> SchedulerNames() {
  std::vector<std::string> names;
  for (const auto& e : SchedulerRegistry()) names.push_back(e.name);
  return names;
}

const SchedulerEntry& FindScheduler(const std::string& name) {
  std::string known;
  for (const auto& e : SchedulerRegistry()) {
    if (e.name == name) return e;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw Error(StrCat("unknown scheduler '", name, "' (known: ", known, ")"));
}

std::unique_ptr<Scheduler> CreateScheduler(const std::string& name, const YAML::Node& config,
                                           Policy& policy, const std::string& where) {
  const SchedulerEntry& entry = FindScheduler(name);
  YAML::Node node = config;
  if (!node.IsDefined() || node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  FS_CHECK(node.IsMap(), where, ": scheduler '", name, "' config must be a mapping");
  return entry.create(entry.parse_config(YamlFields(node, where, name)), policy);
}

}  // namespace foresight
