// The training loop: BC, VLASH and the two correction stages (libtorch; CPU and CUDA).
//
// Deterministic: batch `s` (samples, augmentation) and its flow noise/times depend only on the
// seed and s, so the resumable state is the model, the EMA, the optimiser and the step. On CPU a
// resumed run ends bit for bit where an uninterrupted one does (tested).
#ifndef FORESIGHT_POLICY_TRAIN_TRAINER_H_
#define FORESIGHT_POLICY_TRAIN_TRAINER_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "policy/train/demo_source.h"
#include "policy/train/train_config.h"

namespace foresight::train {

struct RunOptions {
  bool resume = false;        // continue from <state_dir>/state.pt when present
  double max_minutes = 0;     // > 0: checkpoint and return after this much wall time
  // max_minutes counts from here (construction, i.e. before the demos are loaded).
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::int64_t stop_at_step = 0;  // > 0: checkpoint and return before this step (tests)
  std::string out_dir;        // default results/train/<run>; log.csv, loss.png
  std::string state_dir;      // default <out_dir>/state: resumable state
  std::string export_dir;     // default <out_dir>/checkpoint: the exported checkpoint
  std::string command_line;   // provenance
  bool progress = true;       // progress bar on stderr
  // On a time/step stop, also export the current (EMA) weights, so a time-boxed run always
  // leaves a usable checkpoint; its metadata records the steps done and planned.
  bool export_on_stop = false;
  // With max_minutes, on a run from step 0: time the warm-up's steps and cut the config's
  // `steps` to what fits the minutes left, so the cosine schedule ends inside the budget
  // instead of being stopped at a high learning rate (short GPU sessions whose speed is not
  // known in advance). The fitted count is fixed once, before the schedule depends on it
  // (inside the warm-up), saved in the state and kept on resume; never more than `steps`.
  bool fit_schedule = false;
  // When it becomes true (core/interrupt.h's flag, for the CLI): stop before the next step as a
  // max_minutes stop does (state saved, export_on_stop honoured). Null = never.
  const std::atomic<bool>* interrupt = nullptr;
};

struct RunSummary {
  std::int64_t start_step = 0;
  std::int64_t end_step = 0;   // steps done when returning
  bool finished = false;       // end_step == steps and the checkpoint was exported
  bool interrupted = false;    // stopped early by RunOptions::interrupt
  double last_loss = 0;        // mean loss of the last logged window
  double first_loss = 0;       // mean loss of the first logged window of this call
  // Mean aux of the last logged window (log.csv's aux column): stage 2's L_pred; stage 1's
  // loss with stale future tokens reducer(H_t) minus the loss with the tokens it trains on
  // (reducer(H_{t+delta}), or under correction.predicted_future the mix with the module's
  // prediction), measured on logged steps (near 0: the expert ignores the future tokens); else 0.
  double last_aux = 0;
  double samples_per_s = 0;
  std::int64_t planned_steps = 0;  // the config's steps, or the fitted count (fit_schedule)
  std::string export_dir;
};

// The learning rate of `step` (0-based) in a run of `total` steps: linear warm-up to o.lr, then
// a cosine decay to o.lr * o.min_lr_ratio at the last step.
double LearningRate(const OptimConfig& o, std::int64_t step, std::int64_t total);

// Reads the demonstrations named by cfg.data and trains.
RunSummary Train(const TrainConfig& cfg, const RunOptions& opts);
// Trains on an explicit source (tests, fixtures).
RunSummary Train(const TrainConfig& cfg, const DemoSource& source, const RunOptions& opts);

// Loads cfg.data's demos (FindDemoFiles + LoadHdf5Demos, honouring max_tasks).
std::unique_ptr<DemoSource> LoadTrainingDemos(const TrainConfig& cfg);

// Writes <png> from a log.csv with gnuplot (loss, log scale, vs step); returns false (and says
// why on stderr) when gnuplot is missing or fails.
bool PlotLossCurve(const std::string& csv, const std::string& png, const std::string& title);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_TRAINER_H_
