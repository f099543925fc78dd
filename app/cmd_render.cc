// `foresight render`: videos of rollouts and a contact sheet of every task.
//
//   foresight render --suite S --task N [--init I] [--actions FILE.npy|FILE.csv]
//                    [--out FILE.mp4] [--size PX]
//       MP4 (ffmpeg via a pipe) of the expert's rollout, or of the given N x 7 actions, from
//       stored eval init state I: agentview and eye-in-hand side by side, with the instruction
//       and the step counter drawn in a built-in 5x7 bitmap font.
//   foresight render --contact-sheet [--out results/suites/contact_sheet.png] [--size PX]
//       a PNG grid of every task's first frame (agentview after the settle steps, init 0).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"
#include "core/image_io.h"
#include "sim/demos/bitmap_font.h"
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

// Frame: a label band on top, then agentview | eye-in-hand.
ImageU8 Compose(const Observation& obs, const std::string& line1, const std::string& line2) {
  const ImageU8 pair = HStack({&obs.agentview, &obs.wrist});
  const int scale = pair.width >= 400 ? 2 : 1;
  const int band = (sim::kGlyphH + 3) * 2 * scale + 4;
  ImageU8 f;
  f.width = pair.width;
  f.height = pair.height + band;
  f.channels = 3;
  f.pixels.assign(static_cast<size_t>(f.width) * f.height * 3, 20);
  for (int y = 0; y < pair.height; ++y) {
    std::memcpy(f.Row(y + band), pair.Row(y), static_cast<size_t>(pair.width) * 3);
  }
  // Long instructions are cut to fit the width.
  auto fit = [&](std::string s) {
    const int max_chars = (f.width - 4) / ((sim::kGlyphW + 1) * scale);
    if (static_cast<int>(s.size()) > max_chars) s = s.substr(0, std::max(0, max_chars - 2)) + "..";
    return s;
  };
  sim::DrawText(f, 2, 2, fit(line1), {255, 255, 255}, scale);
  sim::DrawText(f, 2, 2 + (sim::kGlyphH + 3) * scale, fit(line2), {255, 210, 80}, scale);
  return f;
}

