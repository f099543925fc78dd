// Success-rate tables in the shape of the paper's Table 1: one row per Delta, per suite one
// column per method, the Sync row on top, the average over Delta at the bottom.
#ifndef FORESIGHT_BENCH_RECORDS_TABLE_H_
#define FORESIGHT_BENCH_RECORDS_TABLE_H_

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "bench/records/episode_record.h"

namespace foresight {

struct TableOptions {
  std::string sync_method = "sync";  // records of this method form the Sync row (any Delta)
  // Column order of the other methods; empty = the order they first appear in the records.
  std::vector<std::string> methods;
  // Display names; a method missing here is shown by its registry name.
  std::map<std::string, std::string> labels = {{"vlash", "VLASH"},
                                               {"rtc", "RTC"},
                                               {"foresight", "Ours"},
                                               {"foresight_sched", "+Sched"},
                                               {"naive_async", "Naive"}};
  bool show_counts = true;  // append "(n)" episode counts to Markdown cells
};

// One table cell: all episodes of (suite, method column, Delta).
struct TableCell {
  long long episodes = 0;
  long long successes = 0;
  double rate() const { return episodes == 0 ? 0.0 : static_cast<double>(successes) / episodes; }
};

// Appends x to v unless v holds it: a list in first-seen order (suites, columns, Delta rows).
template <typename T>
void AddUnique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

// Method column name of a record: the method, plus "@theta=<value>" when it has a theta, so
// a theta ablation gets one column per threshold.
std::string MethodColumn(const EpisodeRecord& rec);

// Markdown table. Cells are success rates in percent with one decimal, "-" for no episodes.
// The Avg row is the unweighted mean of the Delta rows that have episodes (as the paper's).
std::string RenderTableMarkdown(const std::vector<EpisodeRecord>& records,
                                const TableOptions& options = {});

// Long-format CSV: suite,method,latency_steps,episodes,successes,success_rate,wilson_low,
// wilson_high; Sync cells have method = sync_method and latency_steps = "sync", averages have
// latency_steps = "avg" (rate = mean over Delta; counts summed; Wilson on the pooled counts).
std::string RenderTableCsv(const std::vector<EpisodeRecord>& records,
                           const TableOptions& options = {});

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RECORDS_TABLE_H_
