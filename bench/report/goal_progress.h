// Where failed episodes stop: for each task, the share of its failed episodes in which each goal
// atom held at the end and after any step, and the median step at which it first held
// (EpisodeRecord::goal_atoms_final / goal_atoms_first_step). A two-object task whose first "On"
// is reached in most failures fails on the second placement, not on the first grasp, and the
// step tells a policy that runs out of time from one that stalls; success rates alone cannot.
#ifndef FORESIGHT_BENCH_REPORT_GOAL_PROGRESS_H_
#define FORESIGHT_BENCH_REPORT_GOAL_PROGRESS_H_

#include <string>
#include <vector>

#include "bench/records/episode_record.h"

namespace foresight {

struct AtomProgress {
  std::string atom;          // "(On akita_black_bowl_1 plate_1)", or "atom <i>" if unknown
  long long held_final = 0;  // failed episodes in which it held after the last step
  long long held_ever = 0;   // ... after any step
  std::vector<int> first_steps;  // the step it first held, of each failure that reached it
  // The median of first_steps (the lower middle one for an even count), -1 when empty.
  int MedianFirstStep() const;
};

struct TaskFailures {
  std::string suite, task;
  std::string method;    // "" when every method is pooled; "name@theta" for a threshold
  long long failed = 0;  // failed episodes with goal atoms recorded
  std::vector<AtomProgress> atoms;
};

// Failed episodes that carry goal atoms, grouped by task (in first-seen order) and, with
// `per_method`, by method. Atom names come from the task registry when the task is known and
// its goal has as many atoms as the record. Throws Error when two records of one task disagree
// on the number of atoms.
std::vector<TaskFailures> GoalProgress(const std::vector<EpisodeRecord>& records, bool per_method);

// One row per task: failed episodes, then "atom end% / ever% (step median)" for each atom.
std::string RenderGoalProgressMarkdown(const std::vector<TaskFailures>& rows);
// suite,task,method,failed,atom_index,atom,held_final,held_ever,held_final_rate,held_ever_rate,
// median_first_step (empty when no failure reached the atom)
std::string RenderGoalProgressCsv(const std::vector<TaskFailures>& rows);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_REPORT_GOAL_PROGRESS_H_
