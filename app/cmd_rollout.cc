// `foresight rollout`: the scripted demo motion in one arena, written as a PNG contact sheet of
// both cameras and an MP4 (see sim/demo_rollout.h).
#include <cstdio>

#include "app/command.h"
#include "sim/demo_rollout.h"

namespace foresight::app {
namespace {

void AddRolloutCommand(CLI::App& root) {
  auto opts = std::make_shared<sim::DemoRolloutOptions>();
  auto arena = std::make_shared<std::string>("tabletop");
  CLI::App* cmd = root.add_subcommand(
      "rollout", "Scripted demo motion (reach, grasp, lift, sweep) -> contact sheet + MP4");
  cmd->add_option("--arena", *arena, "tabletop | kitchen | floor | living_room | study")
      ->capture_default_str();
  cmd->add_option("--size", opts->image_size, "image size, px (square)")->capture_default_str();
  cmd->add_option("--steps", opts->steps, "control steps at 20 Hz")->capture_default_str();
  cmd->add_option("--out", opts->out_dir, "output directory")->capture_default_str();
  cmd->add_option("--integrator", opts->integrator, "implicit | Euler")->capture_default_str();
  cmd->add_flag("--save-xml", opts->save_xml, "also write the composed MJCF to <out>/scene.xml");
  cmd->add_flag("!--no-video", opts->write_video, "skip the MP4");
  cmd->callback([opts, arena] {
    opts->arena = sim::ParseArena(*arena);
    const sim::DemoRolloutResult r = sim::RunDemoRollout(*opts);
    std::printf("rollout: %d steps, cube lifted %.3f m%s%s\n", r.steps_run, r.cube_lift_m,
                r.ok ? "" : ", physics failed: ", r.failure_reason.c_str());
    std::printf("wrote %s\n", r.contact_sheet_path.c_str());
    if (!r.video_path.empty()) std::printf("wrote %s\n", r.video_path.c_str());
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddRolloutCommand);

}  // namespace foresight::app
