#include "bench/report/default_job.h"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "bench/report/report.h"
#include "bench/sweep/sweep_run.h"
#include "core/paths.h"

namespace foresight {

int RunDefaultEvaluation() {
  const SweepConfig config = LoadSweepConfig(RepoPath("configs/sweeps/default.yaml"));
  SweepOptions opts;
  opts.out_dir = RepoPath("out/default");
  opts.jobs = std::max(1u, std::thread::hardware_concurrency());
  std::printf("default job: sweep '%s' (configs/sweeps/default.yaml), %d workers -> %s\n",
              config.name.c_str(), opts.jobs, opts.out_dir.c_str());
  std::fflush(stdout);
  // out/default is the main job's scratch run: after a pull that brings retrained checkpoints,
  // set the changed methods' records aside and rerun them rather than refuse the directory.
  opts.rerun_changed = true;
  StopOnInterrupt(&opts);
  const SweepSummary s = RunSweep(config, opts);
  std::printf("%lld episodes (%lld resumed) in %.1f s, %.0f episodes/hour -> %s\n", s.ran,
              s.already_done, s.wall_s, s.episodes_per_hour, s.out_dir.c_str());
  ThrowIfInterrupted(s, "run `foresight` again to resume");
  const ReportOutputs r = WriteReport(s.out_dir);
  std::printf("\n%s\n", r.table_markdown.c_str());
  for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("report: %s\n", r.markdown.c_str());
  return s.complete ? 0 : 1;
}

}  // namespace foresight
