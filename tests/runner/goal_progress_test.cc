// GoalProgress: where failed episodes stop, atom by atom, named from the task registry.
#include "bench/report/goal_progress.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace foresight {
namespace {

EpisodeRecord Failed(const std::string& method, std::vector<bool> final_atoms,
                     std::vector<int> first_step) {
  EpisodeRecord r;
  r.suite = "libero_10";
  r.task = "libero_10/08_both_moka_pots_on_stove";
  r.method = method;
  r.failure_reason = "timeout";
  r.goal_atoms_final = std::move(final_atoms);
  r.goal_atoms_first_step = std::move(first_step);
  return r;
}

TEST(GoalProgress, CountsFailuresPerAtomAndNamesThemFromTheTask) {
  std::vector<EpisodeRecord> recs = {
      Failed("sync", {true, false, true}, {200, -1, 1}),
      Failed("sync", {false, false, true}, {90, -1, 1}),
      Failed("vlash", {false, false, false}, {-1, -1, 1}),
  };
  EpisodeRecord ok = Failed("sync", {true, true, true}, {10, 20, 1});
  ok.success = true;  // successes are not failures
  recs.push_back(ok);
  EpisodeRecord old = Failed("sync", {}, {});  // a record from before atoms were kept
  recs.push_back(old);

  const std::vector<TaskFailures> pooled = GoalProgress(recs, false);
  ASSERT_EQ(pooled.size(), 1u);
  EXPECT_EQ(pooled[0].failed, 3);
  ASSERT_EQ(pooled[0].atoms.size(), 3u);
  EXPECT_EQ(pooled[0].atoms[0].atom, "(On moka_pot_1 flat_stove_1/cook_region)");
  EXPECT_EQ(pooled[0].atoms[0].held_final, 1);
  EXPECT_EQ(pooled[0].atoms[0].held_ever, 2);
  EXPECT_EQ(pooled[0].atoms[0].MedianFirstStep(), 90);  // the lower of 90 and 200
  EXPECT_EQ(pooled[0].atoms[1].held_ever, 0);
  EXPECT_EQ(pooled[0].atoms[1].MedianFirstStep(), -1);
  EXPECT_EQ(pooled[0].atoms[2].held_final, 2);
  EXPECT_EQ(pooled[0].atoms[2].held_ever, 3);
  const std::string md = RenderGoalProgressMarkdown(pooled);
  EXPECT_NE(md.find("| libero_10/08_both_moka_pots_on_stove | 3 | "
                    "(On moka_pot_1 flat_stove_1/cook_region) 33 / 67 (step 90); "
                    "(On moka_pot_2 flat_stove_1/cook_region) 0 / 0; "),
            std::string::npos)
      << md;

  const std::vector<TaskFailures> split = GoalProgress(recs, true);
  ASSERT_EQ(split.size(), 2u);
  EXPECT_EQ(split[0].method, "sync");
  EXPECT_EQ(split[0].failed, 2);
  EXPECT_EQ(split[1].method, "vlash");
  const std::string csv = RenderGoalProgressCsv(split);
  EXPECT_NE(csv.find("libero_10,libero_10/08_both_moka_pots_on_stove,vlash,1,2,"
                     "\"(TurnOn flat_stove_1)\",0,1,0.0000,1.0000,1\n"),
            std::string::npos)
      << csv;
}

TEST(GoalProgress, UnknownTasksNumberTheirAtomsAndUnevenRecordsAreAnError) {
  EpisodeRecord a = Failed("sync", {false}, {3});
  a.task = "libero_10/no_such_task";
  const std::vector<TaskFailures> rows = GoalProgress({a}, false);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].atoms[0].atom, "atom 0");
  EpisodeRecord b = a;
  b.goal_atoms_final = {false, false};
  b.goal_atoms_first_step = {-1, -1};
  EXPECT_THROW(GoalProgress({a, b}, false), Error);
}

}  // namespace
}  // namespace foresight
