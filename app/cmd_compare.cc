// `foresight compare BASE_RUN CANDIDATE_RUN`: the success-rate regression gate between two runs
// of one sweep config (bench/records/compare.h). Exit status 0 when no row regresses, 3 when
// one does (after printing the table), 1 on bad input: a CI job fails on either.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/command.h"
#include "bench/records/compare.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"
#include "core/paths.h"

namespace foresight::app {
namespace {

constexpr int kRegressionExitCode = 3;

std::vector<EpisodeRecord> LoadRun(const std::string& dir) {
  FS_CHECK(std::filesystem::is_directory(dir), dir, ": not a run directory");
  std::vector<EpisodeRecord> records = ReadRunRecords(dir);
  FS_CHECK(!records.empty(), dir, ": no episode records (episodes*.jsonl or episodes*.jsonl.gz)");
  return records;
}

struct CompareArgs {
  std::string base;
  std::string candidate;
  std::string out;
  std::string gate = "all";
  CompareOptions options;
};

void AddCompareCommand(CLI::App& root) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = root.add_subcommand(
      "compare", "Paired success-rate comparison of two runs of one sweep; exit 3 on a regression");
  cmd->add_option("base_run", a->base, "run directory of the reference policy")->required();
  cmd->add_option("candidate_run", a->candidate, "run directory of the policy under test")
      ->required();
  cmd->add_option("--max-drop", a->options.max_drop_points,
                  "tolerated fall in success, percentage points (default 0: any significant "
                  "fall regresses)");
  cmd->add_option("--alpha", a->options.alpha,
                  "family-wise significance level over all rows, Holm-Bonferroni (default 0.05)");
  cmd->add_option("--gate", a->gate,
                  "which rows are gated: all (per suite and pooled, the default) or pooled (only "
                  "the rows pooled over suites; more power for small runs)");
  cmd->add_option("--out", a->out, "also write the Markdown table to this file");
  cmd->callback([a] {
    a->options.gate = ParseCompareGate(a->gate, "--gate");
    const CompareResult r = ComparePaired(LoadRun(a->base), LoadRun(a->candidate), a->options);
    const std::string md = RenderCompareMarkdown(r, a->options, a->base, a->candidate);
    std::printf("%s", md.c_str());
    std::fflush(stdout);
    if (!a->out.empty()) {
      WriteFileAtomically(a->out, md);
      std::fprintf(stderr, "wrote %s\n", a->out.c_str());
    }
    if (r.regressions > 0) throw ExitStatus{kRegressionExitCode};
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddCompareCommand);

}  // namespace foresight::app
