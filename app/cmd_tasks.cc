// `foresight tasks list|show|check|make-init-states`: the LIBERO-like task registry.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/command.h"
#include "core/error.h"
#include "sim/predicates/registry.h"
#include "sim/tasks/init_generation.h"
#include "sim/tasks/task_check.h"
#include "sim/tasks/task_registry.h"

namespace foresight::app {
namespace {

using sim::TaskSpec;

// Tasks selected by --suite / --task (all when both are empty).
std::vector<const TaskSpec*> Select(const std::string& suite, const std::string& task) {
  std::vector<const TaskSpec*> out;
  if (!task.empty()) {
    out.push_back(&sim::FindTask(task));
    return out;
  }
  for (const auto& t : sim::AllTasks()) {
    if (suite.empty() || t.suite == suite) out.push_back(&t);
  }
  FS_CHECK(!out.empty(), "no tasks in suite '", suite,
           "' (suites: libero_spatial, libero_object, libero_goal, libero_10)");
  return out;
}

const char* PlacementText(const sim::Placement& p) {
  switch (p.kind) {
    case sim::Placement::Kind::kOnTableRegion:
      return "on table region";
    case sim::Placement::Kind::kOnInstance:
      return "on";
    case sim::Placement::Kind::kOnSite:
      return "on";
    case sim::Placement::Kind::kInSite:
      return "in";
  }
  return "?";
}

void Show(const TaskSpec& t) {
  std::printf("%s  (task %d of %s)\n  instruction: %s\n  LIBERO file: %s.bddl\n", t.id.c_str(),
              t.index, t.suite.c_str(), t.instruction.c_str(), t.libero_file.c_str());
  std::printf("  arena: %s (%s), max_steps %d, region shrink %s\n", t.arena.c_str(),
              t.table.c_str(), t.max_steps, t.shrink_regions_by_radius ? "on" : "off");
  std::printf("  regions:\n");
  for (const auto& r : t.regions) {
    std::printf("    %-30s x [%.3f, %.3f]  y [%.3f, %.3f]", r.name.c_str(), r.x_m[0], r.x_m[1],
                r.y_m[0], r.y_m[1]);
    if (r.yaw_rad) std::printf("  yaw [%.4f, %.4f]", (*r.yaw_rad)[0], (*r.yaw_rad)[1]);
    std::printf("\n");
  }
  for (const auto* list : {&t.fixtures, &t.objects}) {
    std::printf("  %s:\n", list == &t.fixtures ? "fixtures" : "objects");
    for (const auto& i : *list) {
      std::printf("    %-32s %-30s %s %s\n", i.name.c_str(), i.category.c_str(),
                  PlacementText(i.placement), i.placement.target.c_str());
    }
  }
  std::printf("  init:");
  for (const auto& a : t.init) std::printf(" %s", sim::AtomToString(a).c_str());
  std::printf("%s\n  goal:", t.init.empty() ? " (all closed / off)" : "");
  for (const auto& a : t.goal) std::printf(" %s", sim::AtomToString(a).c_str());
  const std::string path = sim::InitStatePath(t);
  std::printf("\n  init states: %s%s\n", path.c_str(),
              std::filesystem::exists(path) ? "" : " (missing)");
}

void AddTasksCommand(CLI::App& root) {
  CLI::App* cmd = root.add_subcommand("tasks", "LIBERO-like task suites: list, inspect, check");
  cmd->require_subcommand(1);

  auto suite = std::make_shared<std::string>();
  CLI::App* list = cmd->add_subcommand("list", "List registered tasks (suite order, index)");
  list->add_option("--suite", *suite, "only this suite");
  list->callback([suite] {
    for (const TaskSpec* t : Select(*suite, "")) {
      std::printf("%-48s %3d  %s\n", t->id.c_str(), t->max_steps, t->instruction.c_str());
    }
  });

  auto key = std::make_shared<std::string>();
  CLI::App* show = cmd->add_subcommand("show", "Show one task: regions, objects, init, goal");
  show->add_option("task", *key, "<suite>/<index>, task id, or instruction")->required();
  show->callback([key] { Show(sim::FindTask(*key)); });

  auto check_suite = std::make_shared<std::string>();
  auto check_task = std::make_shared<std::string>();
  auto check_state = std::make_shared<int>(0);
  CLI::App* check = cmd->add_subcommand(
      "check",
      "Build each task's scene at a stored init state; the goal must be false at the "
      "start and after the 10 settle steps");
  check->add_option("--suite", *check_suite, "only this suite");
  check->add_option("--task", *check_task, "only this task");
  check->add_option("--state", *check_state, "stored init state index")->capture_default_str();
  check->callback([check_suite, check_task, check_state] {
    int bad = 0;
    for (const TaskSpec* t : Select(*check_suite, *check_task)) {
      const auto states = sim::LoadEvalInitStates(*t);
      FS_CHECK(*check_state >= 0 && *check_state < static_cast<int>(states.size()), "--state ",
               *check_state, " out of range (", states.size(), " stored)");
      const sim::TaskStartCheck c = sim::CheckTaskStart(*t, states[*check_state]);
      std::printf("%-48s %s  nq %3d nv %3d  build %.2f s%s%s\n", t->id.c_str(),
                  c.ok ? "ok  " : "FAIL", c.nq, c.nv, c.build_s, c.ok ? "" : "  ",
                  c.problem.c_str());
      bad += c.ok ? 0 : 1;
    }
    FS_CHECK(bad == 0, bad, " task(s) failed the start check");
  });

  auto gen_suite = std::make_shared<std::string>();
  auto gen_task = std::make_shared<std::string>();
  auto count = std::make_shared<int>(sim::kNumEvalInitStates);
  CLI::App* gen = cmd->add_subcommand(
      "make-init-states",
      "Regenerate the stored evaluation init states (deterministic: same files every run)");
  gen->add_option("--suite", *gen_suite, "only this suite");
  gen->add_option("--task", *gen_task, "only this task");
  gen->add_option("--count", *count, "states per task")->capture_default_str();
  gen->callback([gen_suite, gen_task, count] {
    FS_CHECK(*count > 0, "--count must be > 0, got ", *count);
    for (const TaskSpec* t : Select(*gen_suite, *gen_task)) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<sim::InitState> states;
      int attempts = 0;
      sim::InitStateGenerator generator(*t);
      for (int i = 0; i < *count; ++i) {
        int a = 0;
        states.push_back(generator.Generate(sim::SeedStream::kEval, i, &a));
        attempts += a;
        std::fprintf(stderr, "\r%-48s %2d/%d", t->id.c_str(), i + 1, *count);
      }
      const std::string path = sim::InitStatePath(*t);
      sim::WriteInitStates(path, *t, generator.shape(), states);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\r%-48s %d states, %d attempts, %.1f s -> %s\n", t->id.c_str(), *count,
                   attempts, s, path.c_str());
    }
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddTasksCommand);

}  // namespace foresight::app
