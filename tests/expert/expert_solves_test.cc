// The expert solves eval init state 0 of every registered task (slow: 40 episodes).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sim/expert/expert_runner.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

class ExpertSolves : public ::testing::TestWithParam<int> {};

// Tasks the expert does not solve yet at init 0 (results/expert.md has the analysis), run as
// strict expected failures: they are skipped while they fail, and the test fails as soon as one
// passes, so this list only shrinks. TODO(foresight): empty it. #3
const std::map<std::string, std::string>& KnownFailing() {
  // Empty: the expert solves init state 0 of every task. A task whose expert breaks goes
  // here with the reason, so the test still reports when it is fixed.
  static const std::map<std::string, std::string> known = {};
  return known;
}

TEST_P(ExpertSolves, InitStateZero) {
  const TaskSpec& task = AllTasks().at(GetParam());
  const auto states = LoadEvalInitStates(task);
  auto scene = SceneFor(task, states.at(0));
  Episode episode(scene, states[0]);
  const ExpertEpisodeResult r = RunExpertEpisode(episode);
  const auto known = KnownFailing().find(task.id);
  if (known != KnownFailing().end()) {
    if (r.success) {
      ADD_FAILURE() << task.id << " now succeeds: remove it from KnownFailing()";
    } else {
      GTEST_SKIP() << "known failure: " << known->second;
    }
    return;
  }
  EXPECT_TRUE(r.success) << task.id << ": " << r.status << " in phase '" << r.last_phase
                         << "' after " << r.policy_steps << " steps";
}

INSTANTIATE_TEST_SUITE_P(AllTasks, ExpertSolves, ::testing::Range(0, 40),
                         [](const ::testing::TestParamInfo<int>& p) {
                           std::string id = AllTasks().at(p.param).id;
                           for (char& c : id) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return id;
                         });

}  // namespace
}  // namespace foresight::sim
