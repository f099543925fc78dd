// `foresight render`: videos and filmstrips of rollouts, and a contact sheet of every task.
//
//   foresight render --suite S --task N [--init I] [--actions FILE.npy|FILE.csv]
//                    [--out FILE.mp4|FILE.png] [--size PX] [--every K]
//       the expert's rollout, or the given N x 7 actions, from stored eval init state I:
//       agentview and eye-in-hand side by side, with the instruction and the step counter drawn
//       in a built-in 5x7 bitmap font; .mp4 through ffmpeg, .png a filmstrip of every K-th step.
//   foresight render --sweep CONFIG --task N [--init I] [--method M] [--delta D] [--theta T]
//                    [--set key=value] [--out FILE.mp4|FILE.png] [--every K]
//       one episode of a sweep exactly as `foresight eval --batch 1` runs it (the same record;
//       a batched sweep rounds the policy's floats otherwise, so its episode can differ), with
//       the goal atoms' values at every step: to watch where a failure stops.
//   foresight render --contact-sheet [--out results/suites/contact_sheet.png] [--size PX]
//       a PNG grid of every task's first frame (agentview after the settle steps, init 0).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.h"
#include "bench/runner/episode_runner.h"
#include "bench/sweep/sweep_config.h"
#include "core/error.h"
#include "core/image_io.h"
#include "sim/demos/bitmap_font.h"
#include "sim/demos/frame_sink.h"
#include "sim/expert/expert.h"
#include "sim/tasks/episode.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::app {
namespace {

using sim::TaskSpec;

// Reads an N x 7 action array: .csv (7 comma/space separated numbers per line, '#' comments)
// or .npy (little-endian float64 / float32, C order, shape (N, 7)).
std::vector<Action> ReadActions(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  FS_CHECK(in.good(), path, ": cannot open action file");
  std::vector<Action> out;
  if (path.size() >= 4 && path.substr(path.size() - 4) == ".npy") {
    char magic[6];
    in.read(magic, 6);
    FS_CHECK(in.good() && std::memcmp(magic, "\x93NUMPY", 6) == 0, path, ": not a .npy file");
    unsigned char ver[2];
    in.read(reinterpret_cast<char*>(ver), 2);
    std::uint32_t hlen = 0;
    if (ver[0] == 1) {
      std::uint16_t h16 = 0;
      in.read(reinterpret_cast<char*>(&h16), 2);
      hlen = h16;
    } else {
      in.read(reinterpret_cast<char*>(&hlen), 4);
    }
    std::string header(hlen, '\0');
    in.read(header.data(), hlen);
    FS_CHECK(in.good(), path, ": truncated .npy header");
    const bool f8 = header.find("'<f8'") != std::string::npos;
    const bool f4 = header.find("'<f4'") != std::string::npos;
    FS_CHECK(f8 || f4, path, ": dtype must be <f8 or <f4 (header ", header, ")");
    FS_CHECK(header.find("'fortran_order': False") != std::string::npos, path,
             ": fortran_order arrays are not supported");
    const size_t lp = header.find("'shape': (");
    FS_CHECK(lp != std::string::npos, path, ": no shape in .npy header");
    long n = 0, k = 0;
    FS_CHECK(std::sscanf(header.c_str() + lp + 10, "%ld, %ld", &n, &k) == 2 && k == 7, path,
             ": shape must be (N, 7), header ", header);
    for (long i = 0; i < n; ++i) {
      Action a{};
      for (int j = 0; j < 7; ++j) {
        if (f8) {
          double v;
          in.read(reinterpret_cast<char*>(&v), 8);
          a[j] = v;
        } else {
          float v;
          in.read(reinterpret_cast<char*>(&v), 4);
          a[j] = v;
        }
      }
      FS_CHECK(in.good(), path, ": truncated data at row ", i);
      out.push_back(a);
    }
    return out;
  }
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& c : line) {
      if (c == ',') c = ' ';
    }
    std::istringstream ss(line);
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    if (v.empty()) continue;
    FS_CHECK(v.size() == 7 && ss.eof(), path, ":", lineno, ": expected 7 numbers, got '", line,
             "'");
    Action a{};
    for (int j = 0; j < 7; ++j) a[j] = v[j];
    out.push_back(a);
  }
  FS_CHECK(!out.empty(), path, ": no actions");
  return out;
}

std::vector<sim::InitState> EvalStatesOrGenerate(const TaskSpec& t, int upto) {
  if (std::filesystem::exists(sim::InitStatePath(t))) return sim::LoadEvalInitStates(t);
  std::vector<sim::InitState> s;
  for (int i = 0; i <= upto; ++i) s.push_back(sim::GenerateInitState(t, sim::SeedStream::kEval, i));
  return s;
}

