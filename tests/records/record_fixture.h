// One episode record of task "task_a" for the records tests.
#ifndef FORESIGHT_TESTS_RECORDS_RECORD_FIXTURE_H_
#define FORESIGHT_TESTS_RECORDS_RECORD_FIXTURE_H_

#include <optional>
#include <string>

#include "bench/records/episode_record.h"

namespace foresight {

inline EpisodeRecord Rec(const std::string& suite, const std::string& method, int delta,
                         bool success, int init = 0, std::optional<double> theta = std::nullopt) {
  EpisodeRecord r;
  r.suite = suite;
  r.task = "task_a";
  r.init_index = init;
  r.method = method;
  r.latency_steps = delta;
  r.expert_latency_steps = (delta + 2) / 3;
  r.theta = theta;
  r.seed = 7;
  r.success = success;
  r.steps = 100;
  return r;
}

}  // namespace foresight

#endif  // FORESIGHT_TESTS_RECORDS_RECORD_FIXTURE_H_
