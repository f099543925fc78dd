// Every registered task (the mujoco_mpc "StepAllTasks" pattern): its stored init states load
// against its model, its scene builds, and its goal is false at the start of init state 0 and
// after the 10 settle steps. A new task file is covered without new test code.
#include <gtest/gtest.h>

#include <cctype>
#include <exception>
#include <string>

#include "core/error.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_check.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

class AllTasksTest : public ::testing::TestWithParam<int> {};

TEST_P(AllTasksTest, GoalIsFalseAtStartAndAfterSettling) {
  const TaskSpec& task = AllTasks().at(GetParam());
  SCOPED_TRACE(task.id);
  const std::vector<InitState> states = LoadEvalInitStates(task);
  EXPECT_EQ(static_cast<int>(states.size()), kNumEvalInitStates);
  const TaskStartCheck c = CheckTaskStart(task, states[0]);
  EXPECT_TRUE(c.ok) << c.problem;
  EXPECT_FALSE(c.goal_at_start);
  EXPECT_FALSE(c.goal_after_wait);
  EXPECT_EQ(c.atoms_after_wait.size(), task.goal.size());
}

TEST(AllTasksRegistryTest, FortyTasksInSuiteOrder) {
  ASSERT_EQ(AllTasks().size(), 40u);
  EXPECT_EQ(SuiteTasks("libero_goal").size(), 10u);
  EXPECT_EQ(FindTask("libero_goal/7").instruction, "turn on the stove");
  EXPECT_EQ(&FindTask("libero_goal/07_turn_on_stove"), &FindTask("libero_goal/7"));
  EXPECT_EQ(FindTask("put both moka pots on the stove").id, "libero_10/08_both_moka_pots_on_stove");
  EXPECT_THROW(FindTask("libero_goal/10"), Error);
}

// Evaluated before main() (test registration): a broken registry must not abort test
// discovery; FortyTasksInSuiteOrder reports the load error instead.
int RegisteredTaskCount() {
  try {
    return static_cast<int>(AllTasks().size());
  } catch (const std::exception&) {
    return 0;
  }
}

std::string TaskName(const ::testing::TestParamInfo<int>& info) {
  std::string id = AllTasks().at(info.param).id;
  for (char& c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return id;
}

INSTANTIATE_TEST_SUITE_P(Registry, AllTasksTest, ::testing::Range(0, RegisteredTaskCount()),
                         TaskName);

}  // namespace
}  // namespace foresight::sim