void RenderVideo(const std::string& key, int init, const std::string& actions_path,
                 const std::string& out, int size, int every) {
  const TaskSpec& t = sim::FindTask(key);
  const auto states = EvalStatesOrGenerate(t, init);
  FS_CHECK(init >= 0 && init < static_cast<int>(states.size()), "--init ", init, " out of range (",
           states.size(), " stored)");
  std::vector<Action> given;
  if (!actions_path.empty()) given = ReadActions(actions_path);
  auto scene = sim::SceneFor(t, states[init]);
  sim::EpisodeOptions eo;
  eo.env.image_width = eo.env.image_height = size;
  sim::Episode episode(scene, states[init], eo);
  episode.Reset();
  sim::ScriptedExpert expert(scene);
  expert.Reset(episode.env().data());
  sim::FrameSink sink(out, every);
  size_t k = 0;
  std::string source = given.empty() ? "expert" : actions_path;
  while (!episode.done()) {
    const Observation obs = episode.Observe(true);
    sink.Add(sim::ComposeFrame(
        obs, t.instruction,
        StrCat(t.id, "  init ", init, "  step ", episode.policy_steps(), "/", t.max_steps, "  ",
               given.empty() ? expert.phase() : "actions file")));
    Action a;
    if (given.empty()) {
      a = expert.Act(episode.env().data());
    } else {
      if (k >= given.size()) break;
      a = given[k++];
    }
    episode.Step(a);
  }
  const ImageU8 last =
      sim::ComposeFrame(episode.Observe(true), t.instruction,
                        StrCat(t.id, "  init ", init, "  step ", episode.policy_steps(), "/",
                               t.max_steps, "  ", sim::EpisodeStatusName(episode.status())));
  for (int i = 0; i < (sink.video() ? 20 : 1); ++i) sink.Add(last);  // a video holds it 1 s
  const int frames = sink.Finish();
  std::printf("%s: %d frames, %s after %d policy steps (%s)\n", out.c_str(), frames,
              sim::EpisodeStatusName(episode.status()), episode.policy_steps(), source.c_str());
}

// "1 0 1": each goal atom's value now.
std::string AtomsText(const sim::Episode& episode) {
  std::string s;
  for (bool b : episode.goal_atoms()) s += s.empty() ? (b ? "1" : "0") : (b ? " 1" : " 0");
  return s.empty() ? "-" : s;
}

// One episode of a sweep as `foresight eval --batch 1` runs it (the sweep's policy, scheduler
// section, latency and seed), each policy step drawn as the policy sees it.
void RenderSweepEpisode(const std::string& sweep_path, const std::vector<std::string>& sets,
                        const std::string& key, int init, const std::string& method, int delta,
                        std::optional<double> theta, const std::string& out, int every) {
  const SweepConfig config = LoadSweepConfig(sweep_path, sets);
  const TaskSpec& t = sim::FindTask(key);
  const std::vector<SweepPoint> points = ExpandSweep(config);
  const SweepPoint* point = nullptr;
  std::string seen;
  for (const auto& p : points) {
    if (p.spec.task_id != t.id || p.spec.init_index != init || p.spec.method != method) continue;
    seen += StrCat(seen.empty() ? "" : ", ", p.spec.latency.latency_steps,
                   p.spec.theta ? StrCat(" (theta ", *p.spec.theta, ")") : "");
    const bool delta_ok = delta < 0 || p.spec.latency.latency_steps == delta;
    const bool theta_ok = !theta || (p.spec.theta && *p.spec.theta == *theta);
    if (point == nullptr && delta_ok && theta_ok) point = &p;
  }
  FS_CHECK(point != nullptr, sweep_path, ": no point of task ", t.id, ", init ", init, ", method ",
           method, delta >= 0 ? StrCat(", delta ", delta) : "",
           theta ? StrCat(", theta ", *theta) : "",
           seen.empty() ? std::string(" (none of that task, init and method)")
                        : StrCat(" (its deltas: ", seen, ")"));
  RunnerOptions ropt = RunnerOptionsFor(config);
  ropt.force_render = true;
  EpisodeRunner runner(config.policy, ropt);
  sim::Episode& episode = runner.StartFor(t, init);
  sim::FrameSink sink(out, every);
  const std::string what = StrCat(method, " D=", point->spec.latency.latency_steps,
                                  point->spec.theta ? StrCat(" th=", *point->spec.theta) : "");
  const EpisodeRecord rec = runner.Run(point->spec, [&](std::int64_t, double, bool) {
    sink.Add(sim::ComposeFrame(episode.Observe(true), t.instruction,
                               StrCat("init ", init, " ", what, " step ", episode.policy_steps(),
                                      "/", t.max_steps, " atoms ", AtomsText(episode))));
    return true;
  });
  const int frames = sink.Finish();
  std::string first;
  for (int s : rec.goal_atoms_first_step) first += StrCat(first.empty() ? "" : " ", s);
  std::printf(
      "%s: %d frames; %s, init %d, %s: %s after %d steps (%s), goal atoms first held at "
      "steps [%s]\n",
      out.c_str(), frames, t.id.c_str(), init, what.c_str(), rec.success ? "success" : "failure",
      rec.steps, rec.failure_reason.empty() ? "-" : rec.failure_reason.c_str(), first.c_str());
}

