// `foresight eval`: closed-loop evaluation sweeps (bench/sweep), their merge, and the
// real-time executor comparison. With no flags: the default sweep + report (the main job).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "bench/report/report.h"
#include "bench/sweep/realtime_compare.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"
#include "core/paths.h"

namespace foresight::app {
namespace {

struct EvalArgs {
  std::string config;
  std::vector<std::string> sets;
  int jobs = 2;
  int batch = 0;  // 0 = the config's
  std::string shard = "0/1";
  std::string inits = "all";
  std::string out;
  bool no_report = false;
  bool rerun_changed = false;
  bool realtime = false;
  double realtime_hz = 0;  // 0 = the config's control_hz
  std::string merge_dir;
};

void RunEval(const EvalArgs& a) {
  const std::string path = RepoPath(a.config.empty() ? "configs/sweeps/default.yaml" : a.config);
  std::vector<std::string> sets = a.sets;
  if (a.batch > 0) sets.push_back(StrCat("batch=", a.batch));
  const SweepConfig config = LoadSweepConfig(path, sets);
  if (a.realtime) {
    // One episode at a time: a second episode (or a batch member) beside it would change the
    // latency it measures.
    if (config.batch != 1) {
      std::fprintf(stderr,
                   "foresight eval --realtime: batch %d does not apply (one episode at a time in "
                   "wall-clock time; --jobs neither)\n",
                   config.batch);
    }
    RealtimeCompareOptions o;
    o.out_dir = a.out;
    o.realtime.control_hz = a.realtime_hz > 0 ? a.realtime_hz : config.control_hz;
    const RealtimeCompareSummary s = RunRealtimeComparison(config, o);
    std::printf("%s\n%lld / %lld records identical; wrote %s\n", s.table.c_str(), s.identical,
                s.episodes, s.markdown_path.c_str());
    return;
  }
  SweepOptions o;
  o.out_dir = a.out;
  o.jobs = a.jobs;
  o.shard = ParseShard(a.shard);
  o.inits = ParseInitRange(a.inits);
  o.rerun_changed = a.rerun_changed;
  StopOnInterrupt(&o);
  const SweepSummary s = RunSweep(config, o);
  const std::string scope =
      o.inits.IsAll() ? "this shard" : StrCat("this shard's --inits ", a.inits);
  std::printf(
      "%lld episodes run, %lld already done, of %lld in %s; %.1f s, %.0f "
      "episodes/hour -> %s\n",
      s.ran, s.already_done, s.total_points, scope.c_str(), s.wall_s, s.episodes_per_hour,
      s.log_path.c_str());
  ThrowIfInterrupted(s, "run the same command again to resume");
  if (o.shard.count > 1) {
    std::printf("shard %d/%d %s; when all shards are done: foresight eval merge %s\n",
                o.shard.index, o.shard.count, s.complete ? "complete" : "INCOMPLETE",
                s.out_dir.c_str());
    return;
  }
  if (!a.no_report) {
    const ReportOutputs r = WriteReport(s.out_dir);
    std::printf("\n%s\nreport: %s\n", r.table_markdown.c_str(), r.markdown.c_str());
    for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
}

void AddEvalCommand(CLI::App& root) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = root.add_subcommand(
      "eval", "Closed-loop evaluation sweep (default: configs/sweeps/default.yaml + report)");
  cmd->add_option("--config", a->config, "sweep config (configs/sweeps/*.yaml)");
  cmd->add_option("--set", a->sets, "override a config key: key=value (YAML value), repeatable");
  cmd->add_option("--jobs,-j", a->jobs, "worker threads")->capture_default_str();
  cmd->add_option("--batch", a->batch,
                  "episodes per worker at once, policy calls batched (= --set batch=K)");
  cmd->add_option("--shard", a->shard, "run shard i of N (i/N)")->capture_default_str();
  cmd->add_option("--inits", a->inits,
                  "run only the init states A:B (A <= init < B) of every task, to fill a long "
                  "sweep's table coarse-to-fine; records equal a whole run's")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "run directory (default results/<name>)");
  cmd->add_flag("--no-report", a->no_report, "skip the report after the sweep");
  cmd->add_flag("--rerun-changed", a->rerun_changed,
                "when a checkpoint changed since the run started, move the records of the "
                "methods it serves to <out>/superseded/ and run them again (default: refuse)");
  cmd->add_flag("--realtime", a->realtime,
                "real-time executor vs virtual clock on the config's points");
  cmd->add_option("--realtime-hz", a->realtime_hz, "wall-clock tick rate (default control_hz)");
  CLI::App* merge = cmd->add_subcommand("merge", "Merge a run's shard files into episodes.jsonl");
  merge->add_option("run_dir", a->merge_dir, "run directory")->required();
  merge->callback([a] {
    const MergeSummary m = MergeRun(a->merge_dir);
    std::printf("merged %lld records into %s", m.records, m.path.c_str());
    if (m.expected > 0) std::printf(" (%lld expected, %lld missing)", m.expected, m.missing);
    std::printf("\n");
  });
  cmd->callback([a, cmd, merge] {
    if (merge->parsed()) return;
    (void)cmd;
    RunEval(*a);
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddEvalCommand);

}  // namespace foresight::app
