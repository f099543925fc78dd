#include "bench/report/goal_progress.h"

#include <algorithm>
#include <map>

#include "core/error.h"
#include "core/format.h"
#include "sim/tasks/task_registry.h"

namespace foresight {
namespace {

std::vector<std::string> AtomNames(const std::string& task_id, size_t n) {
  std::vector<std::string> names;
  try {
    for (const auto& a : sim::FindTask(task_id).goal) names.push_back(sim::AtomToString(a));
  } catch (const Error&) {
    names.clear();  // a task no longer registered: number the atoms instead
  }
  if (names.size() != n) {
    names.clear();
    for (size_t i = 0; i < n; ++i) names.push_back(StrCat("atom ", i));
  }
  return names;
}

std::string Rate(long long k, long long n) {
  return FormatNumber("%.0f", n > 0 ? 100.0 * static_cast<double>(k) / static_cast<double>(n) : 0);
}

}  // namespace

int AtomProgress::MedianFirstStep() const {
  if (first_steps.empty()) return -1;
  std::vector<int> s = first_steps;
  const auto mid = s.begin() + static_cast<std::ptrdiff_t>((s.size() - 1) / 2);
  std::nth_element(s.begin(), mid, s.end());
  return *mid;
}

std::vector<TaskFailures> GoalProgress(const std::vector<EpisodeRecord>& records, bool per_method) {
  std::vector<TaskFailures> rows;
  std::map<std::pair<std::string, std::string>, size_t> index;
  for (const EpisodeRecord& r : records) {
    if (r.success || r.goal_atoms_final.empty()) continue;
    std::string method;
    if (per_method) {
      method = r.theta ? StrCat(r.method, "@", FormatNumber("%g", *r.theta)) : r.method;
    }
    const auto key = std::make_pair(r.task, method);
    auto it = index.find(key);
    if (it == index.end()) {
      TaskFailures row{r.suite, r.task, method, 0, {}};
      for (const auto& name : AtomNames(r.task, r.goal_atoms_final.size())) {
        row.atoms.push_back({name, 0, 0, {}});
      }
      it = index.emplace(key, rows.size()).first;
      rows.push_back(std::move(row));
    }
    TaskFailures& row = rows[it->second];
    FS_CHECK(row.atoms.size() == r.goal_atoms_final.size() &&
                 r.goal_atoms_final.size() == r.goal_atoms_first_step.size(),
             r.task, ": episode records with ", row.atoms.size(), " and ",
             r.goal_atoms_final.size(), " goal atoms (init state ", r.init_index, ", method ",
             r.method, ")");
    ++row.failed;
    for (size_t i = 0; i < row.atoms.size(); ++i) {
      row.atoms[i].held_final += r.goal_atoms_final[i] ? 1 : 0;
      if (r.goal_atoms_first_step[i] >= 0) {
        ++row.atoms[i].held_ever;
        row.atoms[i].first_steps.push_back(r.goal_atoms_first_step[i]);
      }
    }
  }
  return rows;
}

std::string RenderGoalProgressMarkdown(const std::vector<TaskFailures>& rows) {
  std::string md =
      "| task | failed | goal atoms: held at the end % / ever % (median first step) |\n"
      "|---|---|---|\n";
  for (const TaskFailures& row : rows) {
    std::string atoms;
    for (const AtomProgress& a : row.atoms) {
      atoms += StrCat(atoms.empty() ? "" : "; ", a.atom, " ", Rate(a.held_final, row.failed), " / ",
                      Rate(a.held_ever, row.failed));
      if (a.held_ever > 0) atoms += StrCat(" (step ", a.MedianFirstStep(), ")");
    }
    md += StrCat("| ", row.task, row.method.empty() ? "" : " (" + row.method + ")", " | ",
                 row.failed, " | ", atoms, " |\n");
  }
  return md;
}

std::string RenderGoalProgressCsv(const std::vector<TaskFailures>& rows) {
  std::string csv =
      "suite,task,method,failed,atom_index,atom,held_final,held_ever,held_final_rate,"
      "held_ever_rate,median_first_step\n";
  for (const TaskFailures& row : rows) {
    for (size_t i = 0; i < row.atoms.size(); ++i) {
      const AtomProgress& a = row.atoms[i];
      const auto rate = [&](long long k) {
        return FormatNumber("%.4f", static_cast<double>(k) / static_cast<double>(row.failed));
      };
      csv += StrCat(row.suite, ",", row.task, ",", row.method, ",", row.failed, ",", i, ",\"",
                    a.atom, "\",", a.held_final, ",", a.held_ever, ",", rate(a.held_final), ",",
                    rate(a.held_ever), ",",
                    a.held_ever > 0 ? std::to_string(a.MedianFirstStep()) : std::string(), "\n");
    }
  }
  return csv;
}

}  // namespace foresight
