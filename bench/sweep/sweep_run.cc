#include "bench/sweep/sweep_run.h"

#include <dlfcn.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "bench/records/jsonl.h"
#include "bench/runner/policy_batcher.h"
#include "bench/runner/policy_pool.h"
#include "bench/sweep/supersede.h"
#include "core/error.h"
#include "core/file_lock.h"
#include "core/interrupt.h"
#include "core/paths.h"
#include "core/progress.h"

namespace fs = std::filesystem;

namespace foresight {
namespace {

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool IsLogFile(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("episodes", 0) == 0 && (p.extension() == ".jsonl" || IsPackedLog(name));
}

// Same episode, possibly run twice (e.g. a shard file and the merged file).
bool SameOutcome(const EpisodeRecord& a, const EpisodeRecord& b) {
  nlohmann::json ja = ToJson(a), jb = ToJson(b);
  ja.erase("wall_time_s");
  jb.erase("wall_time_s");
  if (a.goal_atoms_final.empty() || b.goal_atoms_final.empty()) {  // one from an older build
    for (auto* j : {&ja, &jb}) {
      j->erase("goal_atoms_final");
      j->erase("goal_atoms_first_step");
    }
  }
  return ja == jb;
}

void WriteConfig(const SweepConfig& config, const std::string& dir) {
  const std::string body = ResolvedSweepYaml(config);
  const std::string path = dir + "/config.resolved.yaml";
  if (fs::exists(path)) {
    // compare as parsed configs, so formatting and comments do not matter
    FS_CHECK(ResolvedSweepYaml(LoadSweepConfig(path)) == body, path,
             " holds a different sweep config; use another --out directory (or delete it) to "
             "run this config");
    return;
  }
  // Atomically: shards starting in one directory at once each read the others' file.
  WriteFileAtomically(
      path, StrCat("# Resolved sweep config (every default explicit); rerun with\n",
                   "#   foresight eval --config ", path, "\n", "# source config: ", config.file,
                   "\n", "# git revision: ", GitRevision(), "\n",
                   "# machine: ", MachineDescription(), "\n", "# started: ", UtcNow(), "\n", body));
}

// What each policy of the sweep loads, by role ("policy", "method_policies.<method>"), for
// the roles whose factory fingerprints its files.
// Roles that share a policy (foresight and foresight_sched load one checkpoint) hash its files
// once.
std::map<std::string, std::string> PolicyFingerprints(const SweepConfig& config) {
  std::map<std::string, std::string> by_spec;  // name + config dump -> fingerprint
  auto fingerprint = [&by_spec](const PolicySpec& spec) {
    std::string key = spec.name + "\n" + YAML::Dump(spec.config);
    auto it = by_spec.find(key);
    if (it == by_spec.end()) it = by_spec.emplace(key, PolicyFingerprint(spec)).first;
    return it->second;
  };
  std::map<std::string, std::string> out;
  if (std::string f = fingerprint(config.policy); !f.empty()) out["policy"] = f;
  for (const auto& [method, spec] : config.method_policies) {
    if (std::string f = fingerprint(spec); !f.empty()) out["method_policies." + method] = f;
  }
  return out;
}

// config.resolved.yaml says which checkpoint paths a run uses; policy_fingerprints.yaml says
// what was in them. Resuming after a checkpoint was retrained in place would otherwise append
// records of another model to the run without a word.
// With rerun_changed, a changed role's methods are set aside instead (sum->rerun_methods).
void CheckPolicyFingerprints(const SweepConfig& config, const std::string& dir, bool rerun_changed,
                             SweepSummary* sum) {
  const std::map<std::string, std::string> now = PolicyFingerprints(config);
  const std::string path = dir + "/policy_fingerprints.yaml";
  auto write = [&] {
    std::string text =
        "# FNV-1a 64 of the files each policy loads (checked when the run is resumed)\n";
    for (const auto& [role, fp] : now) text += StrCat(role, ": \"", fp, "\"\n");
    WriteFileAtomically(path, text);
  };
  if (fs::exists(path)) {
    YAML::Node old;
    try {
      old = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw Error(StrCat(path, ": not valid YAML: ", e.what()));
    }
    FS_CHECK(old.IsMap() || old.IsNull(), path, ": must be a mapping of role to fingerprint");
    std::map<std::string, std::string> before;
    for (const auto& kv : old) before[kv.first.as<std::string>()] = kv.second.as<std::string>();
    for (const auto& [role, f] : before) {
      FS_CHECK(now.count(role) == 1, path, ": ", role, " was recorded ('", f,
               "') but the config now gives it no fingerprinted files");
    }
    std::set<std::string> rerun;
    bool changed = false;
    for (const auto& [role, f] : now) {
      auto it = before.find(role);
      if (it != before.end() && it->second == f) continue;
      changed = true;
      FS_CHECK(rerun_changed, path, ": ", role,
               "'s files changed since this run started (recorded '",
               it == before.end() ? "<none>" : it->second, "', now '", f,
               "'): its records would mix two models; pass --rerun-changed to set its methods' "
               "records aside (superseded/) and run them again, or use another --out directory");
      // "policy" serves every method without its own; "method_policies.<m>" serves m.
      for (const std::string& m : config.methods) {
        const bool own = config.method_policies.count(m) == 1;
        if (role == (own ? "method_policies." + m : std::string("policy"))) rerun.insert(m);
      }
    }
    if (!changed) return;
    // A changed role may serve no method (`policy` when every method has its own).
    if (!rerun.empty()) {
      sum->rerun_methods.assign(rerun.begin(), rerun.end());
      sum->superseded = SupersedeMethods(dir, rerun).moved;
    }
    write();  // only after the move: a failure before it leaves the check failing again
    return;
  }
  if (!now.empty()) write();
}

}  // namespace

std::string MachineDescription() {
  char host[256] = "?";
  gethostname(host, sizeof(host) - 1);
  struct utsname u {};
  uname(&u);
  // Which BLAS kernels ran changes the rounding of every CPU forward (OPENBLAS_CORETYPE,
  // scripts/env.sh). Looked up at run time: only OpenBLAS exports the symbol.
  using CoreNameFn = char* (*)();
  const auto core_name = reinterpret_cast<CoreNameFn>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  const std::string blas = core_name ? StrCat(", OpenBLAS ", core_name()) : std::string();
  return StrCat(host, ", ", std::thread::hardware_concurrency(), " cores, ", u.sysname, " ",
                u.release, " ", u.machine, blas);
}

std::string ShardLogPath(const std::string& dir, const Shard& s) {
  if (s.count == 1) return dir + "/episodes.jsonl";
  return StrCat(dir, "/episodes.shard-", s.index, "-of-", s.count, ".jsonl");
}

std::vector<std::string> RunLogFiles(const std::string& dir) {
  std::vector<std::string> files;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && IsLogFile(e.path())) files.push_back(e.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<EpisodeRecord> ReadRunRecords(const std::string& dir) {
  const std::vector<std::string> files = RunLogFiles(dir);
  std::vector<EpisodeRecord> out;
  std::map<std::string, size_t> index;
  for (const auto& file : files) {
    EpisodeLog log = ReadEpisodeLog(file);
    for (auto& r : log.records) {
      const std::string key = EpisodeKey(r);
      auto it = index.find(key);
      if (it != index.end()) {
        FS_CHECK(SameOutcome(out[it->second], r), file, ": episode ", key,
                 " has a different outcome in another file of ", dir);
        continue;
      }
      index.emplace(key, out.size());
      out.push_back(std::move(r));
    }
  }
  return out;
}

SweepSummary RunSweep(const SweepConfig& config, const SweepOptions& options) {
  FS_CHECK(options.jobs >= 1 && options.jobs <= 256, "--jobs must be in [1, 256], got ",
           options.jobs);
  const auto t0 = std::chrono::steady_clock::now();
  SweepSummary sum;
  sum.out_dir = options.out_dir.empty() ? RepoPath("results/" + config.name) : options.out_dir;
  fs::create_directories(sum.out_dir);
  for (const std::string& f : RunLogFiles(sum.out_dir)) {
    // Its records would count as done but could be neither superseded nor merged into.
    FS_CHECK(!IsPackedLog(f), f,
             ": a packed (gzip) episode log; a sweep appends to plain logs only: unpack it "
             "(gunzip -c ",
             f, " > ", sum.out_dir,
             "/episodes.jsonl, then move the .gz away) or "
             "use another --out");
  }
  const std::vector<SweepPoint> all = ExpandSweep(config);
  ValidateSweep(config, all);
  WriteConfig(config, sum.out_dir);
  CheckPolicyFingerprints(config, sum.out_dir, options.rerun_changed, &sum);
  if (!sum.rerun_methods.empty()) {
    std::string names;
    for (const auto& m : sum.rerun_methods) names += (names.empty() ? "" : ", ") + m;
    std::fprintf(
        stderr,
        "%s: changed checkpoints: %lld records of %s moved to superseded/; they run again\n",
        sum.out_dir.c_str(), sum.superseded, names.c_str());
  }
  // Units of work: single points, or with batch > 1 whole batch groups. A group with some
  // points recorded runs whole again (its members' results depend on running together) but
  // appends only the missing records.
  std::vector<std::vector<SweepPoint>> units;
  if (config.batch == 1) {
    for (auto& p : ShardPoints(all, options.shard)) units.push_back({std::move(p)});
  } else {
    units = BatchGroups(all, config.batch, options.shard);
  }
  if (!options.inits.IsAll()) {
    units.erase(std::remove_if(units.begin(), units.end(),
                               [&](const std::vector<SweepPoint>& u) {
                                 return !options.inits.Contains(u.front().spec.init_index);
                               }),
                units.end());
  }
  sum.log_path = ShardLogPath(sum.out_dir, options.shard);

  // The writer locks this shard's log first, so what is read as done cannot change under us.
  EpisodeLogWriter writer(sum.log_path);
  std::set<std::string> completed;
  for (const auto& r : ReadRunRecords(sum.out_dir)) completed.insert(EpisodeKey(r));
  std::vector<const std::vector<SweepPoint>*> todo;
  long long missing = 0;
  for (const auto& u : units) {
    sum.total_points += static_cast<long long>(u.size());
    long long left = 0;
    for (const auto& p : u) left += completed.count(PointKey(p)) == 0 ? 1 : 0;
    if (left > 0) todo.push_back(&u);
    missing += left;
  }
  sum.already_done = sum.total_points - missing;

  std::mutex write_mu;
  std::atomic<size_t> next{0};
  std::atomic<long long> appended{0};
  std::atomic<bool> stop{false};         // a failure or the kill-like test hook
  std::atomic<bool> interrupted{false};  // graceful: no new unit, in-flight ones finish
  auto halted = [&] {
    if (options.interrupt != nullptr && options.interrupt->load()) interrupted = true;
    return stop || interrupted;
  };
  std::exception_ptr error;
  std::atomic<long long> steps{0}, renders{0}, batch_calls{0}, batch_requests{0};
  std::unique_ptr<Progress> progress;
  if (options.progress) {
    progress = std::make_unique<Progress>(StrCat("eval ", config.name), sum.total_points,
                                          sum.already_done);
  }
  const RunnerOptions ropt = RunnerOptionsFor(config);
  // Runs one point and appends its record unless it was recorded before.
  auto run_point = [&](EpisodeRunner& runner, const SweepPoint& point) {
    EpisodeRecord rec = runner.Run(point.spec);
    ApplyStepConfidencePolicy(config, rec);
    if (completed.count(PointKey(point)) > 0) return;
    {
      std::lock_guard<std::mutex> lock(write_mu);
      if (stop) return;  // the hook fired in another worker: behave like a kill
      writer.Append(rec);
      const long long n = ++appended;
      if (options.stop_after_episodes >= 0 && n >= options.stop_after_episodes) stop = true;
      if (options.interrupt_after_episodes >= 0 && n >= options.interrupt_after_episodes) {
        interrupted = true;
      }
    }
    if (progress) {
      progress->Advance(
          1, StrCat(rec.method, " d=", rec.latency_steps, rec.success ? " ok" : " fail"));
    }
  };
  auto add_counters = [&](const EpisodeRunner& runner) {
    steps += runner.counters().steps;
    renders += runner.counters().renders;
  };
  auto worker = [&] {
    try {
      auto pool = std::make_shared<PolicyPool>(config.policy, config.method_policies);
      if (config.batch == 1) {
        EpisodeRunner runner(pool, ropt);
        for (size_t i = next++; i < todo.size() && !halted(); i = next++) {
          run_point(runner, todo[i]->front());
        }
        add_counters(runner);
        return;
      }
      PolicyBatcher batcher(config.batch);
      std::vector<std::unique_ptr<EpisodeRunner>> runners;
      for (int m = 0; m < config.batch; ++m) {
        runners.push_back(std::make_unique<EpisodeRunner>(pool, ropt, &batcher, m));
      }
      const std::vector<SweepPoint>* unit = nullptr;
      batcher.Run(
          [&] {
            const size_t i = next++;
            if (halted() || i >= todo.size()) return false;
            unit = todo[i];
            return true;
          },
          [&](int m) {
            if (m < static_cast<int>(unit->size())) run_point(*runners[m], (*unit)[m]);
          });
      for (const auto& r : runners) add_counters(*r);
      batch_calls += batcher.counters().batched_calls;
      batch_requests += batcher.counters().requests;
    } catch (...) {
      std::lock_guard<std::mutex> lock(write_mu);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (progress) progress->Finish();
  if (error) std::rethrow_exception(error);

  sum.ran = appended;
  sum.steps = steps;
  sum.renders = renders;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.episodes_per_hour = sum.wall_s > 0 ? sum.ran * 3600.0 / sum.wall_s : 0.0;
  sum.complete = sum.already_done + sum.ran == sum.total_points;
  sum.interrupted = interrupted && !sum.complete;

  nlohmann::json info;
  info["time"] = UtcNow();
  info["git_revision"] = GitRevision();
  info["machine"] = MachineDescription();
  info["jobs"] = options.jobs;
  info["batch"] = config.batch;
  info["shard"] = StrCat(options.shard.index, "/", options.shard.count);
  if (!options.inits.IsAll()) {
    info["inits"] = options.inits.ToString();
  }
  info["policy"] = config.policy.name;
  info["points"] = sum.total_points;
  info["already_done"] = sum.already_done;
  info["ran"] = sum.ran;
  info["wall_s"] = sum.wall_s;
  info["episodes_per_hour"] = sum.episodes_per_hour;
  info["policy_steps"] = sum.steps;
  info["renders"] = sum.renders;
  if (sum.interrupted) info["interrupted"] = true;
  if (!sum.rerun_methods.empty()) {
    info["rerun_changed"] = sum.rerun_methods;
    info["superseded"] = sum.superseded;
  }
  if (config.batch > 1) {
    // Mean requests per batched policy call: how full the batches were.
    info["mean_batch"] = batch_calls > 0 ? static_cast<double>(batch_requests) / batch_calls : 0.0;
  }
  std::ofstream f(sum.out_dir + "/run_info.jsonl", std::ios::app);
  f << info.dump() << "\n";
  return sum;
}

MergeSummary MergeRun(const std::string& dir) {
  FS_CHECK(fs::is_directory(dir), dir, ": no such run directory");
  MergeSummary m;
  m.path = dir + "/episodes.jsonl";
  const FileLock lock(m.path, "episode log");  // no unsharded run appends while it is replaced
  std::vector<EpisodeRecord> records = ReadRunRecords(dir);
  std::map<std::string, size_t> order;
  const std::string cfg = dir + "/config.resolved.yaml";
  if (fs::exists(cfg)) {
    const std::vector<SweepPoint> points = ExpandSweep(LoadSweepConfig(cfg));
    for (const auto& p : points) order.emplace(PointKey(p), order.size());
    m.expected = static_cast<long long>(points.size());
  }
  std::stable_sort(records.begin(), records.end(),
                   [&](const EpisodeRecord& a, const EpisodeRecord& b) {
                     auto ia = order.find(EpisodeKey(a)), ib = order.find(EpisodeKey(b));
                     const size_t x = ia == order.end() ? order.size() : ia->second;
                     const size_t y = ib == order.end() ? order.size() : ib->second;
                     return x < y;
                   });
  const std::string tmp = m.path + ".merge-tmp";
  fs::remove(tmp);
  {
    EpisodeLogWriter w(tmp);
    for (const auto& r : records) w.Append(r);
  }
  fs::rename(tmp, m.path);
  m.records = static_cast<long long>(records.size());
  long long found = 0;
  for (const auto& r : records) found += order.count(EpisodeKey(r));
  m.missing = m.expected > 0 ? m.expected - found : 0;
  return m;
}

void StopOnInterrupt(SweepOptions* options) {
  InstallInterruptHandler();
  options->interrupt = &InterruptRequested();
}

void ThrowIfInterrupted(const SweepSummary& summary, const std::string& how_to_resume) {
  if (!summary.interrupted) return;
  throw Interrupted(StrCat("interrupted after ", summary.already_done + summary.ran, " of ",
                           summary.total_points, " episodes (all recorded); ", how_to_resume));
}

}  // namespace foresight
