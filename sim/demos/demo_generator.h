// `foresight demos`: expert demonstrations for every task, written as LIBERO-layout HDF5 files
// (demo_file.h), resumable and in parallel.
//
// Demonstration k of a task is the k-th *successful* expert episode over the training
// init-state stream (SeedStream::kTrain, never an evaluation state) in index order 0, 1, 2, ...
// Each attempt's outcome is saved as it finishes in `<out>/<suite>/.<stem>.parts/`
// (attempt_<i>.hdf5 for a success, attempt_<i>.fail otherwise; each written to a temp file and
// renamed), so an interrupted run resumes at the next attempt and the merged file is the same as
// an uninterrupted run's. When a task has per_task successes, its parts are merged into
// `<out>/<suite>/<stem>_demo.hdf5` (temp file + rename) and removed.
#ifndef FORESIGHT_SIM_DEMOS_DEMO_GENERATOR_H_
#define FORESIGHT_SIM_DEMOS_DEMO_GENERATOR_H_

#include <functional>
#include <string>
#include <vector>

#include "sim/demos/demo_file.h"
#include "sim/expert/expert_runner.h"
#include "sim/tasks/task_spec.h"

namespace foresight::sim {

struct DemoGenOptions {
  int per_task = 50;     // successful demonstrations per task
  int image_size = 128;  // px, both cameras (LIBERO: 128; 224 for openpi-style data)
  std::string out_dir = "data";
  int jobs = 1;                 // tasks in parallel (threads, each with its own Env)
  int max_attempts_factor = 3;  // give up on a task after per_task * factor attempts
  // Index of the first training init state to try. Attempt i runs init state first_init + i,
  // so a held-out set made with first_init = N shares no episode with any training set of at
  // most N attempts per task (from 0). Its attempts live in their own parts directory.
  int first_init = 0;
  // Give up on a task early when its first `give_up_after` attempts all failed: an expert that
  // cannot solve a task would otherwise spend per_task * factor full-length episodes on it.
  int give_up_after = 10;
  // When a task gives up with some successes, write them as its (short) demo file, so training
  // still sees the task; the report lists it under `partial`.
  bool keep_partial = true;
  // DART-style noise on the executed arm actions (expert_runner.h; the recorded actions stay
  // the expert's own): sigma 0 = clean demos. Noisy demos are attempts of their own (their own
  // parts directory), but their final file has the clean ones' name: give them their own --out.
  // At sigma 0.2 held 10 steps, a round on such demos lowered sync success on exactly their
  // tasks (results/train/dart_2026-12-25): the expert's stiff P control cancels the noise, so
  // its labels vary by about sigma across states a 128 px image cannot tell apart.
  double action_noise = 0.0;
  int noise_hold_steps = 10;
  // > 0: the noise comes in bursts of noise_hold_steps steps about this many steps apart
  // (perturb and recover, ActionNoise::burst_gap); 0: on every step (DART).
  int noise_burst_gap = 0;
  // Testing aid: stop after this many new attempts in total (-1: no limit), as if interrupted.
  int stop_after_attempts = -1;
};

// <out>/<suite>/<stem>_demo.hdf5 for a task (stem = the task file's stem).
std::string DemoFilePath(const TaskSpec& task, const std::string& out_dir);

// Runs one expert episode from training init state `init_index`, rendering observations,
// with `noise.sigma` > 0 the executed actions perturbed (noise.seed is replaced by one from the
// task and the init state). Returns false (and leaves `demo` unspecified) when the expert fails.
bool RecordDemo(const TaskSpec& task, int init_index, int image_size, DemoEpisode* demo,
                ActionNoise noise = {});

struct DemoGenReport {
  int tasks_done = 0;                   // tasks whose final file exists
  int demos_written = 0;                // successful attempts recorded in this run
  int attempts = 0;                     // attempts run in this run
  std::vector<std::string> incomplete;  // tasks not finished (interrupted or too many failures)
  std::vector<std::string> partial;     // tasks written with fewer than per_task demos
};

// Generates (or resumes) the demo files of `tasks`. `progress(done_attempts)` is optional.
DemoGenReport GenerateDemos(const std::vector<const TaskSpec*>& tasks,
                            const DemoGenOptions& options);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_DEMOS_DEMO_GENERATOR_H_
