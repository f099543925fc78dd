// Running a sweep: parallel workers, resumable append-only JSONL, shards and their merge.
//
// Layout of a run directory (results/<name>/):
//   config.resolved.yaml           the config with all defaults, headed by a comment with the
//                                  git revision, machine and start time (loadable again)
//   episodes.jsonl                 records of an unsharded run, or the merge of the shards
//   episodes.shard-<i>-of-<N>.jsonl  records of shard i
//   run_info.jsonl                 one line per invocation (revision, machine, jobs, shard,
//                                  episodes run, wall time, episodes/hour)
// Every finished episode is appended and flushed at once; a rerun with the same config skips
// every episode already in any episodes*.jsonl of the directory, so an interrupted sweep
// resumes without repeating or losing one. A directory holding a different resolved config is
// refused.
#ifndef FORESIGHT_BENCH_SWEEP_SWEEP_RUN_H_
#define FORESIGHT_BENCH_SWEEP_SWEEP_RUN_H_

#include <atomic>
#include <string>
#include <vector>

#include "bench/records/episode_record.h"
#include "bench/sweep/sweep_config.h"

namespace foresight {

struct SweepOptions {
  std::string out_dir;   // run directory; empty = RepoPath("results/" + config.name)
  int jobs = 2;          // worker threads, each with its own EpisodeRunner (Env, policy)
  Shard shard;           // {0, 1} = everything
  InitRange inits;       // init states to run now (default all), applied after the shard
  bool progress = true;  // progress bar + ETA on stderr
  // Test hook: stop after this many episodes were appended in this invocation (-1 = never),
  // leaving the directory exactly as a kill between two episodes would.
  int stop_after_episodes = -1;
  // When it becomes true (core/interrupt.h's flag, for the CLI), no new work unit starts; the
  // episodes in flight finish and are recorded, and run_info.jsonl says "interrupted". Null =
  // never.
  const std::atomic<bool>* interrupt = nullptr;
  // Test hook: behave as if `interrupt` became true once this many episodes were appended.
  int interrupt_after_episodes = -1;
  // When a policy's files changed since the run started (policy_fingerprints.yaml), set the
  // records of the methods it serves aside (bench/sweep/supersede.h) and run them again,
  // instead of refusing the directory. For a checkpoint retrained in place.
  bool rerun_changed = false;
};

struct SweepSummary {
  std::string out_dir;
  std::string log_path;        // this shard's JSONL
  long long total_points = 0;  // points of this shard
  long long already_done = 0;  // skipped (found in the directory)
  long long ran = 0;           // run by this invocation
  double wall_s = 0.0;
  double episodes_per_hour = 0.0;  // ran / wall time
  long long steps = 0;             // policy steps run
  long long renders = 0;
  bool complete = false;     // every point of the shard has a record
  bool interrupted = false;  // stopped early by SweepOptions::interrupt
  // rerun_changed: the methods whose records were set aside, and how many records moved.
  std::vector<std::string> rerun_methods;
  long long superseded = 0;
};

// Runs (or resumes) the sweep. Throws foresight::Error on config problems or a failing episode
// (records written so far stay valid).
SweepSummary RunSweep(const SweepConfig& config, const SweepOptions& options);

// For a command-line sweep: installs core/interrupt.h's Ctrl-C handler and points
// options->interrupt at its flag.
void StopOnInterrupt(SweepOptions* options);
// Throws Interrupted ("interrupted after N of M episodes (all recorded); <how_to_resume>") when
// the sweep stopped early; returns otherwise.
void ThrowIfInterrupted(const SweepSummary& summary, const std::string& how_to_resume);

// The episodes*.jsonl files directly inside `dir`, and packed episodes*.jsonl.gz ones (read by
// report and compare; a sweep refuses a directory holding one), sorted (none if `dir` does not
// exist).
std::vector<std::string> RunLogFiles(const std::string& dir);

// The JSONL file of a shard inside `dir`.
std::string ShardLogPath(const std::string& dir, const Shard& shard);

// Every record in dir's episodes*.jsonl(.gz) files, deduplicated by EpisodeKey (identical records
// apart from wall_time_s; a conflicting duplicate throws).
std::vector<EpisodeRecord> ReadRunRecords(const std::string& dir);

struct MergeSummary {
  long long records = 0;
  long long expected = 0;  // points of the run's config (0 if it has none)
  long long missing = 0;
  std::string path;
};
// Combines the shard files of `dir` into episodes.jsonl (ordered as the sweep's points), via a
// temporary file and rename. The shard files are kept.
MergeSummary MergeRun(const std::string& dir);

// "hostname, N cores, OS release".
std::string MachineDescription();

}  // namespace foresight

#endif  // FORESIGHT_BENCH_SWEEP_SWEEP_RUN_H_
