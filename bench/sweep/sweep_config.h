// Sweep configs (configs/sweeps/*.yaml): what to evaluate, resolved to a list of episodes.
//
//   name: default                  # run name: results/<name> unless --out is given
//   seed: 0                        # episode seed = SeedFor({seed, FNV(task id), init})
//   control_hz: 20                 # environment control frequency (reaction_ms, Hz fields)
//   max_policy_steps: 0            # cap per episode (0 = the task's limit); smoke runs only
//   batch: 1                       # episodes a worker runs at once, policy calls batched
//                                  # (bench/runner/policy_batcher.h); part of the result, as
//                                  # a batched forward rounds differently: see BatchGroups
//   step_confidence: all           # which records keep their per-step confidence series:
//                                  # all | foresight_sched | none (the full sweep's 38,400
//                                  # records are ~144 MB with it, ~3x less without)
//   policy: {name: scripted, config: {}}          # bench/runner/policy_factory.h
//   method_policies:               # optional: a method's own policy instead of `policy`
//     vlash: {name: pi05, config: {checkpoint: checkpoints/vlash_small}}
//   suites: [libero_spatial, libero_object, libero_goal, libero_10]
//   tasks: [0, 1]                  # task indices within each suite, or "all"
//   init_states: 3                 # the first N evaluation states, or a list [0, 4, 9]
//   methods: [sync, naive_async, rtc, vlash, foresight, foresight_sched]
//   latency_steps: [1, 5, 9]       # Delta values (every method except sync)
//   expert_latency_steps: auto     # Delta_ae: auto = ceil(Delta / 3), or one integer
//   device: {profile: configs/devices/thor.yaml, path: optimized, correction_ms: 0}
//                                  # optional, instead of latency_steps: Delta from a profile
//   sync_latency_steps: [0]        # sync forms Table 1's top row: run once per start
//   theta: -0.5                    # foresight_sched threshold of the main table
//   schedulers: {rtc: {beta: 5}}   # per-method YAML sections (registry ParseConfig)
//   theta_ablation:                # optional extra product for the theta figure
//     suites: [libero_spatial]     # default: the main suites
//     tasks: all                   # default: the main tasks
//     init_states: 3               # default: the main init states
//     latency_steps: [5]
//     thetas: [-0.1, -0.3, -0.5, -0.7, -0.9]
//                                  # also runs foresight (no scheduling) at these Delta as
//                                  # the ablation's reference
// Unknown keys and bad values throw foresight::Error "<file>:<line>: field '<key>' ...".
#ifndef FORESIGHT_BENCH_SWEEP_SWEEP_CONFIG_H_
#define FORESIGHT_BENCH_SWEEP_SWEEP_CONFIG_H_

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/runner/episode_runner.h"
#include "bench/runner/policy_factory.h"

