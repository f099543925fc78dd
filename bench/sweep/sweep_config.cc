#include "bench/sweep/sweep_config.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/records/episode_record.h"
#include "bench/runner/device_profile.h"
#include "core/error.h"
#include "core/fnv.h"
#include "core/paths.h"
#include "core/rng.h"
#include "policy/schedulers/registry.h"
#include "sim/tasks/init_state.h"
#include "sim/tasks/task_registry.h"

namespace foresight {
namespace {

// A list of ints, or one int meaning 0..n-1 when `count_form`, or "all" (empty result).
std::vector<int> IntList(const YamlFields& f, const std::string& key, bool count_form,
                         bool allow_all) {
  const YAML::Node n = f.node()[key];
  FS_CHECK(n.IsDefined() && !n.IsNull(), f.Where(key), " is required but missing");
  if (n.IsScalar() && allow_all && n.Scalar() == "all") return {};
  if (n.IsScalar() && count_form) {
    const int count = f.Get<int>(key);
    FS_CHECK(count >= 1, f.Where(key), ": must be >= 1, got ", count);
    std::vector<int> out(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) out[static_cast<size_t>(i)] = i;
    return out;
  }
  std::vector<int> out = f.Get<std::vector<int>>(key);
  FS_CHECK(!out.empty(), f.Where(key), ": must not be empty");
  std::set<int> seen;
  for (int v : out) {
    FS_CHECK(v >= 0, f.Where(key), ": values must be >= 0, got ", v);
    FS_CHECK(seen.insert(v).second, f.Where(key), ": duplicate value ", v);
  }
  return out;
}

std::vector<std::string> Suites(const YamlFields& f, const std::string& key) {
  auto out = f.Get<std::vector<std::string>>(key);
  FS_CHECK(!out.empty(), f.Where(key), ": must not be empty");
  for (const auto& s : out) {
    FS_CHECK(!sim::SuiteTasks(s).empty(), f.Where(key), ": unknown suite '", s,
             "' (libero_spatial, libero_object, libero_goal, libero_10)");
  }
  return out;
}

std::vector<int> Deltas(const YamlFields& f, const std::string& key) {
  auto out = f.Get<std::vector<int>>(key);
  FS_CHECK(!out.empty(), f.Where(key), ": must not be empty");
  for (int d : out)
    FS_CHECK(d >= 0 && d <= 1000, f.Where(key), ": Delta must be in [0, 1000], got ", d);
  return out;
}

void CheckTasks(const YamlFields& f, const std::string& key, const std::vector<std::string>& suites,
                const std::vector<int>& tasks) {
  for (const auto& s : suites) {
    const int n = static_cast<int>(sim::SuiteTasks(s).size());
    for (int t : tasks) {
      FS_CHECK(t < n, f.Where(key), ": task index ", t, " out of range for suite '", s, "' (", n,
               " tasks)");
    }
  }
}

void CheckInits(const YamlFields& f, const std::string& key, const std::vector<int>& inits) {
  for (int i : inits) {
    FS_CHECK(i < sim::kNumEvalInitStates, f.Where(key), ": init state ", i, " out of range (",
             sim::kNumEvalInitStates, " evaluation states per task)");
  }
}

YAML::Node IntsNode(const std::vector<int>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int x : v) n.push_back(x);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}
YAML::Node StringsNode(const std::vector<std::string>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& x : v) n.push_back(x);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// A deep copy whose empty mappings / sequences print as "{}" / "[]" on the key's line, so
// emitting a parsed config reproduces the same text.
YAML::Node Canonical(const YAML::Node& in) {
  if (!in.IsDefined() || in.IsNull()) {
    YAML::Node m(YAML::NodeType::Map);
    m.SetStyle(YAML::EmitterStyle::Flow);
    return m;
  }
  if (in.IsScalar()) return YAML::Clone(in);
  YAML::Node out(in.IsMap() ? YAML::NodeType::Map : YAML::NodeType::Sequence);
  if (in.IsMap()) {
    for (const auto& kv : in) out[kv.first.as<std::string>()] = Canonical(kv.second);
  } else {
    for (const auto& x : in) out.push_back(Canonical(x));
  }
  if (in.size() == 0 || in.IsSequence()) out.SetStyle(YAML::EmitterStyle::Flow);
  return out;
}

void ApplyOverride(YAML::Node& root, const std::string& text) {
  const size_t eq = text.find('=');
  FS_CHECK(eq != std::string::npos && eq > 0, "--set '", text, "': expected key=value");
  const std::string key = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw Error(StrCat("--set '", text, "': value is not valid YAML: ", e.what()));
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = node[parts[i]];
    if (!child.IsDefined() || !child.IsMap()) {
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    }
    node.reset(node[parts[i]]);
  }
  node[parts.back()] = value;
}

}  // namespace

