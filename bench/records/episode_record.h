// EpisodeRecord: everything a sweep keeps about one evaluated episode, stored as one JSON line.
#ifndef FORESIGHT_BENCH_RECORDS_EPISODE_RECORD_H_
#define FORESIGHT_BENCH_RECORDS_EPISODE_RECORD_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "policy/schedulers/scheduler.h"

namespace foresight {

struct EpisodeRecord {
  // identity of the sweep point (EpisodeKey)
  std::string suite;             // e.g. "libero_spatial"
  std::string task;              // task name within the suite
  int init_index = 0;            // initial-state index
  std::string method;            // scheduler registry name
  int latency_steps = 0;         // Delta
  int expert_latency_steps = 0;  // Delta_ae
  std::optional<double> theta;   // confidence threshold (foresight_sched only)
  std::uint64_t seed = 0;        // episode seed
  // outcome
  bool success = false;
  int steps = 0;               // control steps executed
  std::string failure_reason;  // empty on success (e.g. "timeout", "error: ...")
  double wall_time_s = 0.0;    // wall-clock time of the episode
  // The task's goal atoms in its file's order (sim::TaskSpec::goal): each one's value after the
  // last step, and the step (1-based, of `steps`) after which it first held, -1 if never. Empty
  // in records written before git cf60e44 (2026-12-25) and when the physics failed before the
  // first step.
  std::vector<bool> goal_atoms_final;
  std::vector<int> goal_atoms_first_step;
  // scheduler stats
  int vlm_calls = 0;
  int expert_calls = 0;
  int correction_calls = 0;
  int pause_steps = 0;  // hold actions sent while waiting for a chunk
  int chunk_switches = 0;
  double mean_confidence = 0.0;
  std::vector<double> step_confidence;       // per control step
  std::vector<std::int64_t> vlm_call_steps;  // steps at which a VLM request was issued
  double reaction_steps = 0.0;     // mean age of the camera observation behind each action
  double request_age_steps = 0.0;  // mean age of the request behind each action
  double control_hz = 0.0;         // control frequency of the environment
  double reaction_ms = 0.0;        // reaction_steps converted at control_hz
  // chunks landed per second of episode time (the paper's "control frequency": how often the
  // robot gets a new chunk) = chunk_switches * control_hz / steps
  double effective_control_hz = 0.0;
};

// Copies the scheduler stats into `rec` and derives the ms / Hz fields from control_hz (> 0).
void FillFromStats(const SchedulerStats& stats, double control_hz, EpisodeRecord& rec);

// "suite|task|init|method|Delta|Delta_ae|theta|seed": what identifies an episode in a sweep.
std::string EpisodeKey(const EpisodeRecord& rec);

nlohmann::json ToJson(const EpisodeRecord& rec);
// Throws foresight::Error naming `where` and the field when a field is missing or mistyped.
EpisodeRecord EpisodeRecordFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RECORDS_EPISODE_RECORD_H_
