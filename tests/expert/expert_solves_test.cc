// The expert solves eval init state 0 of every registered task (slow: 40 episodes).
#include <gtest/gtest.h>

#include "sim/expert/expert_runner.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

class ExpertSolves : public ::testing::TestWithParam<int> {};

TEST_P(ExpertSolves, InitStateZero) {
  const TaskSpec& task = AllTasks().at(GetParam());
  const auto states = LoadEvalInitStates(task);
  auto scene = SceneFor(task, states.at(0));
  Episode episode(scene, states[0]);
  const ExpertEpisodeResult r = RunExpertEpisode(episode);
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
