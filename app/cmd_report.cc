// `foresight report RUN_DIR`: Table 1 (Markdown + CSV, Wilson intervals), per-task tables,
// metrics and PNG plots of a run directory (bench/report).
#include <cstdio>
#include <memory>
#include <string>

#include "app/command.h"
#include "bench/report/report.h"
#include "core/error.h"

namespace foresight::app {
namespace {

void AddReportCommand(CLI::App& root) {
  auto dir = std::make_shared<std::string>();
  auto no_plots = std::make_shared<bool>(false);
  auto inits = std::make_shared<std::string>("all");
  auto out_dir = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("report", "Tables and plots of an evaluation run");
  cmd->add_option("run_dir", *dir, "run directory (results/<name>)")->required();
  cmd->add_flag("--no-plots", *no_plots, "tables only (no gnuplot)");
  cmd->add_option("--inits", *inits,
                  "only init states A:B (A:, all) of every task, e.g. a sweep's complete block; "
                  "balanced: per suite, the longest prefix 0:K with every point recorded "
                  "(default all)");
  cmd->add_option("--out", *out_dir, "write the report here instead of into run_dir");
  cmd->callback([dir, no_plots, inits, out_dir] {
    ReportOptions o;
    o.plots = !*no_plots;
    try {
      o.balanced = *inits == "balanced";
      if (!o.balanced) o.inits = ParseInitRange(*inits);
    } catch (const Error& e) {
      throw Error(StrCat("--inits: ", e.what(), "; or balanced"));
    }
    o.out_dir = *out_dir;
    const ReportOutputs r = WriteReport(*dir, o);
    std::printf("%s\n", r.table_markdown.c_str());
    for (const auto& [suite, k] : r.prefix) std::printf("%s: init states 0:%d\n", suite.c_str(), k);
    for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
    for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddReportCommand);

}  // namespace foresight::app
