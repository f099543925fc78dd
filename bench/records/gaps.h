// Where one method stands against others within a run, per suite and Delta: the success-rate
// difference in percentage points with a 95% interval. Every method of a sweep runs the same
// (task, init state) episodes, so the differences are paired on them: the task and init-state
// variance that dominates two unpaired rates cancels, and the interval is the normal one of
// the mean paired difference. This is how a sweep is read against issue #6's target
// (foresight_sched within 2 points of sync at every Delta, ahead of VLASH and RTC on average).
#ifndef FORESIGHT_BENCH_RECORDS_GAPS_H_
#define FORESIGHT_BENCH_RECORDS_GAPS_H_

#include <string>
#include <vector>

#include "bench/records/episode_record.h"

namespace foresight {

struct GapOptions {
  std::string method = "foresight_sched";  // the method column measured (MethodColumn)
  // Against these columns, in this order; a reference with no episodes is left out. A
  // reference without Delta (its records at one latency, as sync) pairs with every Delta.
  std::vector<std::string> references = {"sync", "vlash", "rtc"};
  std::string sync_method = "sync";  // the Delta-free reference
  double margin_points = 2.0;        // "within this many points" of sync counts as met
};

// One cell: method minus reference, in points, over `pairs` episodes paired on (task, init).
// delta = -1: the mean over Delta, per (task, init) that has every Delta of the method; suite
// "mean" is the unweighted mean of the suites (their intervals combined as independent).
struct Gap {
  std::string suite;
  std::string reference;
  int delta = 0;
  long long pairs = 0;
  double method_rate = 0.0;      // percent
  double diff = 0.0;             // points
  double low = 0.0, high = 0.0;  // 95% interval of diff; equal to diff when pairs < 2
};

// Suites in the records' order, then "mean" (with two suites or more); per suite and
// reference the Delta rows ascending, then delta -1. Empty when the method has no episodes.
std::vector<Gap> PairedGaps(const std::vector<EpisodeRecord>& records,
                            const GapOptions& options = {});

// Markdown: per suite one table (rows Delta and Avg, a column per reference, cells
// "diff [low, high]") and a line saying where the target is met. Empty for no gaps.
std::string RenderGapsMarkdown(const std::vector<Gap>& gaps, const GapOptions& options = {});

// suite,reference,latency_steps,pairs,method_rate,diff_points,low,high (latency "avg" for -1).
std::string RenderGapsCsv(const std::vector<Gap>& gaps);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RECORDS_GAPS_H_
