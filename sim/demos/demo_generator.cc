#include "sim/demos/demo_generator.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/fnv.h"
#include "core/paths.h"
#include "core/progress.h"
#include "core/rng.h"
#include "sim/expert/expert_runner.h"
#include "sim/tasks/init_generation.h"

namespace foresight::sim {
namespace {

namespace fs = std::filesystem;

std::string Stem(const TaskSpec& task) { return fs::path(task.file).stem().string(); }

fs::path PartsDir(const TaskSpec& task, const DemoGenOptions& o) {
  const std::string from = o.first_init > 0 ? "-from-" + std::to_string(o.first_init) : "";
  const std::string noise =
      o.action_noise > 0 ? StrCat("-noise-", o.action_noise, "x", o.noise_hold_steps) : "";
  const std::string bursts =
      o.action_noise > 0 && o.noise_burst_gap > 0 ? StrCat("-every-", o.noise_burst_gap) : "";
  return fs::path(o.out_dir) / task.suite / ("." + Stem(task) + ".parts" + from + noise + bursts);
}

DemoFileInfo InfoFor(const TaskSpec& task, const DemoGenOptions& o) {
  const int image_size = o.image_size;
  DemoFileInfo info;
  info.language_instruction = task.instruction;
  info.suite = task.suite;
  info.task_id = task.id;
  info.task_index = task.index;
  info.arena = task.arena;
  info.image_size = image_size;
  info.control_hz = 20;
  info.init_stream = "train";
  info.git_revision = GitRevision();
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "{\"suite\": \"%s\", \"task\": \"%s\", \"task_index\": %d, \"arena\": \"%s\", "
                "\"image_size\": %d, \"control_hz\": 20, \"num_wait_steps\": 10, "
                "\"max_steps\": %d, \"init_stream\": \"train\", \"controller\": \"OSC_POSE\", "
                "\"action_noise\": %.17g, \"noise_hold_steps\": %d, \"noise_burst_gap\": %d}",
                task.suite.c_str(), task.id.c_str(), task.index, task.arena.c_str(), image_size,
                task.max_steps, o.action_noise, o.noise_hold_steps, o.noise_burst_gap);
  info.env_args = buf;
  return info;
}

void Touch(const fs::path& p) {
  const fs::path tmp = p.string() + ".tmp";
  { std::ofstream(tmp) << "failed\n"; }
  fs::rename(tmp, p);
}

}  // namespace

std::string DemoFilePath(const TaskSpec& task, const std::string& out_dir) {
  return (fs::path(out_dir) / task.suite / (Stem(task) + "_demo.hdf5")).string();
}

bool RecordDemo(const TaskSpec& task, int init_index, int image_size, DemoEpisode* demo,
                ActionNoise noise) {
  const InitState init = GenerateInitState(task, SeedStream::kTrain, init_index);
  auto scene = SceneFor(task, init);
  EpisodeOptions eo;
  eo.env.image_width = image_size;
  eo.env.image_height = image_size;
  Episode episode(scene, init, eo);
  DemoEpisode e;
  e.init_index = init_index;
  e.image_size = image_size;
  const mjModel* m = scene->model()->raw();
  e.state_dim = 1 + m->nq + m->nv;
  auto record_obs = [&](Episode& ep) {
    const Observation obs = ep.Observe(true);
    FS_CHECK(obs.agentview.width == image_size && obs.agentview.height == image_size,
             "demo: rendered image is ", obs.agentview.width, "x", obs.agentview.height);
    e.agentview_rgb.insert(e.agentview_rgb.end(), obs.agentview.pixels.begin(),
                           obs.agentview.pixels.end());
    e.eye_in_hand_rgb.insert(e.eye_in_hand_rgb.end(), obs.wrist.pixels.begin(),
                             obs.wrist.pixels.end());
    for (int i = 0; i < 3; ++i) e.ee_pos.push_back(obs.proprio[i]);
    for (int i = 0; i < 3; ++i) e.ee_ori.push_back(obs.proprio[3 + i]);
    e.gripper_states.push_back(obs.proprio[6]);
    e.gripper_states.push_back(obs.proprio[7]);
    for (int i = 0; i < 7; ++i) e.joint_states.push_back(obs.joint_pos[i]);
    const mjData* d = ep.env().data();
    e.states.push_back(d->time);
    e.states.insert(e.states.end(), d->qpos, d->qpos + m->nq);
    e.states.insert(e.states.end(), d->qvel, d->qvel + m->nv);
  };
  noise.seed = SeedFor(
      {Fnv1a64Of(task.id, kFnvTruncatedBasis), static_cast<std::uint64_t>(init_index), 0xDA27});
  const ExpertEpisodeResult r = RunExpertEpisode(episode, {}, record_obs, {}, noise);
  if (!r.success) return false;
  e.num_samples = static_cast<int>(r.actions.size());
  for (const Action& a : r.actions) e.actions.insert(e.actions.end(), a.begin(), a.end());
  e.rewards.assign(e.num_samples, 0.0);
  e.dones.assign(e.num_samples, 0);
  e.rewards.back() = 1.0;
  e.dones.back() = 1;
  e.perturbed = r.perturbed;
  *demo = std::move(e);
  return true;
}

