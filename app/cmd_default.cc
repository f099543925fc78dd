// The main job `foresight` runs with no subcommand. For now: the scripted demo rollout on the
// tabletop arena into out/default/ (to be replaced by the evaluation sweep).
#include <cstdio>

#include "app/command.h"
#include "core/paths.h"
#include "sim/demo_rollout.h"

namespace foresight::app {
namespace {

int RunDefault() {
  sim::DemoRolloutOptions opts;
  opts.out_dir = RepoPath("out/default");
  const sim::DemoRolloutResult r = sim::RunDemoRollout(opts);
  std::printf("default job: scripted rollout, %d steps, cube lifted %.3f m%s%s\n", r.steps_run,
              r.cube_lift_m, r.ok ? "" : ", physics failed: ", r.failure_reason.c_str());
  std::printf("wrote %s\n", r.contact_sheet_path.c_str());
  if (!r.video_path.empty()) std::printf("wrote %s\n", r.video_path.c_str());
  return r.ok ? 0 : 1;
}

const bool kRegistered = RegisterDefaultJob(&RunDefault);

}  // namespace
}  // namespace foresight::app
