// The main job: `foresight eval` with no flags (and, once the lead registers it, `foresight`
// with no subcommand): the default sweep (configs/sweeps/default.yaml) on CPU into
// results/default, resumed if interrupted, then the report; prints Table 1.
#ifndef FORESIGHT_BENCH_REPORT_DEFAULT_JOB_H_
#define FORESIGHT_BENCH_REPORT_DEFAULT_JOB_H_

namespace foresight {

// Returns the process exit status (0 on success). Register with
// app::RegisterDefaultJob(&foresight::RunDefaultEvaluation).
int RunDefaultEvaluation();

}  // namespace foresight

#endif  // FORESIGHT_BENCH_REPORT_DEFAULT_JOB_H_