void RenderVideo(const std::string& key, int init, const std::string& actions_path,
                 const std::string& out, int size) {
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
  const auto parent = std::filesystem::path(out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  FILE* pipe = nullptr;
  int w = 0, h = 0, frames = 0;
  auto emit = [&](const ImageU8& f) {
    if (!pipe) {
      w = f.width;
      h = f.height;
      char cmd[1024];
      std::snprintf(cmd, sizeof(cmd),
                    "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s %dx%d -r 20 -i - "
                    "-vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -crf 23 "
                    "'%s'",
                    w, h, out.c_str());
      pipe = popen(cmd, "w");
      FS_CHECK(pipe, "cannot start ffmpeg (is it installed?)");
    }
    FS_CHECK(std::fwrite(f.pixels.data(), 1, f.pixels.size(), pipe) == f.pixels.size(),
             "ffmpeg pipe closed early");
    ++frames;
  };
  size_t k = 0;
  std::string source = given.empty() ? "expert" : actions_path;
  while (!episode.done()) {
    const Observation obs = episode.Observe(true);
    char line2[160];
    std::snprintf(line2, sizeof(line2), "%s  init %d  step %d/%d  %s", t.id.c_str(), init,
                  episode.policy_steps(), t.max_steps,
                  given.empty() ? expert.phase().c_str() : "actions file");
    emit(Compose(obs, t.instruction, line2));
    Action a;
    if (given.empty()) {
      a = expert.Act(episode.env().data());
    } else {
      if (k >= given.size()) break;
      a = given[k++];
    }
    episode.Step(a);
  }
  const Observation obs = episode.Observe(true);
  char line2[160];
  std::snprintf(line2, sizeof(line2), "%s  init %d  step %d/%d  %s", t.id.c_str(), init,
                episode.policy_steps(), t.max_steps, sim::EpisodeStatusName(episode.status()));
  const ImageU8 last = Compose(obs, t.instruction, line2);
  for (int i = 0; i < 20; ++i) emit(last);  // hold the final frame for 1 s
  FS_CHECK(pclose(pipe) == 0, "ffmpeg failed writing ", out);
  std::printf("%s: %d frames (%dx%d), %s after %d policy steps (%s)\n", out.c_str(), frames, w, h,
              sim::EpisodeStatusName(episode.status()), episode.policy_steps(), source.c_str());
}

void RenderContactSheet(const std::string& out, int size) {
  const auto& tasks = sim::AllTasks();
  const int cols = 10;
  const int label_h = sim::kGlyphH + 4;
  const int rows = static_cast<int>((tasks.size() + cols - 1) / cols);
  ImageU8 sheet;
  sheet.width = cols * size;
  sheet.height = rows * (size + label_h);
  sheet.channels = 3;
  sheet.pixels.assign(static_cast<size_t>(sheet.width) * sheet.height * 3, 0);
  for (size_t i = 0; i < tasks.size(); ++i) {
    const TaskSpec& t = tasks[i];
    const auto states = EvalStatesOrGenerate(t, 0);
    auto scene = sim::SceneFor(t, states[0]);
    sim::EpisodeOptions eo;
    eo.env.image_width = eo.env.image_height = size;
    sim::Episode episode(scene, states[0], eo);
    episode.Reset();
    const Observation obs = episode.Observe(true);
    const int x0 = static_cast<int>(i % cols) * size;
    const int y0 = static_cast<int>(i / cols) * (size + label_h);
    for (int y = 0; y < size; ++y) {
      std::memcpy(sheet.Row(y0 + label_h + y) + static_cast<size_t>(x0) * 3, obs.agentview.Row(y),
                  static_cast<size_t>(size) * 3);
    }
    std::string suite = t.suite.substr(t.suite.find('_') + 1);
    char label[64];
    std::snprintf(label, sizeof(label), "%s %d", suite.c_str(), t.index);
    sim::DrawText(sheet, x0 + 2, y0 + 2, label, {255, 255, 255});
    std::fprintf(stderr, "\rcontact sheet %zu/%zu", i + 1, tasks.size());
  }
  std::fprintf(stderr, "\n");
  const auto parent = std::filesystem::path(out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  WritePng(out, sheet);
  std::printf("%s: %d tasks, %dx%d\n", out.c_str(), static_cast<int>(tasks.size()), sheet.width,
              sheet.height);
}

void AddRenderCommand(CLI::App& root) {
  auto suite = std::make_shared<std::string>();
  auto task = std::make_shared<std::string>();
  auto init = std::make_shared<int>(0);
  auto actions = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto size = std::make_shared<int>(0);
  auto sheet = std::make_shared<bool>(false);
  CLI::App* cmd = root.add_subcommand(
      "render", "MP4 of a rollout (expert or action file), or the contact sheet of all tasks");
  cmd->add_option("--suite", *suite, "suite of --task");
  cmd->add_option("--task", *task, "task index within --suite (or <suite>/<index>)");
  cmd->add_option("--init", *init, "stored eval init state")->capture_default_str();
  cmd->add_option("--actions", *actions, "N x 7 actions (.npy or .csv) instead of the expert");
  cmd->add_option("--out", *out,
                  "output file (default render.mp4 / "
                  "results/suites/contact_sheet.png)");
  cmd->add_option("--size", *size, "camera image size, px (video 224, contact sheet 160)");
  cmd->add_flag("--contact-sheet", *sheet, "render the contact sheet of all tasks");
  cmd->callback([=] {
    if (*sheet) {
      RenderContactSheet(out->empty() ? "results/suites/contact_sheet.png" : *out,
                         *size > 0 ? *size : 160);
      return;
    }
    FS_CHECK(!task->empty(), "render: --task is required (or --contact-sheet)");
    const std::string key =
        (!suite->empty() && task->find('/') == std::string::npos) ? *suite + "/" + *task : *task;
    RenderVideo(key, *init, *actions, out->empty() ? "render.mp4" : *out, *size > 0 ? *size : 224);
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddRenderCommand);

}  // namespace foresight::app
