// The main job: `foresight` with no subcommand. Runs the default sweep
// (configs/sweeps/default.yaml: a few tasks per suite, a few init states, Delta in {1, 5, 9},
// every method, a small theta ablation) on the CPU into out/default/ (git-ignored; resumed if
// interrupted, so a second run only prints the table), with one worker per core, then writes
// the report there and prints Table 1. `foresight eval` with no flags runs the same sweep into
// results/default/, the committed copy.
#ifndef FORESIGHT_BENCH_REPORT_DEFAULT_JOB_H_
#define FORESIGHT_BENCH_REPORT_DEFAULT_JOB_H_

namespace foresight {

// Returns the process exit status (0 on success, 1 when the sweep left points unrun).
int RunDefaultEvaluation();

}  // namespace foresight

#endif  // FORESIGHT_BENCH_REPORT_DEFAULT_JOB_H_
