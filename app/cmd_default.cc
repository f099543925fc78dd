// The main job `foresight` runs with no subcommand: the default evaluation sweep
// (bench/report/default_job.h).
#include "app/command.h"
#include "bench/report/default_job.h"

namespace foresight::app {
namespace {

const bool kRegistered = RegisterDefaultJob(&foresight::RunDefaultEvaluation);

}  // namespace
}  // namespace foresight::app