DemoGenReport GenerateDemos(const std::vector<const TaskSpec*>& tasks,
                            const DemoGenOptions& options) {
  FS_CHECK(options.per_task > 0, "--per-task must be > 0, got ", options.per_task);
  FS_CHECK(options.image_size >= 16 && options.image_size <= 256,
           "--size must be in [16, 256] px, got ", options.image_size);
  FS_CHECK(options.jobs >= 1, "--jobs must be >= 1, got ", options.jobs);
  FS_CHECK(options.first_init >= 0, "--first-init must be >= 0, got ", options.first_init);
  FS_CHECK(options.action_noise >= 0.0 && options.action_noise <= 1.0,
           "--action-noise must be in [0, 1] (action units), got ", options.action_noise);
  FS_CHECK(options.noise_hold_steps >= 1, "--noise-hold must be >= 1, got ",
           options.noise_hold_steps);
  FS_CHECK(options.noise_burst_gap >= 0, "--noise-burst-gap must be >= 0, got ",
           options.noise_burst_gap);
  ActionNoise noise;  // RecordDemo seeds it per task and init state
  noise.sigma = options.action_noise;
  noise.hold_steps = options.noise_hold_steps;
  noise.burst_gap = options.noise_burst_gap;
  DemoGenReport report;
  std::mutex mu;
  std::atomic<int> budget{options.stop_after_attempts};
  std::atomic<size_t> next{0};
  Progress progress("demos", static_cast<std::int64_t>(tasks.size()) * options.per_task);
  std::vector<std::string> errors;
  // Longest tasks first (by step limit), so with many jobs the LIBERO-10 tasks do not start
  // last and leave the other threads idle at the end. Each task's file is the same either way.
  std::vector<const TaskSpec*> order(tasks.begin(), tasks.end());
  std::stable_sort(order.begin(), order.end(), [](const TaskSpec* a, const TaskSpec* b) {
    return a->max_steps > b->max_steps;
  });
  auto worker = [&] {
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= order.size()) return;
      const TaskSpec& task = *order[k];
      try {
        const std::string final_path = DemoFilePath(task, options.out_dir);
        if (fs::exists(final_path)) {
          std::lock_guard<std::mutex> lock(mu);
          ++report.tasks_done;
          progress.Advance(options.per_task, task.id + " (exists)");
          continue;
        }
        const fs::path parts = PartsDir(task, options);
        fs::create_directories(parts);
        // Resume: count the attempts already decided.
        int attempt = 0, successes = 0;
        for (;; ++attempt) {
          const fs::path ok = parts / ("attempt_" + std::to_string(attempt) + ".hdf5");
          const fs::path bad = parts / ("attempt_" + std::to_string(attempt) + ".fail");
          if (fs::exists(ok)) {
            ++successes;
          } else if (!fs::exists(bad)) {
            break;
          }
        }
        progress.Advance(std::min(successes, options.per_task));
        bool interrupted = false;
        const int max_attempts = options.per_task * options.max_attempts_factor;
        while (successes < options.per_task && attempt < max_attempts) {
          if (successes == 0 && options.give_up_after > 0 && attempt >= options.give_up_after) {
            break;
          }
          if (options.stop_after_attempts >= 0 && budget.fetch_sub(1) <= 0) {
            interrupted = true;
            break;
          }
          DemoEpisode demo;
          const bool ok =
              RecordDemo(task, options.first_init + attempt, options.image_size, &demo, noise);
          const fs::path base = parts / ("attempt_" + std::to_string(attempt));
          if (ok) {
            WriteDemoFile(base.string() + ".hdf5", InfoFor(task, options), {demo});
            ++successes;
            progress.Advance(1, task.id);
          } else {
            Touch(base.string() + ".fail");
          }
          ++attempt;
          std::lock_guard<std::mutex> lock(mu);
          ++report.attempts;
          report.demos_written += ok ? 1 : 0;
        }
        const bool short_of_target = successes < options.per_task;
        if (interrupted || (short_of_target && !(options.keep_partial && successes > 0))) {
          std::lock_guard<std::mutex> lock(mu);
          report.incomplete.push_back(task.id);
          continue;
        }
        if (short_of_target) {
          std::lock_guard<std::mutex> lock(mu);
          report.partial.push_back(task.id + " (" + std::to_string(successes) + "/" +
                                   std::to_string(options.per_task) + ")");
        }
        // Merge the first per_task successes in attempt order.
        {
          DemoFileWriter writer(final_path, InfoFor(task, options));
          int merged = 0;
          for (int i = 0; i < attempt && merged < options.per_task; ++i) {
            const fs::path p = parts / ("attempt_" + std::to_string(i) + ".hdf5");
            if (!fs::exists(p)) continue;
            DemoReader part(p.string());
            writer.Append(part.Read(part.demos().at(0)));
            ++merged;
          }
          writer.Finish();
        }
        RemoveTree(parts.string());
        std::lock_guard<std::mutex> lock(mu);
        ++report.tasks_done;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mu);
        errors.push_back(task.id + ": " + e.what());
        report.incomplete.push_back(task.id);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(options.jobs, static_cast<int>(tasks.size())); ++j) {
    threads.emplace_back(worker);
  }
  for (auto& t : threads) t.join();
  progress.Finish();
  for (const auto& e : errors) std::fprintf(stderr, "demos: %s\n", e.c_str());
  return report;
}

}  // namespace foresight::sim
