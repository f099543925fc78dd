// Paired comparison of two runs of the same sweep points (a policy before and after a change):
// the regression gate behind `foresight compare`. Sweeps are deterministic, so the two runs hold
// the same episodes (same suite, task, init state, method, Delta, Delta_ae, theta and seed) and
// differ only through the policy; pairing them removes the init-state variance that makes two
// unpaired success rates of a few hundred episodes each hard to tell apart.
#ifndef FORESIGHT_BENCH_RECORDS_COMPARE_H_
#define FORESIGHT_BENCH_RECORDS_COMPARE_H_

#include <string>
#include <vector>

#include "bench/records/episode_record.h"

namespace foresight {

struct CompareOptions {
  // A row regresses only when its success rate falls by more than this many percentage points
  // (and the fall is significant). 0 = any significant fall.
  double max_drop_points = 0.0;
  // Family-wise error rate over the gated rows (Holm-Bonferroni, leaving out rows too small to
  // ever reach it), so a gate over many suites and methods does not fail by chance once in every
  // few runs of an unchanged policy.
  double alpha = 0.05;
  // Which rows form the gate's family. kAll: every row, per suite and pooled. kPooled: only the
  // pooled "all" rows (the per-suite rows of a single-suite run when there are none), the rest
  // shown but not gated: a family of 6 instead of 30 keeps Holm from diluting a fall that a
  // small run can only just show (a 48-episode column falling 19 points passed kAll).
  enum class Gate { kAll, kPooled };
  Gate gate = Gate::kAll;
};

// "all" or "pooled"; throws foresight::Error naming `where` and the value otherwise.
CompareOptions::Gate ParseCompareGate(const std::string& value, const std::string& where);

// One row: the paired episodes of one suite and method column (MethodColumn: a theta ablation
// gets a row per threshold), pooled over Delta; suite "all" pools a column over the suites.
struct CompareRow {
  std::string suite;
  std::string method;
  long long paired = 0;
  long long base_successes = 0;
  long long candidate_successes = 0;
  long long lost = 0;       // base succeeded, candidate failed
  long long gained = 0;     // base failed, candidate succeeded
  double p_drop = 1.0;      // McNemarDropPValue(lost, gained)
  double p_adjusted = 1.0;  // Holm-adjusted over the testable rows; 1 for the others
  bool gated = true;        // chosen by CompareOptions::gate
  bool testable = false;    // gated, and enough discordant pairs to reach alpha (Tarone)
  bool regression = false;

  double base_rate() const { return paired == 0 ? 0.0 : double(base_successes) / paired; }
  double candidate_rate() const { return paired == 0 ? 0.0 : double(candidate_successes) / paired; }
};

struct CompareResult {
  std::vector<CompareRow> rows;  // suites and columns in the base run's order, "all" rows last
  long long paired = 0;
  long long base_only = 0;       // episodes of the base run the candidate does not hold
  long long candidate_only = 0;  // and the other way round
  int gated_rows = 0;
  int family = 0;  // the testable rows: Holm's m
  int regressions = 0;
};

// One-sided exact McNemar test: the probability of at least `lost` losses among the
// lost + gained discordant pairs when losing and gaining are equally likely. 1 when there are
// no discordant pairs.
double McNemarDropPValue(long long lost, long long gained);

// Throws foresight::Error when a run holds one episode twice or the runs share no episode.
CompareResult ComparePaired(const std::vector<EpisodeRecord>& base,
                            const std::vector<EpisodeRecord>& candidate,
                            const CompareOptions& options = {});

// Markdown: what was paired, the gate, one table row per CompareRow, and a last line
// "result: ..." naming the regressions.
std::string RenderCompareMarkdown(const CompareResult& result, const CompareOptions& options,
                                  const std::string& base_label,
                                  const std::string& candidate_label);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RECORDS_COMPARE_H_
