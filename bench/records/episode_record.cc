#include "bench/records/episode_record.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "core/error.h"

namespace foresight {
namespace {

// JSON has no NaN or infinity: write them as null, read null back as NaN.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
nlohmann::json NumVec(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(Num(x));
  return a;
}

}  // namespace

void FillFromStats(const SchedulerStats& s, double control_hz, EpisodeRecord& rec) {
  FS_CHECK(control_hz > 0, "FillFromStats: control_hz must be > 0, got ", control_hz);
  rec.vlm_calls = s.vlm_calls;
  rec.expert_calls = s.expert_calls;
  rec.correction_calls = s.correction_calls;
  rec.pause_steps = s.pause_steps;
  rec.chunk_switches = s.chunk_switches;
  rec.mean_confidence = s.MeanConfidence();
  rec.step_confidence = s.step_confidence;
  rec.vlm_call_steps.clear();
  for (const RequestRecord& r : s.requests) {
    if (r.kind == RequestKind::kFull) rec.vlm_call_steps.push_back(r.issue_step);
  }
  rec.steps = static_cast<int>(s.step_obs_age.size());
  rec.reaction_steps = s.MeanObsAgeSteps();
  rec.request_age_steps = s.MeanRequestAgeSteps();
  rec.control_hz = control_hz;
  rec.reaction_ms = rec.reaction_steps * 1000.0 / control_hz;
  rec.effective_control_hz =
      rec.steps > 0 ? rec.chunk_switches * control_hz / static_cast<double>(rec.steps) : 0.0;
}

std::string EpisodeKey(const EpisodeRecord& r) {
  char theta[32] = "-";
  if (r.theta) std::snprintf(theta, sizeof(theta), "%.17g", *r.theta);
  return StrCat(r.suite, "|", r.task, "|", r.init_index, "|", r.method, "|", r.latency_steps, "|",
                r.expert_latency_steps, "|", theta, "|", r.seed);
}

nlohmann::json ToJson(const EpisodeRecord& r) {
  nlohmann::json j;
  j["suite"] = r.suite;
  j["task"] = r.task;
  j["init_index"] = r.init_index;
  j["method"] = r.method;
  j["latency_steps"] = r.latency_steps;
  j["expert_latency_steps"] = r.expert_latency_steps;
  j["theta"] = r.theta ? nlohmann::json(*r.theta) : nlohmann::json(nullptr);
  j["seed"] = r.seed;
  j["success"] = r.success;
  j["steps"] = r.steps;
  j["failure_reason"] = r.failure_reason;
  j["wall_time_s"] = Num(r.wall_time_s);
  j["goal_atoms_final"] = r.goal_atoms_final;
  j["goal_atoms_first_step"] = r.goal_atoms_first_step;
  j["vlm_calls"] = r.vlm_calls;
  j["expert_calls"] = r.expert_calls;
  j["correction_calls"] = r.correction_calls;
  j["pause_steps"] = r.pause_steps;
  j["chunk_switches"] = r.chunk_switches;
  j["mean_confidence"] = Num(r.mean_confidence);
  j["step_confidence"] = NumVec(r.step_confidence);
  j["vlm_call_steps"] = r.vlm_call_steps;
  j["reaction_steps"] = Num(r.reaction_steps);
  j["request_age_steps"] = Num(r.request_age_steps);
  j["control_hz"] = Num(r.control_hz);
  j["reaction_ms"] = Num(r.reaction_ms);
  j["effective_control_hz"] = Num(r.effective_control_hz);
  return j;
}

namespace {
// A number, or NaN for null; throws Error naming the field otherwise.
double AsDouble(const nlohmann::json& v, const std::string& where, const char* key) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  FS_CHECK(v.is_number(), where, ": field '", key, "' must be a number, got ", v.dump());
  return v.get<double>();
}

template <typename T>
void Read(const nlohmann::json& j, const char* key, const std::string& where, T& out) {
  auto it = j.find(key);
  FS_CHECK(it != j.end(), where, ": field '", key, "' is missing");
  if constexpr (std::is_same_v<T, double>) {
    out = AsDouble(*it, where, key);
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    FS_CHECK(it->is_array(), where, ": field '", key, "' must be an array");
    out.clear();
    for (const auto& x : *it) out.push_back(AsDouble(x, where, key));
  } else {
    try {
      out = it->get<T>();
    } catch (const nlohmann::json::exception&) {
      throw Error(StrCat(where, ": field '", key, "' has the wrong type: ", it->dump()));
    }
  }
}
}  // namespace

EpisodeRecord EpisodeRecordFromJson(const nlohmann::json& j, const std::string& where) {
  FS_CHECK(j.is_object(), where, ": an episode record must be a JSON object");
  EpisodeRecord r;
  Read(j, "suite", where, r.suite);
  Read(j, "task", where, r.task);
  Read(j, "init_index", where, r.init_index);
  Read(j, "method", where, r.method);
  Read(j, "latency_steps", where, r.latency_steps);
  Read(j, "expert_latency_steps", where, r.expert_latency_steps);
  auto th = j.find("theta");
  FS_CHECK(th != j.end(), where, ": field 'theta' is missing");
  if (!th->is_null()) {
    FS_CHECK(th->is_number(), where, ": field 'theta' must be a number or null");
    r.theta = th->get<double>();
  }
  Read(j, "seed", where, r.seed);
  Read(j, "success", where, r.success);
  Read(j, "steps", where, r.steps);
  Read(j, "failure_reason", where, r.failure_reason);
  Read(j, "wall_time_s", where, r.wall_time_s);
  // Optional: records written before 2026-12-25 have no goal atoms.
  if (j.contains("goal_atoms_final")) Read(j, "goal_atoms_final", where, r.goal_atoms_final);
  if (j.contains("goal_atoms_first_step")) {
    Read(j, "goal_atoms_first_step", where, r.goal_atoms_first_step);
  }
  FS_CHECK(r.goal_atoms_final.size() == r.goal_atoms_first_step.size(), where,
           ": fields 'goal_atoms_final' and 'goal_atoms_first_step' differ in length (",
           r.goal_atoms_final.size(), " and ", r.goal_atoms_first_step.size(), ")");
  Read(j, "vlm_calls", where, r.vlm_calls);
  Read(j, "expert_calls", where, r.expert_calls);
  Read(j, "correction_calls", where, r.correction_calls);
  Read(j, "pause_steps", where, r.pause_steps);
  Read(j, "chunk_switches", where, r.chunk_switches);
  Read(j, "mean_confidence", where, r.mean_confidence);
  Read(j, "step_confidence", where, r.step_confidence);
  Read(j, "vlm_call_steps", where, r.vlm_call_steps);
  Read(j, "reaction_steps", where, r.reaction_steps);
  Read(j, "request_age_steps", where, r.request_age_steps);
  Read(j, "control_hz", where, r.control_hz);
  Read(j, "reaction_ms", where, r.reaction_ms);
  Read(j, "effective_control_hz", where, r.effective_control_hz);
  return r;
}

}  // namespace foresight
