// `foresight train ...`: training and evaluating the small π0.5 policies.
//   train bc --config X [--set k=v ...] [--resume] [--max-minutes M]    behaviour cloning
//   train vlash --config X ...                                          VLASH (state + offsets)
//   train correction --stage 1|2 --config X ...                         correction-aware stages
//   train eval-correction --config X --checkpoint DIR [--out F.md]      held-out WM error table
//   train plot --csv LOG --png OUT                                      loss curve (gnuplot)
// Outputs: results/train/<run>/{log.csv, loss.png, checkpoint/, state/} unless overridden.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/paths.h"

#if defined(FORESIGHT_WITH_TRAIN)
#include "policy/train/eval_correction.h"
#include "policy/train/train_config.h"
#include "policy/train/trainer.h"
#endif

namespace foresight::app {
namespace {

#if defined(FORESIGHT_WITH_TRAIN)

struct TrainCliOptions {
  std::string config;
  std::vector<std::string> sets;
  bool resume = false;
  double max_minutes = 0;
  std::string out_dir, state_dir, export_dir;
  int stage = 1;
  bool no_progress = false;
  bool export_on_stop = false;
  bool fit_schedule = false;
  // eval-correction
  std::string checkpoint;
  std::string report = "results/train/correction_eval.md";
  int stride = 2;
  // plot
  std::string csv, png;
};

std::string CommandLine(const char* mode, const TrainCliOptions& o) {
  std::string s = StrCat("foresight train ", mode, " --config ", o.config);
  if (std::string(mode) == "correction") s += StrCat(" --stage ", o.stage);
  for (const auto& k : o.sets) s += " --set " + k;
  // The fitted step count depends on the budget.
  if (o.fit_schedule) s += StrCat(" --max-minutes ", o.max_minutes, " --fit-schedule");
  return s;
}

void RunTrain(const char* mode, const TrainCliOptions& o) {
  std::vector<std::string> sets = o.sets;
  std::string m = mode;
  if (m == "correction") {
    FS_CHECK(o.stage == 1 || o.stage == 2, "--stage must be 1 or 2, got ", o.stage);
    m = o.stage == 1 ? "correction1" : "correction2";
  }
  FS_CHECK(!o.fit_schedule || o.max_minutes > 0, "--fit-schedule needs --max-minutes, got ",
           o.max_minutes);
  sets.insert(sets.begin(), "mode=" + m);
  train::TrainConfig cfg = train::LoadTrainConfig(RepoPath(o.config), sets);
  train::RunOptions ro;
  ro.resume = o.resume;
  ro.max_minutes = o.max_minutes;
  ro.out_dir = o.out_dir.empty() ? "" : RepoPath(o.out_dir);
  ro.state_dir = o.state_dir.empty() ? "" : RepoPath(o.state_dir);
  ro.export_dir = o.export_dir.empty() ? "" : RepoPath(o.export_dir);
  ro.command_line = CommandLine(mode, o);
  ro.progress = !o.no_progress;
  ro.export_on_stop = o.export_on_stop;
  ro.fit_schedule = o.fit_schedule;
  InstallInterruptHandler();
  ro.interrupt = &InterruptRequested();
  train::RunSummary s = train::Train(cfg, ro);
  if (s.end_step == s.start_step && !s.interrupted) {  // nothing trained: no losses to show
    std::printf("run %s (%s): %s at step %lld of %lld%s\n", cfg.run.c_str(),
                train::TrainModeName(cfg.mode), s.finished ? "already finished" : "no step done",
                static_cast<long long>(s.end_step), static_cast<long long>(s.planned_steps),
                s.finished ? StrCat(", exported ", s.export_dir).c_str() : ", not finished");
    return;
  }
  std::printf("run %s (%s): steps %lld -> %lld of %lld, loss %.5f -> %.5f, %.1f samples/s%s\n",
              cfg.run.c_str(), train::TrainModeName(cfg.mode), static_cast<long long>(s.start_step),
              static_cast<long long>(s.end_step), static_cast<long long>(s.planned_steps),
              s.first_loss, s.last_loss, s.samples_per_s,
              s.finished ? StrCat(", exported ", s.export_dir).c_str() : ", not finished");
  if (cfg.mode == train::TrainMode::kCorrectionStage1) {
    std::printf(
        "future-token use (loss with stale reducer(H_t) minus with the %s, last window): "
        "%+.5f\n",
        cfg.predicted_future > 0 ? "tokens trained on (correction.predicted_future)"
                                 : "true future tokens",
        s.last_aux);
  }
  if (s.interrupted) {
    throw Interrupted(
        StrCat("interrupted at step ", s.end_step, " (state saved); rerun with --resume"));
  }
}

void AddTrainOptions(CLI::App* c, TrainCliOptions& o) {
  c->add_option("--config", o.config, "training config YAML (configs/train/*.yaml)")->required();
  c->add_option("--set", o.sets, "override a config field: key=value (dotted keys)");
  c->add_flag("--resume", o.resume, "continue from the run's last checkpoint if there is one");
  c->add_option("--max-minutes", o.max_minutes,
                "checkpoint and exit cleanly after this many minutes (resume later)");
  c->add_option("--out", o.out_dir, "results directory (default results/train/<run>)");
  c->add_option("--state-dir", o.state_dir, "resumable state directory (default <out>/state)");
  c->add_option("--export-dir", o.export_dir,
                "exported checkpoint directory (default <out>/checkpoint)");
  c->add_flag("--no-progress", o.no_progress, "no progress bar");
  c->add_flag("--export-on-stop", o.export_on_stop,
              "when --max-minutes stops the run, export its current weights as well");
  c->add_flag("--fit-schedule", o.fit_schedule,
              "with --max-minutes: time the warm-up's steps and shorten `steps` so the cosine "
              "schedule ends inside the minutes (fixed once, kept on --resume)");
}

void AddTrainCommand(CLI::App& root) {
  auto opts = std::make_shared<TrainCliOptions>();
  CLI::App* train = root.add_subcommand("train", "train the small pi0.5 policies");
  train->require_subcommand(1);
  for (const char* mode : {"bc", "vlash"}) {
    CLI::App* c = train->add_subcommand(mode, std::string(mode) == "bc"
                                                  ? "behaviour cloning (flow matching)"
                                                  : "VLASH: state conditioning + random offsets");
    AddTrainOptions(c, *opts);
    c->callback([opts, mode] { RunTrain(mode, *opts); });
  }
  CLI::App* corr = train->add_subcommand("correction", "correction-aware training, stage 1 or 2");
  AddTrainOptions(corr, *opts);
  corr->add_option("--stage", opts->stage, "1: reducer + expert; 2: correction module")->required();
  corr->callback([opts] { RunTrain("correction", *opts); });

  CLI::App* ev = train->add_subcommand(
      "eval-correction", "held-out prediction error of a correction checkpoint per delta");
  ev->add_option("--config", opts->config, "training config (for data paths and the split)")
      ->required();
  ev->add_option("--set", opts->sets, "override a config field: key=value");
  ev->add_option("--checkpoint", opts->checkpoint, "exported correction checkpoint directory")
      ->required();
  ev->add_option("--out", opts->report, "markdown report path");
  ev->add_option("--stride", opts->stride, "frames between evaluated t");
  ev->callback([opts] {
    train::TrainConfig cfg = train::LoadTrainConfig(RepoPath(opts->config), opts->sets);
    auto source = train::LoadTrainingDemos(cfg);
    train::CorrectionEvalOptions eo;
    eo.checkpoint = opts->checkpoint;
    eo.stride = opts->stride;
    eo.delta_max = cfg.delta_max;
    eo.device = cfg.device;
    auto rows = train::EvalCorrection(cfg, *source, eo);
    const std::string prov = StrCat(
        "Command: `foresight train eval-correction --config ", opts->config, " --checkpoint ",
        opts->checkpoint, "`; data hash ", source->Fingerprint(), "; git ", GitRevision(), ".");
    const std::string md = train::CorrectionEvalMarkdown(rows, eo, prov);
    const std::string path = RepoPath(opts->report);
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << md;
    std::printf("%s\nwrote %s\n", md.c_str(), path.c_str());
  });

  CLI::App* plot = train->add_subcommand("plot", "loss curve PNG from a training log.csv");
  plot->add_option("--csv", opts->csv, "log.csv")->required();
  plot->add_option("--png", opts->png, "output PNG")->required();
  plot->callback([opts] {
    FS_CHECK(train::PlotLossCurve(RepoPath(opts->csv), RepoPath(opts->png), opts->csv), "plotting ",
             opts->csv, " failed");
  });
}

#else

void AddTrainCommand(CLI::App& root) {
  CLI::App* train = root.add_subcommand("train", "train the small pi0.5 policies (needs libtorch)");
  train->callback([] { throw Error("foresight was built without libtorch: no training"); });
}

#endif

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddTrainCommand);

}  // namespace foresight::app
