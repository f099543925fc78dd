#include "sim/demo_rollout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/image_io.h"
#include "sim/env.h"

namespace foresight::sim {
namespace {

constexpr double kCubeHalf = 0.02;

// Phases of the script: (number of steps, target offset from the cube top-centre, gripper).
struct Phase {
  int steps;
  double dx, dy, dz;  // target grip-site position relative to the cube centre, m
  double gripper;     // -1 open, +1 close
};
constexpr Phase kPhases[] = {
    {10, 0, 0, 0.25, -1},    // settle (the no-op phase LIBERO evaluators use)
    {25, 0, 0, 0.06, -1},    // above the cube
    {20, 0, 0, 0.0, -1},     // descend around it
    {12, 0, 0, 0.0, 1},      // close (full swing takes ~8 steps)
    {25, 0, 0, 0.2, 1},      // lift
    {25, 0, 0.2, 0.2, 1},    // sweep toward +y
    {25, 0, 0.0, 0.02, 1},   // back and down
    {10, 0, 0.0, 0.02, -1},  // release
    {18, 0, 0.0, 0.2, -1},   // retract
};

ImageU8 VStack(const std::vector<ImageU8>& rows) {
  ImageU8 out;
  for (const auto& r : rows) {
    out.width = std::max(out.width, r.width);
    out.height += r.height;
  }
  out.pixels.assign(static_cast<size_t>(out.width) * out.height * 3, 0);
  int y0 = 0;
  for (const auto& r : rows) {
    for (int y = 0; y < r.height; ++y) {
      std::memcpy(out.Row(y0 + y), r.Row(y), static_cast<size_t>(r.width) * 3);
    }
    y0 += r.height;
  }
  return out;
}

bool HaveFfmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

}  // namespace

XmlFragment DemoCubeFragment(double x, double y, double z) {
  XmlFragment f;
  f.worldbody = StrCat("    <body name=\"demo_cube\" pos=\"", x, " ", y, " ", z, "\">\n",
                       "      <freejoint name=\"demo_cube/joint\"/>\n",
                       "      <geom name=\"demo_cube/geom\" type=\"box\" size=\"", kCubeHalf, " ",
                       kCubeHalf, " ", kCubeHalf, "\" pos=\"0 0 ", kCubeHalf,
                       "\" density=\"400\" friction=\"0.95 0.3 0.1\" rgba=\"0.85 0.15 0.1 1\"/>\n",
                       "    </body>\n");
  return f;
}

Action DemoScriptAction(int t, const Observation& obs, const std::array<double, 3>& cube) {
  int k = t;
  const Phase* phase = &kPhases[0];
  for (const Phase& p : kPhases) {
    phase = &p;
    if (k < p.steps) break;
    k -= p.steps;
  }
  const double target[3] = {cube[0] + phase->dx, cube[1] + phase->dy,
                            cube[2] + kCubeHalf + phase->dz};
  Action a{};
  // Proportional command: a unit action asks for 5 cm, so gain 1/0.05 per metre, times 0.6
  // to stay below saturation near the goal.
  for (int i = 0; i < 3; ++i)
    a[i] = std::clamp((target[i] - obs.proprio[i]) / 0.05 * 0.6, -1.0, 1.0);
  a[6] = phase->gripper;
  if (t < kPhases[0].steps) a = NoOpAction();
  return a;
}

DemoRolloutResult RunDemoRollout(const DemoRolloutOptions& options) {
  FS_CHECK(options.image_size >= 16 && options.image_size <= 1024,
           "rollout: --size must be in [16, 1024], got ", options.image_size);
  FS_CHECK(options.steps >= 1 && options.steps <= 10000,
           "rollout: --steps must be in [1, 10000], got ", options.steps);
  std::filesystem::create_directories(options.out_dir);

  const ArenaInfo info = GetArenaInfo(options.arena);
  // The cube sits 0.45 m in front of the robot base, on the support surface.
  const std::array<double, 3> cube = {info.robot_base_pos[0] + 0.5, 0.0, info.support_top_z};
  SceneXmlOptions so;
  so.arena = options.arena;
  so.offscreen_width = so.offscreen_height = options.image_size;
  so.integrator = options.integrator;
  const std::string xml = ComposeSceneXml(so, {DemoCubeFragment(cube[0], cube[1], cube[2])});
  if (options.save_xml) {
    const std::string path = options.out_dir + "/scene.xml";
    std::ofstream out(path);
    out << xml;
    FS_CHECK(out.good(), path, ": cannot write the scene XML");
  }
  auto model = Model::FromXmlString(xml, "demo scene (" + ArenaName(options.arena) + ")");
  EnvOptions eo;
  eo.image_width = eo.image_height = options.image_size;
  Env env(model, eo);
  const int cube_body = model->RequireId(mjOBJ_BODY, "demo_cube");

  DemoRolloutResult result;
  std::FILE* video = nullptr;
  if (options.write_video) {
    if (HaveFfmpeg()) {
      result.video_path = options.out_dir + "/rollout.mp4";
      const std::string cmd = StrCat("ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s ",
                                     2 * options.image_size, "x", options.image_size,
                                     " -r 20 -i - -an -pix_fmt yuv420p -vcodec libx264 -crf 20 '",
                                     result.video_path, "'");
      video = popen(cmd.c_str(), "w");
      if (video == nullptr) {
        std::fprintf(stderr, "foresight: warning: cannot start ffmpeg; skipping the video\n");
        result.video_path.clear();
      }
    } else {
      std::fprintf(stderr, "foresight: warning: ffmpeg not found; skipping the video\n");
    }
  }

  std::vector<ImageU8> sheet_rows;
  const int every = std::max(1, options.steps / std::max(1, options.sheet_frames));
  const double cube_z0 = env.data()->xpos[3 * cube_body + 2];
  for (int t = 0; t < options.steps; ++t) {
    Observation obs = env.Observe(/*render_images=*/true);
    const ImageU8 frame = HStack({&obs.agentview, &obs.wrist});
    if (video != nullptr) std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), video);
    if (t % every == 0 && static_cast<int>(sheet_rows.size()) < options.sheet_frames) {
      sheet_rows.push_back(frame);
    }
    const StepResult r = env.Step(DemoScriptAction(t, obs, cube));
    result.steps_run = t + 1;
    result.cube_lift_m =
        std::max(result.cube_lift_m, env.data()->xpos[3 * cube_body + 2] - cube_z0);
    if (!r.ok) {
      result.ok = false;
      result.failure_reason = r.failure_reason;
      break;
    }
  }
  if (video != nullptr && pclose(video) != 0) {
    std::fprintf(stderr, "foresight: warning: ffmpeg failed; the video may be incomplete\n");
  }
  result.contact_sheet_path = options.out_dir + "/contact_sheet.png";
  WritePng(result.contact_sheet_path, VStack(sheet_rows));
  return result;
}

}  // namespace foresight::sim
