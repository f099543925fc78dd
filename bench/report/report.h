// Reports of a run directory: Table 1 (Markdown + CSV, episode counts, 95% Wilson intervals),
// per-task tables, paired gaps of foresight_sched against sync, VLASH and RTC (gaps.csv,
// bench/records/gaps.h), latency metrics, and PNG plots drawn by gnuplot from generated scripts:
//   plots/success_vs_delta.png   success rate vs Delta, one panel per suite, one line per method
//   plots/theta_ablation.png     success rate and control frequency vs theta (+ no-sched line)
//   plots/confidence_episode.png one foresight_sched episode's confidence over time, VLM calls
//                                marked, theta drawn (the paper's Figure 6)
#ifndef FORESIGHT_BENCH_REPORT_REPORT_H_
#define FORESIGHT_BENCH_REPORT_REPORT_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/records/episode_record.h"
#include "bench/sweep/sweep_config.h"

namespace foresight {

struct ReportOptions {
  bool plots = true;  // run gnuplot (skipped with a warning when it is missing)
  std::string gnuplot = "gnuplot";
  // Only the records (and config points) of these init states: the complete block of a sweep
  // filled coarse to fine, whose suite averages weigh every task alike (default: all).
  InitRange inits;
  // Instead of `inits`: per suite, init states 0..K-1 with K the longest prefix whose every
  // config point is recorded, so a sweep filled coarse to fine, and unevenly across suites,
  // reports each suite on a complete block (every task weighed alike) as large as it has.
  // Needs the run's config.resolved.yaml; a suite without a complete init state 0 is left out.
  bool balanced = false;
  // Where the report goes (created); empty = the run directory itself.
  std::string out_dir;
};

struct ReportOutputs {
  std::string markdown;            // report.md path
  std::string table_markdown;      // the Table-1 Markdown itself (to print)
  std::vector<std::string> files;  // everything written
  std::vector<std::string> warnings;
  long long episodes = 0;
  long long expected = 0;  // points of the run's config (0 without config.resolved.yaml)
  long long covered = 0;   // of those, the ones with a record
  std::map<std::string, int> prefix;  // balanced: suite -> K (init states 0..K-1 reported)
};

// Reads RUN_DIR (episodes*.jsonl and config.resolved.yaml when present) and writes report.md,
// table1.csv, per_task.csv, gaps.csv (when foresight_sched and a reference ran), metrics.csv
// and plots/ into it. Throws Error for an empty run.
ReportOutputs WriteReport(const std::string& run_dir, const ReportOptions& options = {});

// Records of the main product (Table 1), theta stripped from foresight_sched at the main theta
// so it renders as "+Sched"; all records when `config` is empty.
std::vector<EpisodeRecord> MainTableRecords(const std::vector<EpisodeRecord>& records,
                                            const std::optional<SweepConfig>& config);

// Markdown table of success rates with 95% Wilson intervals and counts, one row per
// (suite, method, Delta).
std::string RenderWilsonMarkdown(const std::vector<EpisodeRecord>& records);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_REPORT_REPORT_H_
