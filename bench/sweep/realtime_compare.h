// Real-time executor vs virtual clock on the points of a sweep config.
//
// Each point runs once in real time (bench/runner/realtime_executor.h: Delta calibrated from
// the policy's measured latency) and once on the virtual clock at the Delta / Delta_ae the
// real-time run planned with, i.e. the same effective Delta. Writes <out>/realtime.jsonl (one
// line per point: realtime record + stats + virtual-clock record) and
// <out>/realtime_compare.md (per method: success rates, planned and measured Delta, stalls,
// and how many records are identical). Not resumable: rerun it whole.
#ifndef FORESIGHT_BENCH_SWEEP_REALTIME_COMPARE_H_
#define FORESIGHT_BENCH_SWEEP_REALTIME_COMPARE_H_

#include <string>

#include "bench/runner/realtime_executor.h"
#include "bench/sweep/sweep_config.h"

namespace foresight {

struct RealtimeCompareOptions {
  std::string out_dir;  // empty = RepoPath("results/" + name)
  RealtimeOptions realtime;
  bool progress = true;
};

struct RealtimeCompareSummary {
  std::string markdown_path;
  std::string table;  // the Markdown table
  long long episodes = 0;
  long long identical = 0;  // realtime record == virtual-clock record (wall time aside)
};

RealtimeCompareSummary RunRealtimeComparison(const SweepConfig& config,
                                             const RealtimeCompareOptions& options);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_SWEEP_REALTIME_COMPARE_H_