SweepConfig LoadSweepConfig(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = LoadYamlFile(path);
  FS_CHECK(root.IsMap(), path, ": a sweep config must be a mapping");
  for (const auto& o : overrides) ApplyOverride(root, o);
  return ParseSweepConfig(root, path);
}

SweepConfig ParseSweepConfig(const YAML::Node& root, const std::string& file) {
  const YamlFields f(root, file);
  f.RejectUnknown({"name", "seed", "control_hz", "max_policy_steps", "batch", "step_confidence",
                   "policy", "suites", "tasks", "init_states", "methods", "latency_steps",
                   "expert_latency_steps", "device", "sync_latency_steps", "theta", "schedulers",
                   "theta_ablation", "method_policies"});
  SweepConfig c;
  c.file = file;
  c.name = f.Get<std::string>("name");
  FS_CHECK(!c.name.empty() && c.name.find('/') == std::string::npos, f.Where("name"),
           ": must be a non-empty name without '/'");
  c.seed = f.Get<std::uint64_t>("seed", 0);
  c.control_hz = f.Get<double>("control_hz", 20.0);
  FS_CHECK(c.control_hz > 0 && c.control_hz <= 10000, f.Where("control_hz"),
           ": must be in (0, 10000], got ", c.control_hz);
  c.max_policy_steps = f.Get<int>("max_policy_steps", 0);
  FS_CHECK(c.max_policy_steps >= 0, f.Where("max_policy_steps"), ": must be >= 0, got ",
           c.max_policy_steps);
  c.batch = f.Get<int>("batch", 1);
  FS_CHECK(c.batch >= 1 && c.batch <= 64, f.Where("batch"), ": must be in [1, 64], got ", c.batch);
  c.step_confidence = f.Get<std::string>("step_confidence", "all");
  FS_CHECK(c.step_confidence == "all" || c.step_confidence == "foresight_sched" ||
               c.step_confidence == "none",
           f.Where("step_confidence"), ": must be all, foresight_sched or none, got '",
           c.step_confidence, "'");
  c.policy = ParsePolicySpec(f.Child("policy"));
  c.suites = Suites(f, "suites");
  c.tasks = IntList(f, "tasks", false, true);
  CheckTasks(f, "tasks", c.suites, c.tasks);
  c.init_states = IntList(f, "init_states", true, false);
  CheckInits(f, "init_states", c.init_states);
  c.methods = f.Get<std::vector<std::string>>("methods");
  FS_CHECK(!c.methods.empty(), f.Where("methods"), ": must not be empty");
  std::set<std::string> seen;
  for (const auto& m : c.methods) {
    try {
      FindScheduler(m);
    } catch (const Error& e) {
      throw Error(StrCat(f.Where("methods"), ": ", e.what()));
    }
    FS_CHECK(seen.insert(m).second, f.Where("methods"), ": duplicate method '", m, "'");
  }
  if (f.Has("device")) {
    FS_CHECK(!f.Has("latency_steps"), f.Where("device"),
             ": give either latency_steps or device, not both");
    const YamlFields d = f.Child("device");
    d.RejectUnknown({"profile", "path", "correction_ms"});
    DeviceLatencySpec dev;
    dev.profile = d.Get<std::string>("profile");
    dev.path = d.Get<std::string>("path", "naive");
    dev.correction_ms = d.Get<double>("correction_ms", 0.0);
    FS_CHECK(dev.correction_ms >= 0, d.Where("correction_ms"), ": must be >= 0");
    LatencyModel lm;
    try {
      lm = DeviceLatency(LoadDeviceProfile(RepoPath(dev.profile)), dev.path, c.control_hz,
                         dev.correction_ms);
    } catch (const Error& e) {
      throw Error(StrCat(f.Where("device"), ": ", e.what()));
    }
    c.device = dev;
    c.latency_steps = {lm.latency_steps};
    c.expert_latency_steps = lm.expert_latency_steps;
  } else {
    c.latency_steps = Deltas(f, "latency_steps");
    if (f.Has("expert_latency_steps") && f.node()["expert_latency_steps"].Scalar() != "auto") {
      c.expert_latency_steps = f.Get<int>("expert_latency_steps");
      FS_CHECK(c.expert_latency_steps >= 0, f.Where("expert_latency_steps"),
               ": must be >= 0 or auto");
    }
  }
  if (f.Has("sync_latency_steps")) c.sync_latency_steps = Deltas(f, "sync_latency_steps");
  c.theta = f.Get<double>("theta", -0.5);
  if (f.Has("method_policies")) {
    const YamlFields mp = f.Child("method_policies");
    FS_CHECK(mp.node().IsMap(), f.Where("method_policies"), ": must be a mapping");
    for (const auto& kv : mp.node()) {
      const std::string m = kv.first.as<std::string>();
      FS_CHECK(std::find(c.methods.begin(), c.methods.end(), m) != c.methods.end() ||
                   (f.Has("theta_ablation") && (m == "foresight_sched" || m == "foresight")),
               mp.Where(m), ": policy for method '", m, "', which is not in methods");
      c.method_policies[m] = ParsePolicySpec(mp.Child(m));
    }
  }
  if (f.Has("schedulers")) {
    const YamlFields s = f.Child("schedulers");
    for (const auto& kv : s.node()) {
      const std::string m = kv.first.as<std::string>();
      FS_CHECK(std::find(c.methods.begin(), c.methods.end(), m) != c.methods.end() ||
                   (f.Has("theta_ablation") && (m == "foresight_sched" || m == "foresight")),
               s.Where(m), ": section for method '", m, "', which is not in methods");
      FS_CHECK(kv.second.IsMap() || kv.second.IsNull(), s.Where(m), ": must be a mapping");
    }
    c.schedulers = YAML::Clone(s.node());
  }
  if (f.Has("theta_ablation")) {
    const YamlFields a = f.Child("theta_ablation");
    a.RejectUnknown({"suites", "tasks", "init_states", "latency_steps", "thetas"});
    ThetaAblation t;
    t.suites = a.Has("suites") ? Suites(a, "suites") : c.suites;
    t.tasks = a.Has("tasks") ? IntList(a, "tasks", false, true) : c.tasks;
    CheckTasks(a, "tasks", t.suites, t.tasks);
    t.init_states = a.Has("init_states") ? IntList(a, "init_states", true, false) : c.init_states;
    CheckInits(a, "init_states", t.init_states);
    t.latency_steps = Deltas(a, "latency_steps");
    t.thetas = a.Get<std::vector<double>>("thetas");
    FS_CHECK(!t.thetas.empty(), a.Where("thetas"), ": must not be empty");
    c.theta_ablation = t;
  }
  return c;
}

