// Fixed initial states: what one episode starts from, how they are stored, and their seeds.
//
// A stored state holds the fixture poses and the full qpos of the task's model (robot joints,
// every object's free joint, fixture joints such as drawers and the stove knob). Velocities
// are zero, as in LIBERO's stored states.
//
// Difference from LIBERO, on purpose: LIBERO does not store fixture poses; it re-samples
// cabinets, stoves and racks inside their 2 cm regions at every env.reset() (which is why its
// evaluation seed changes results even with "fixed" init states, libero-spec.md 2.4). Our
// fixtures are baked into the model, so their sampled poses are part of the stored state and
// every user evaluates exactly the same 50 scenes.
#ifndef FORESIGHT_SIM_TASKS_INIT_STATE_H_
#define FORESIGHT_SIM_TASKS_INIT_STATE_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/tasks/task_spec.h"

namespace foresight::sim {

// A fixture's pose: origin (bottom centre) in world coordinates, m, and yaw about z, rad.
struct FixturePose {
  std::string name;
  std::array<double, 3> pos_m{};
  double yaw_rad = 0;
};

struct InitState {
  std::vector<FixturePose> fixtures;  // in TaskSpec::fixtures order
  std::vector<double> qpos;           // model nq values; qvel is zero
};

// The number of stored evaluation states per task (LIBERO: 50).
inline constexpr int kNumEvalInitStates = 50;

// Which stream a seed belongs to. Evaluation states (stored in the repository) and training
// demonstration states are drawn from different streams, so no training episode starts from an
// evaluation scene.
enum class SeedStream : std::uint64_t { kEval = 0xE7A1'0001, kTrain = 0x7EA1'0002 };

// Seed of state `i` of a task, retry `attempt` (a sample rejected after settling is redrawn).
std::uint64_t InitStateSeed(const TaskSpec& task, SeedStream stream, int i, int attempt);

// scenes/init_states/<suite>/<file stem>.json under the repository root.
std::string InitStatePath(const TaskSpec& task);

// The model size a set of states was made for.
struct InitStateShape {
  int nq = 0;
  int nv = 0;
};

// Writes `states` as compact JSON (qpos rounded to 1e-7: 0.1 um / 0.1 urad; the rounded values
// are the states, so regenerating gives identical files).
void WriteInitStates(const std::string& path, const TaskSpec& task, const InitStateShape& shape,
                     const std::vector<InitState>& states);

struct InitStateFile {
  std::string path;
  InitStateShape shape;
  std::vector<InitState> states;
};

// Reads a file written by WriteInitStates. Throws Error naming the file if it is missing,
// malformed, or written for another task or fixture list.
InitStateFile ReadInitStates(const std::string& path, const TaskSpec& task);

// Throws Error (naming the file and how to regenerate it) unless the file's nq/nv equal the
// model's.
void CheckInitStateShape(const InitStateFile& file, const TaskSpec& task,
                         const InitStateShape& model_shape);

// Rounds to the stored precision (1e-7).
double RoundForStorage(double v);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_TASKS_INIT_STATE_H_