namespace foresight {

struct ThetaAblation {
  std::vector<std::string> suites;
  std::vector<int> tasks;  // indices within each suite; empty = all
  std::vector<int> init_states;
  std::vector<int> latency_steps;
  std::vector<double> thetas;
};

struct DeviceLatencySpec {
  std::string profile;  // path of configs/devices/*.yaml (repo-relative or absolute)
  std::string path = "naive";
  double correction_ms = 0.0;
};

struct SweepConfig {
  std::string file;  // where it was read from
  std::string name = "sweep";
  std::uint64_t seed = 0;
  double control_hz = 20.0;
  int max_policy_steps = 0;  // 0 = the task's own step limit
  int batch = 1;             // episodes per worker at once (1 = unbatched)
  // Records keeping step_confidence: "all", "foresight_sched" (the methods whose confidence
  // drives scheduling; the report's confidence figure reads them) or "none".
  std::string step_confidence = "all";
  PolicySpec policy;
  std::map<std::string, PolicySpec> method_policies;  // method -> its own policy
  std::vector<std::string> suites;
  std::vector<int> tasks;  // empty = all tasks of each suite
  std::vector<int> init_states;
  std::vector<std::string> methods;
  std::vector<int> latency_steps;
  int expert_latency_steps = -1;  // -1 = ceil(Delta / 3)
  std::optional<DeviceLatencySpec> device;
  std::vector<int> sync_latency_steps = {0};
  double theta = -0.5;
  YAML::Node schedulers;  // mapping method -> section
  std::optional<ThetaAblation> theta_ablation;
};

// Parses a sweep config file; `overrides` are "key=value" strings (--set) applied to the YAML
// before parsing, keys dotted for nested mappings ("theta_ablation.thetas=[-0.2,-0.4]"),
// values parsed as YAML. Throws foresight::Error naming file:line:field.
SweepConfig LoadSweepConfig(const std::string& path,
                            const std::vector<std::string>& overrides = {});
SweepConfig ParseSweepConfig(const YAML::Node& root, const std::string& file);

// The config with every default made explicit, loadable again by LoadSweepConfig.
std::string ResolvedSweepYaml(const SweepConfig& config);

// One episode of the sweep, with its group ("main" or "theta_ablation").
struct SweepPoint {
  EpisodeSpec spec;
  std::string group;
};

// The cartesian product(s), ordered by suite, task, init state (so consecutive episodes reuse
// a compiled scene), then method, Delta, theta. No two points share an EpisodeKey (the theta
// ablation's points that coincide with main ones are dropped).
std::vector<SweepPoint> ExpandSweep(const SweepConfig& config);

// The runner settings a sweep's episodes run under: its control rate, step cap and
// per-method policies (the pool constructor of EpisodeRunner takes the policies from its pool).
RunnerOptions RunnerOptionsFor(const SweepConfig& config);

// The EpisodeKey a point's record will have.
std::string PointKey(const SweepPoint& point);

// Drops `rec`'s per-step confidence series unless `config.step_confidence` keeps it.
void ApplyStepConfidencePolicy(const SweepConfig& config, EpisodeRecord& rec);

// The policy spec `method` runs with (its method_policies entry, else `policy`).
const PolicySpec& PolicyFor(const SweepConfig& config, const std::string& method);

// Delta_ae for Delta under the config (device profile or auto / fixed).
LatencyModel SweepLatency(const SweepConfig& config, int latency_steps);

// "i/N" with 0 <= i < N. Throws Error otherwise.
struct Shard {
  int index = 0;
  int count = 1;
};
Shard ParseShard(const std::string& text);
// The points of shard `s` (every N-th point starting at i): the shards partition the sweep.
std::vector<SweepPoint> ShardPoints(const std::vector<SweepPoint>& points, const Shard& s);

// Init states [begin, end) of every task: `--inits 0:4` runs the first four of each task before
// the rest, so a long sweep yields a complete, coarser table early. A unit of work (a point, or
// with batch > 1 a batch group) belongs to the range of its first point's init index, so ranges
// that cover 0.. partition the sweep and their records equal one uninterrupted run's.
struct InitRange {
  int begin = 0;
  int end = std::numeric_limits<int>::max();
  bool Contains(int init) const { return init >= begin && init < end; }
  bool IsAll() const { return begin == 0 && end == std::numeric_limits<int>::max(); }
  // The text ParseInitRange reads back: "all", "A:" or "A:B".
  std::string ToString() const;
};
// "A:B" (A < B), "A:" (from A on) or "all". Throws Error naming the text.
InitRange ParseInitRange(const std::string& text);
// The batch groups of shard `s` for batched workers (bench/runner/policy_batcher.h): the
// points ordered stably by (method, Delta, Delta_ae, theta), so a group's episodes make the
// same kinds of calls on the same policy, cut into groups of `batch`; shard s takes every N-th
// group starting at i. A group is the unit that runs together, so its members' records depend
// on the batch size but not on the shard count, the jobs or on resuming. The groups come
// interleaved round-robin over their kinds (method, Delta, Delta_ae, theta), each kind's in
// start order: a run cut short (a device call's time limit, a kill) then holds every method at
// about the same fraction, and the progress bar's ETA sees the sweep's real mix, instead of
// the first methods by name complete and the rest missing.
std::vector<std::vector<SweepPoint>> BatchGroups(const std::vector<SweepPoint>& points, int batch,
                                                 const Shard& s);

// Checks every (method, Delta, Delta_ae, theta) combination by creating and resetting its
// scheduler on the configured policy; throws Error naming the config file and combination.
void ValidateSweep(const SweepConfig& config, const std::vector<SweepPoint>& points);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_SWEEP_SWEEP_CONFIG_H_