std::string ResolvedSweepYaml(const SweepConfig& c) {
  YAML::Node n;
  n["name"] = c.name;
  n["seed"] = c.seed;
  n["control_hz"] = c.control_hz;
  n["max_policy_steps"] = c.max_policy_steps;
  // Only when set, so unbatched runs keep the resolved config they had before batching.
  if (c.batch != 1) n["batch"] = c.batch;
  if (c.step_confidence != "all") n["step_confidence"] = c.step_confidence;
  n["policy"] = Canonical(PolicySpecToYaml(c.policy));
  for (const auto& [m, spec] : c.method_policies) {
    n["method_policies"][m] = Canonical(PolicySpecToYaml(spec));
  }
  n["suites"] = StringsNode(c.suites);
  if (c.tasks.empty()) {
    n["tasks"] = "all";
  } else {
    n["tasks"] = IntsNode(c.tasks);
  }
  n["init_states"] = IntsNode(c.init_states);
  n["methods"] = StringsNode(c.methods);
  if (c.device) {
    n["device"]["profile"] = c.device->profile;
    n["device"]["path"] = c.device->path;
    n["device"]["correction_ms"] = c.device->correction_ms;
  } else {
    n["latency_steps"] = IntsNode(c.latency_steps);
    if (c.expert_latency_steps < 0) {
      n["expert_latency_steps"] = "auto";
    } else {
      n["expert_latency_steps"] = c.expert_latency_steps;
    }
  }
  n["sync_latency_steps"] = IntsNode(c.sync_latency_steps);
  n["theta"] = c.theta;
  n["schedulers"] = Canonical(c.schedulers);
  if (c.theta_ablation) {
    const ThetaAblation& t = *c.theta_ablation;
    YAML::Node a;
    a["suites"] = StringsNode(t.suites);
    if (t.tasks.empty()) {
      a["tasks"] = "all";
    } else {
      a["tasks"] = IntsNode(t.tasks);
    }
    a["init_states"] = IntsNode(t.init_states);
    a["latency_steps"] = IntsNode(t.latency_steps);
    YAML::Node th(YAML::NodeType::Sequence);
    for (double x : t.thetas) th.push_back(x);
    th.SetStyle(YAML::EmitterStyle::Flow);
    a["thetas"] = th;
    n["theta_ablation"] = a;
  }
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

LatencyModel SweepLatency(const SweepConfig& c, int latency_steps) {
  // with a device profile, expert_latency_steps holds the profile's Delta_ae
  return MakeLatencyModel(latency_steps, c.expert_latency_steps);
}

std::string PointKey(const SweepPoint& p) {
  EpisodeRecord r;
  const sim::TaskSpec& task = sim::FindTask(p.spec.task_id);
  EpisodeRunner::FillIdentity(p.spec, task, r);
  return EpisodeKey(r);
}

RunnerOptions RunnerOptionsFor(const SweepConfig& config) {
  RunnerOptions o;
  o.control_hz = config.control_hz;
  o.max_policy_steps = config.max_policy_steps;
  o.method_policies = config.method_policies;
  return o;
}

std::vector<SweepPoint> ExpandSweep(const SweepConfig& c) {
  // (task order, init) -> points of that start, in insertion order
  std::map<std::pair<int, int>, std::vector<SweepPoint>> by_start;
  std::map<std::string, int> task_order;
  {
    int i = 0;
    for (const auto& t : sim::AllTasks()) task_order[t.id] = i++;
  }
  std::set<std::string> keys;
  auto section = [&](const std::string& m) {
    return c.schedulers.IsDefined() && c.schedulers[m] ? YAML::Clone(c.schedulers[m])
                                                       : YAML::Node();
  };
  auto add = [&](const std::string& group, const std::vector<std::string>& suites,
                 const std::vector<int>& tasks, const std::vector<int>& inits,
                 const std::string& method, int delta, std::optional<double> theta) {
    for (const auto& suite : suites) {
      const auto suite_tasks = sim::SuiteTasks(suite);
      for (size_t ti = 0; ti < suite_tasks.size(); ++ti) {
        if (!tasks.empty() &&
            std::find(tasks.begin(), tasks.end(), static_cast<int>(ti)) == tasks.end()) {
          continue;
        }
        const sim::TaskSpec& task = *suite_tasks[ti];
        for (int init : inits) {
          SweepPoint p;
          p.group = group;
          p.spec.task_id = task.id;
          p.spec.init_index = init;
          p.spec.method = method;
          p.spec.scheduler_config = section(method);
          p.spec.latency = SweepLatency(c, delta);
          p.spec.theta = theta;
          p.spec.seed = SeedFor(
              {c.seed, Fnv1a64Of(task.id, kFnvTruncatedBasis), static_cast<std::uint64_t>(init)});
          if (!keys.insert(PointKey(p)).second) continue;
          by_start[{task_order.at(task.id), init}].push_back(std::move(p));
        }
      }
    }
  };
  for (const auto& m : c.methods) {
    const std::vector<int>& deltas = m == "sync" ? c.sync_latency_steps : c.latency_steps;
    for (int d : deltas) {
      add("main", c.suites, c.tasks, c.init_states, m, d,
          m == "foresight_sched" ? std::optional<double>(c.theta) : std::nullopt);
    }
  }
  if (c.theta_ablation) {
    const ThetaAblation& t = *c.theta_ablation;
    for (int d : t.latency_steps) {
      add("theta_ablation", t.suites, t.tasks, t.init_states, "foresight", d, std::nullopt);
      for (double th : t.thetas) {
        add("theta_ablation", t.suites, t.tasks, t.init_states, "foresight_sched", d, th);
      }
    }
  }
  std::vector<SweepPoint> out;
  for (auto& kv : by_start) {
    for (auto& p : kv.second) out.push_back(std::move(p));
  }
  return out;
}

namespace {
// The whole of `text` as an int (no sign-only, blank or trailing characters).
bool WholeInt(const std::string& text, int* out) {
  try {
    size_t used = 0;
    *out = std::stoi(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

Shard ParseShard(const std::string& text) {
  Shard s;
  const size_t slash = text.find('/');
  const bool ok = slash != std::string::npos && WholeInt(text.substr(0, slash), &s.index) &&
                  WholeInt(text.substr(slash + 1), &s.count);
  FS_CHECK(ok && s.count >= 1 && s.index >= 0 && s.index < s.count, "--shard '", text,
           "': expected i/N with 0 <= i < N (e.g. 0/4)");
  return s;
}

InitRange ParseInitRange(const std::string& text) {
  InitRange r;
  if (text == "all") return r;
  const size_t colon = text.find(':');
  const bool ok = colon != std::string::npos && WholeInt(text.substr(0, colon), &r.begin) &&
                  (colon + 1 == text.size() || WholeInt(text.substr(colon + 1), &r.end));
  FS_CHECK(ok && r.begin >= 0 && r.begin < r.end, "--inits '", text,
           "': expected A:B with 0 <= A < B, A: or all (e.g. 0:4)");
  return r;
}

std::string InitRange::ToString() const {
  if (IsAll()) return "all";
  return StrCat(begin, ":", end == std::numeric_limits<int>::max() ? "" : std::to_string(end));
}

std::vector<SweepPoint> ShardPoints(const std::vector<SweepPoint>& points, const Shard& s) {
  std::vector<SweepPoint> out;
  for (size_t i = static_cast<size_t>(s.index); i < points.size();
       i += static_cast<size_t>(s.count)) {
    out.push_back(points[i]);
  }
  return out;
}

void ApplyStepConfidencePolicy(const SweepConfig& config, EpisodeRecord& rec) {
  const bool keep =
      config.step_confidence == "all" ||
      (config.step_confidence == "foresight_sched" && rec.method == "foresight_sched");
  if (!keep) rec.step_confidence.clear();
}

std::vector<std::vector<SweepPoint>> BatchGroups(const std::vector<SweepPoint>& points, int batch,
                                                 const Shard& s) {
  FS_CHECK(batch >= 1, "batch must be >= 1, got ", batch);
  std::vector<const SweepPoint*> order;
  for (const auto& p : points) order.push_back(&p);
  auto key = [](const SweepPoint* p) {
    const EpisodeSpec& e = p->spec;
    return std::make_tuple(e.method, e.latency.latency_steps, e.latency.expert_latency_steps,
                           e.theta.has_value(), e.theta.value_or(0.0));
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](const SweepPoint* a, const SweepPoint* b) { return key(a) < key(b); });
  std::vector<std::vector<SweepPoint>> out;
  const size_t n = (order.size() + batch - 1) / batch;
  for (size_t g = static_cast<size_t>(s.index); g < n; g += static_cast<size_t>(s.count)) {
    std::vector<SweepPoint> group;
    for (size_t i = g * batch; i < std::min(order.size(), (g + 1) * batch); ++i) {
      group.push_back(*order[i]);
    }
    out.push_back(std::move(group));
  }
  // Same groups, same shard: only the order they run in changes (records do not depend on it).
  std::vector<std::vector<std::vector<SweepPoint>>> kinds;
  std::map<decltype(key(nullptr)), size_t> kind_index;
  for (auto& g : out) {
    auto [it, fresh] = kind_index.emplace(key(&g.front()), kinds.size());
    if (fresh) kinds.emplace_back();
    kinds[it->second].push_back(std::move(g));
  }
  std::vector<std::vector<SweepPoint>> mixed;
  mixed.reserve(out.size());
  for (size_t round = 0; mixed.size() < out.size(); ++round) {
    for (auto& k : kinds) {
      if (round < k.size()) mixed.push_back(std::move(k[round]));
    }
  }
  return mixed;
}

const PolicySpec& PolicyFor(const SweepConfig& config, const std::string& method) {
  auto it = config.method_policies.find(method);
  return it != config.method_policies.end() ? it->second : config.policy;
}

void ValidateSweep(const SweepConfig& c, const std::vector<SweepPoint>& points) {
  std::set<std::string> done;
  std::map<std::string, std::unique_ptr<Policy>> policies;  // method -> its policy
  for (const auto& p : points) {
    const std::string combo =
        StrCat(p.spec.method, "|", p.spec.latency.latency_steps, "|",
               p.spec.latency.expert_latency_steps, "|", p.spec.theta ? *p.spec.theta : 0.0);
    if (!done.insert(combo).second) continue;
    try {
      std::unique_ptr<Policy>& policy = policies[p.spec.method];
      if (!policy) policy = CreatePolicy(PolicyFor(c, p.spec.method));
      auto sched = CreateScheduler(p.spec.method, SchedulerConfigFor(p.spec), *policy,
                                   StrCat(c.file, ": schedulers.", p.spec.method));
      EpisodeContext ctx;
      ctx.latency = p.spec.latency;
      sched->Reset(ctx);
    } catch (const Error& e) {
      throw Error(StrCat(c.file, ": method '", p.spec.method, "' at latency_steps ",
                         p.spec.latency.latency_steps, " (expert ",
                         p.spec.latency.expert_latency_steps, "): ", e.what()));
    }
  }
}

}  // namespace foresight
