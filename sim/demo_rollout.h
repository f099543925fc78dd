// A scripted demo rollout: the arm reaches down to a cube on the support surface, grasps it,
// lifts it, sweeps sideways, puts it back and lets go. Used by `foresight rollout` and the
// default job to show the simulator end to end (robot, OSC, gripper, both cameras).
#ifndef FORESIGHT_SIM_DEMO_ROLLOUT_H_
#define FORESIGHT_SIM_DEMO_ROLLOUT_H_

#include <string>
#include <vector>

#include "core/types.h"
#include "sim/scene_xml.h"

namespace foresight::sim {

struct DemoRolloutOptions {
  Arena arena = Arena::kTabletop;
  int image_size = 224;  // px, square, both cameras
  int steps = 170;       // control steps (20 Hz); the script holds its last phase
  std::string out_dir = "out/rollout";
  int sheet_frames = 8;     // frames in the contact sheet
  bool write_video = true;  // MP4 through an ffmpeg pipe (skipped with a warning if missing)
  std::string integrator = "implicit";  // SceneXmlOptions::integrator
  bool save_xml = false;                // also write the composed MJCF as scene.xml
};

struct DemoRolloutResult {
  int steps_run = 0;
  bool ok = true;  // false if physics failed (reason below)
  std::string failure_reason;
  double cube_lift_m = 0;          // highest cube bottom height above its start, m
  std::string contact_sheet_path;  // PNG: rows of [agentview | wrist]
  std::string video_path;          // "" when no video was written
};

// The XML fragment of the demo cube (4 cm, instance name "demo_cube") at world (x, y) standing
// on height z.
XmlFragment DemoCubeFragment(double x, double y, double z);

// The scripted action for control step `t` given the current observation, aiming at the cube
// whose bottom centre starts at `cube` (world, m).
Action DemoScriptAction(int t, const Observation& obs, const std::array<double, 3>& cube);

// Runs the rollout and writes the contact sheet (and video) into options.out_dir (created if
// missing). Throws Error on bad options or unwritable output.
DemoRolloutResult RunDemoRollout(const DemoRolloutOptions& options);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_DEMO_ROLLOUT_H_