void RenderContactSheet(const std::string& out, int size) {
  const auto& tasks = sim::AllTasks();
  const int label_h = sim::kGlyphH + 4;
  // Each tile is its label strip above the task's first evaluation frame; FrameGrid lays them
  // out ten to a row, one row a suite.
  std::vector<ImageU8> tiles;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const TaskSpec& t = tasks[i];
    const auto states = EvalStatesOrGenerate(t, 0);
    auto scene = sim::SceneFor(t, states[0]);
    sim::EpisodeOptions eo;
    eo.env.image_width = eo.env.image_height = size;
    sim::Episode episode(scene, states[0], eo);
    episode.Reset();
    const Observation obs = episode.Observe(true);
    ImageU8 tile = PadTop(obs.agentview, label_h, 0);
    const std::string suite = t.suite.substr(t.suite.find('_') + 1);
    sim::DrawText(tile, 2, 2, StrCat(suite, " ", t.index), {255, 255, 255});
    tiles.push_back(std::move(tile));
    std::fprintf(stderr, "\rcontact sheet %zu/%zu", i + 1, tasks.size());
  }
  std::fprintf(stderr, "\n");
  const ImageU8 sheet = sim::FrameGrid(tiles, 10);
  const auto parent = std::filesystem::path(out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  WritePng(out, sheet);
  std::printf("%s: %d tasks, %dx%d\n", out.c_str(), static_cast<int>(tasks.size()), sheet.width,
              sheet.height);
}

void AddRenderCommand(CLI::App& root) {
  struct Args {
    std::string suite, task, actions, out, sweep, method = "sync";
    std::vector<std::string> sets;
    int init = 0, size = 0, every = 20, delta = -1;
    std::optional<double> theta;
    bool sheet = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand(
      "render",
      "MP4 or PNG filmstrip of a rollout (expert, action file, or a sweep's policy episode), or "
      "the contact sheet of all tasks");
  cmd->add_option("--suite", a->suite, "suite of --task");
  cmd->add_option("--task", a->task, "task index within --suite (or <suite>/<index>)");
  cmd->add_option("--init", a->init, "stored eval init state")->capture_default_str();
  cmd->add_option("--actions", a->actions, "N x 7 actions (.npy or .csv) instead of the expert");
  cmd->add_option("--sweep", a->sweep,
                  "a sweep config: render its episode of --task, --init, --method, --delta as "
                  "`foresight eval --batch 1` runs it (its policy, scheduler, latency and seed)");
  cmd->add_option("--method", a->method, "with --sweep: the scheduler")->capture_default_str();
  cmd->add_option("--delta", a->delta,
                  "with --sweep: latency in control steps (default: the "
                  "method's first in the sweep)");
  cmd->add_option("--theta", a->theta, "with --sweep: foresight_sched's threshold");
  cmd->add_option("--set", a->sets, "with --sweep: override a sweep config key: key=value");
  cmd->add_option("--out", a->out,
                  "output file, .mp4 (every frame) or .png (a filmstrip); default render.mp4 / "
                  "results/suites/contact_sheet.png");
  cmd->add_option("--every", a->every, "a .png filmstrip shows every N-th step and the last")
      ->capture_default_str();
  cmd->add_option("--size", a->size,
                  "camera image size, px (video 224, contact sheet 160; a --sweep episode "
                  "renders what its policy sees)");
  cmd->add_flag("--contact-sheet", a->sheet, "render the contact sheet of all tasks");
  cmd->callback([a] {
    if (a->sheet) {
      RenderContactSheet(a->out.empty() ? "results/suites/contact_sheet.png" : a->out,
                         a->size > 0 ? a->size : 160);
      return;
    }
    FS_CHECK(!a->task.empty(), "render: --task is required (or --contact-sheet)");
    const std::string key = (!a->suite.empty() && a->task.find('/') == std::string::npos)
                                ? a->suite + "/" + a->task
                                : a->task;
    const std::string out = a->out.empty() ? "render.mp4" : a->out;
    if (!a->sweep.empty()) {
      FS_CHECK(a->actions.empty(), "render: --actions and --sweep exclude each other");
      RenderSweepEpisode(a->sweep, a->sets, key, a->init, a->method, a->delta, a->theta, out,
                         a->every);
      return;
    }
    RenderVideo(key, a->init, a->actions, out, a->size > 0 ? a->size : 224, a->every);
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddRenderCommand);

}  // namespace foresight::app
