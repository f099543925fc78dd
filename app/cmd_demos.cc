// `foresight demos`: scripted-expert demonstrations in LIBERO's HDF5 layout, one file per task
// (data/<suite>/<task_stem>_demo.hdf5), resumable and in parallel. See
// sim/demos/demo_generator.h for the resume rule and sim/demos/demo_file.h for the layout.
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "app/command.h"
#include "bench/sweep/sweep_config.h"
#include "core/error.h"
#include "sim/demos/demo_generator.h"
#include "sim/tasks/task_registry.h"

namespace foresight::app {
namespace {

void AddDemosCommand(CLI::App& root) {
  auto suite = std::make_shared<std::string>();
  auto task = std::make_shared<std::string>();
  auto opts = std::make_shared<sim::DemoGenOptions>();
  opts->jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  CLI::App* cmd = root.add_subcommand(
      "demos", "Write expert demonstrations (LIBERO HDF5 layout) from training init states");
  cmd->add_option("--suite", *suite, "only this suite");
  cmd->add_option("--task", *task, "only this task (index within --suite, or <suite>/<index>)");
  cmd->add_option("--per-task", opts->per_task, "successful demos per task")->capture_default_str();
  cmd->add_option("--size", opts->image_size, "image size, px (128 as LIBERO; 224 available)")
      ->capture_default_str();
  cmd->add_option("--out", opts->out_dir, "output directory")->capture_default_str();
  cmd->add_option("--jobs", opts->jobs, "tasks in parallel")->capture_default_str();
  cmd->add_option("--give-up-after", opts->give_up_after,
                  "abandon a task whose first N attempts all fail (0: never)")
      ->capture_default_str();
  auto shard = std::make_shared<std::string>("0/1");
  cmd->add_option("--shard", *shard,
                  "only the tasks k with k % N == i, in registry order (i/N): one process per "
                  "shard keeps each renderer in its own process")
      ->capture_default_str();
  cmd->add_option("--first-init", opts->first_init,
                  "first training init state to try (e.g. 100 for held-out demos that no "
                  "training set of up to 100 attempts per task contains; use its own --out)")
      ->capture_default_str();
  cmd->add_option("--action-noise", opts->action_noise,
                  "DART-style noise: std of Gaussian noise added to the executed arm actions "
                  "(action units; the recorded actions stay the expert's); 0 = clean demos. "
                  "Noisy demos keep the clean file names: give them their own --out. At 0.2, "
                  "training on them lowered sync success (results/train/dart_2026-12-25)")
      ->capture_default_str();
  cmd->add_option("--noise-hold", opts->noise_hold_steps,
                  "steps each noise draw is held (one action chunk; a burst's length)")
      ->capture_default_str();
  cmd->add_option("--noise-burst-gap", opts->noise_burst_gap,
                  "perturb and recover: noise only in bursts of --noise-hold steps, this many "
                  "steps apart on average, with clean expert recovery between; training masks "
                  "the targets a burst came before in their chunk. 0 = noise on every step")
      ->capture_default_str();
  cmd->add_flag("!--no-partial", opts->keep_partial,
                "write no file for a task that ends short of --per-task demos");
  cmd->callback([=] {
    std::vector<const sim::TaskSpec*> tasks;
    if (!task->empty()) {
      const std::string key =
          (!suite->empty() && task->find('/') == std::string::npos) ? *suite + "/" + *task : *task;
      tasks.push_back(&sim::FindTask(key));
    } else {
      for (const auto& t : sim::AllTasks()) {
        if (suite->empty() || t.suite == *suite) tasks.push_back(&t);
      }
    }
    FS_CHECK(!tasks.empty(), "no tasks in suite '", *suite, "'");
    const Shard sh = ParseShard(*shard);
    std::vector<const sim::TaskSpec*> mine;
    for (size_t k = 0; k < tasks.size(); ++k) {
      if (static_cast<int>(k % sh.count) == sh.index) mine.push_back(tasks[k]);
    }
    FS_CHECK(!mine.empty(), "--shard ", *shard, " selects none of the ", tasks.size(), " tasks");
    tasks = std::move(mine);
    const sim::DemoGenReport r = sim::GenerateDemos(tasks, *opts);
    std::printf("demos: %d/%zu task files complete, %d demos recorded in %d attempts this run\n",
                r.tasks_done, tasks.size(), r.demos_written, r.attempts);
    for (const auto& id : r.partial) std::printf("  partial: %s\n", id.c_str());
    for (const auto& id : r.incomplete) std::printf("  incomplete: %s\n", id.c_str());
    FS_CHECK(r.incomplete.empty(), r.incomplete.size(),
             " task(s) incomplete (rerun to resume; see above)");
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddDemosCommand);

}  // namespace foresight::app
