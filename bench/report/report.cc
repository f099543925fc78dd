#include "bench/report/report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "bench/records/gaps.h"
#include "bench/records/table.h"
#include "bench/records/wilson.h"
#include "bench/report/goal_progress.h"
#include "bench/report/plots.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"

namespace fs = std::filesystem;

namespace foresight {
namespace {

std::string Pct(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f", 100.0 * v);
  return b;
}
std::string Num(double v, const char* f = "%.2f") {
  char b[32];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

struct Agg {
  long long n = 0, ok = 0;
  double reaction_ms = 0, hz = 0, vlm = 0, pauses = 0, conf = 0, steps = 0, wall = 0;
  void Add(const EpisodeRecord& r) {
    ++n;
    ok += r.success ? 1 : 0;
    reaction_ms += r.reaction_ms;
    hz += r.effective_control_hz;
    vlm += r.vlm_calls;
    pauses += r.pause_steps;
    conf += r.mean_confidence;
    steps += r.steps;
    wall += r.wall_time_s;
  }
  double Mean(double s) const { return n ? s / n : 0.0; }
};

// suite of a task id "libero_goal/07_turn_on_stove"
std::string SuiteOfTask(const std::string& task_id) { return task_id.substr(0, task_id.find('/')); }

// Per suite of `points`, the largest K such that every point with init index < K is recorded.
std::map<std::string, int> CompletePrefixes(const std::vector<SweepPoint>& points,
                                            const std::set<std::string>& recorded) {
  std::map<std::string, int> first_missing, inits;
  for (const auto& p : points) {
    const std::string suite = SuiteOfTask(p.spec.task_id);
    inits[suite] = std::max(inits[suite], p.spec.init_index + 1);
    if (recorded.count(PointKey(p)) > 0) continue;
    auto [it, fresh] = first_missing.emplace(suite, p.spec.init_index);
    if (!fresh) it->second = std::min(it->second, p.spec.init_index);
  }
  for (auto& [suite, k] : inits) {
    const auto it = first_missing.find(suite);
    if (it != first_missing.end()) k = it->second;
  }
  return inits;
}

const std::vector<std::string> kOrder = {"sync",      "vlash",           "rtc",
                                         "foresight", "foresight_sched", "naive_async"};

std::vector<std::string> MethodOrder(const std::vector<EpisodeRecord>& recs) {
  std::vector<std::string> out;
  std::set<std::string> present;
  for (const auto& r : recs) present.insert(MethodColumn(r));
  for (const auto& m : kOrder) {
    if (present.erase(m)) out.push_back(m);
  }
  for (const auto& m : present) out.push_back(m);
  return out;
}

void Write(const std::string& path, const std::string& text, ReportOutputs& out) {
  std::ofstream f(path, std::ios::binary);
  FS_CHECK(f.good(), path, ": cannot write");
  f << text;
  out.files.push_back(path);
}

std::string PerTaskMarkdown(const std::vector<EpisodeRecord>& recs, std::string& csv) {
  const std::vector<std::string> methods = MethodOrder(recs);
  std::map<std::string, std::map<std::string, Agg>> cells;  // task -> method
  std::map<std::string, std::string> suite_of;
  std::map<std::tuple<std::string, std::string, int>, Agg> by_delta;
  std::vector<std::string> tasks;
  for (const auto& r : recs) {
    if (!cells.count(r.task)) tasks.push_back(r.task);
    cells[r.task][MethodColumn(r)].Add(r);
    suite_of[r.task] = r.suite;
    by_delta[{r.task, MethodColumn(r), r.latency_steps}].Add(r);
  }
  std::string md = "| task |";
  std::string sep = "|---|";
  for (const auto& m : methods) {
    md += " " + m + " |";
    sep += "---|";
  }
  md += "\n" + sep + "\n";
  for (const auto& t : tasks) {
    md += "| " + t + " |";
    for (const auto& m : methods) {
      auto it = cells[t].find(m);
      md += it == cells[t].end()
                ? " - |"
                : StrCat(" ", Pct(it->second.Mean(it->second.ok)), " (", it->second.n, ") |");
    }
    md += "\n";
  }
  csv = "suite,task,method,latency_steps,episodes,successes,success_rate,wilson_low,wilson_high\n";
  for (const auto& [k, a] : by_delta) {
    const Interval w = WilsonInterval(a.ok, a.n);
    csv += StrCat(suite_of[std::get<0>(k)], ",", std::get<0>(k), ",", std::get<1>(k), ",",
                  std::get<2>(k), ",", a.n, ",", a.ok, ",", Num(a.Mean(a.ok), "%.4f"), ",",
                  Num(w.low, "%.4f"), ",", Num(w.high, "%.4f"), "\n");
  }
  return md;
}

std::string MetricsMarkdown(const std::vector<EpisodeRecord>& recs, std::string& csv) {
  std::map<std::pair<std::string, int>, Agg> cells;
  for (const auto& r : recs) cells[{MethodColumn(r), r.latency_steps}].Add(r);
  std::string md =
      "| method | Δ | episodes | success % | reaction (ms) | control freq (chunks/s) | VLM calls "
      "/ ep | pause steps / ep | mean κ | steps / ep | wall s / ep |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv =
      "method,latency_steps,episodes,success_rate,reaction_ms,effective_control_hz,"
      "vlm_calls,pause_steps,mean_confidence,steps,wall_time_s\n";
  for (const auto& m : MethodOrder(recs)) {
    for (const auto& [k, a] : cells) {
      if (k.first != m) continue;
      md += StrCat("| ", m, " | ", k.second, " | ", a.n, " | ", Pct(a.Mean(a.ok)), " | ",
                   Num(a.Mean(a.reaction_ms), "%.0f"), " | ", Num(a.Mean(a.hz)), " | ",
                   Num(a.Mean(a.vlm), "%.1f"), " | ", Num(a.Mean(a.pauses), "%.1f"), " | ",
                   Num(a.Mean(a.conf), "%.3f"), " | ", Num(a.Mean(a.steps), "%.0f"), " | ",
                   Num(a.Mean(a.wall), "%.3f"), " |\n");
      csv += StrCat(m, ",", k.second, ",", a.n, ",", Num(a.Mean(a.ok), "%.4f"), ",",
                    Num(a.Mean(a.reaction_ms), "%.2f"), ",", Num(a.Mean(a.hz), "%.4f"), ",",
                    Num(a.Mean(a.vlm), "%.3f"), ",", Num(a.Mean(a.pauses), "%.3f"), ",",
                    Num(a.Mean(a.conf), "%.4f"), ",", Num(a.Mean(a.steps), "%.1f"), ",",
                    Num(a.Mean(a.wall), "%.4f"), "\n");
    }
  }
  return md;
}

}  // namespace

std::vector<EpisodeRecord> MainTableRecords(const std::vector<EpisodeRecord>& records,
                                            const std::optional<SweepConfig>& config) {
  std::set<std::string> main_keys;
  if (config) {
    for (const auto& p : ExpandSweep(*config)) {
      if (p.group == "main") main_keys.insert(PointKey(p));
    }
  }
  std::vector<EpisodeRecord> out;
  for (const auto& r : records) {
    if (config && main_keys.count(EpisodeKey(r)) == 0) continue;
    EpisodeRecord c = r;
    if (c.method == "foresight_sched" && (!config || (c.theta && *c.theta == config->theta))) {
      c.theta.reset();
    }
    c.step_confidence.clear();  // not needed for tables; keeps copies small
    out.push_back(std::move(c));
  }
  return out;
}

std::string RenderWilsonMarkdown(const std::vector<EpisodeRecord>& recs) {
  std::map<std::tuple<std::string, std::string, int>, Agg> cells;
  std::vector<std::string> suites;
  for (const auto& r : recs) {
    AddUnique(suites, r.suite);
    cells[{r.suite, MethodColumn(r), r.method == "sync" ? -1 : r.latency_steps}].Add(r);
  }
  std::string md =
      "| suite | method | Δ | success % | 95% Wilson | episodes |\n|---|---|---|---|---|---|\n";
  for (const auto& s : suites) {
    for (const auto& m : MethodOrder(recs)) {
      for (const auto& [k, a] : cells) {
        if (std::get<0>(k) != s || std::get<1>(k) != m) continue;
        const Interval w = WilsonInterval(a.ok, a.n);
        md += StrCat("| ", s, " | ", m, " | ",
                     std::get<2>(k) < 0 ? "sync" : std::to_string(std::get<2>(k)), " | ",
                     Pct(a.Mean(a.ok)), " | [", Pct(w.low), ", ", Pct(w.high), "] | ", a.n, " |\n");
      }
    }
  }
  return md;
}

ReportOutputs WriteReport(const std::string& dir, const ReportOptions& options) {
  FS_CHECK(fs::is_directory(dir), dir, ": no such run directory");
  FS_CHECK(!options.balanced || options.inits.IsAll(), dir,
           ": a balanced report takes its init states per suite, not --inits ",
           options.inits.ToString());
  ReportOutputs out;
  std::vector<EpisodeRecord> all = ReadRunRecords(dir);
  FS_CHECK(!all.empty(), dir,
           ": no episode records (episodes*.jsonl or episodes*.jsonl.gz) to report");
  std::optional<SweepConfig> config;
  const std::string cfg = dir + "/config.resolved.yaml";
  if (fs::exists(cfg)) {
    config = LoadSweepConfig(cfg);
  } else {
    FS_CHECK(!options.balanced, cfg, ": missing; a balanced report needs the run's config");
    out.warnings.push_back(dir + " has no config.resolved.yaml: every record goes into Table 1");
  }
  std::vector<SweepPoint> points;
  std::set<std::string> recorded;
  if (config) {
    points = ExpandSweep(*config);
    for (const auto& r : all) recorded.insert(EpisodeKey(r));
  }
  if (options.balanced) out.prefix = CompletePrefixes(points, recorded);
  const auto wanted = [&](const std::string& suite, int init) {
    if (!options.balanced) return options.inits.Contains(init);
    const auto it = out.prefix.find(suite);
    return it != out.prefix.end() && init < it->second;
  };
  if (options.balanced || !options.inits.IsAll()) {
    all.erase(
        std::remove_if(all.begin(), all.end(),
                       [&](const EpisodeRecord& r) { return !wanted(r.suite, r.init_index); }),
        all.end());
    FS_CHECK(
        !all.empty(), dir, ": no episode records of init states ",
        options.balanced ? std::string("complete from 0 in any suite") : options.inits.ToString(),
        " to report");
  }
  const std::string dest = options.out_dir.empty() ? dir : options.out_dir;
  fs::create_directories(dest);
  out.episodes = static_cast<long long>(all.size());
  // A sweep still running (or filled coarse to fine with --inits) reports what it has; say so.
  for (const auto& p : points) {
    if (!wanted(SuiteOfTask(p.spec.task_id), p.spec.init_index)) continue;
    ++out.expected;
    out.covered += recorded.count(PointKey(p)) > 0 ? 1 : 0;
  }
  if (out.covered < out.expected) {
    out.warnings.push_back(StrCat("partial run: ", out.covered, " of the config's ", out.expected,
                                  " episodes are recorded"));
  }
  const std::vector<EpisodeRecord> main = MainTableRecords(all, config);
  TableOptions topt;
  topt.methods = {"vlash", "rtc", "foresight", "foresight_sched", "naive_async"};
  out.table_markdown = RenderTableMarkdown(main, topt);
  Write(dest + "/table1.md", out.table_markdown, out);
  Write(dest + "/table1.csv", RenderTableCsv(main, topt), out);
  std::string per_task_csv, metrics_csv;
  const std::string per_task = PerTaskMarkdown(main, per_task_csv);
  Write(dest + "/per_task.csv", per_task_csv, out);
  const std::string metrics = MetricsMarkdown(all, metrics_csv);
  Write(dest + "/metrics.csv", metrics_csv, out);
  const std::string wilson = RenderWilsonMarkdown(main);
  const GapOptions gap_options;
  const std::vector<Gap> gaps = PairedGaps(main, gap_options);
  if (!gaps.empty()) Write(dest + "/gaps.csv", RenderGapsCsv(gaps), out);
  const std::vector<TaskFailures> stops = GoalProgress(all, /*per_method=*/false);
  if (!stops.empty()) {
    Write(dest + "/goal_progress.csv", RenderGoalProgressCsv(GoalProgress(all, true)), out);
  }

  WritePlots(main, all, config, dest + "/plots", options, out);

  std::string md = "# Evaluation report: " + fs::path(dir).filename().string() + "\n\n";
  if (config) {
    md += StrCat("Config: `config.resolved.yaml` (policy `", config->policy.name, "`, control ",
                 config->control_hz, " Hz, main θ = ", config->theta, "). ");
  }
  if (!options.inits.IsAll()) md += StrCat("Init states ", options.inits.ToString(), " only. ");
  if (options.balanced) {
    std::string per_suite;
    for (const auto& [suite, k] : out.prefix) {
      per_suite +=
          StrCat(per_suite.empty() ? "" : ", ", suite, " ", k > 0 ? StrCat("0:", k) : "none");
    }
    md += StrCat(
        "Balanced: per suite, the init states 0:K of every task with every point "
        "recorded (",
        per_suite, "). ");
  }
  md += StrCat(out.episodes, " episodes");
  if (out.covered < out.expected) {
    md += StrCat(": a partial run, ", out.covered, " of the config's ", out.expected, " (",
                 Pct(static_cast<double>(out.covered) / static_cast<double>(out.expected)),
                 "%); cells show what is recorded so far");
  }
  md += StrCat(".\n\n## Table 1: success rate (%) by latency Δ\n\n",
               "Cells: success rate over every task and init state of the suite, (episodes). "
               "Sync: the synchronous baseline (the robot waits for every chunk). Avg: "
               "unweighted mean over the Δ rows.\n\n",
               out.table_markdown, "\n\n## Success rates with 95% Wilson intervals\n\n", wilson);
  if (!gaps.empty()) {
    md += StrCat("\n## Paired gaps: ", gap_options.method, " against the others\n\n",
                 "Cells: ", gap_options.method,
                 "'s success rate minus the other method's, in points, with a 95% interval, "
                 "over the episodes both ran (paired on task and init state; sync pairs with "
                 "every Δ). Avg pairs each init state's mean over Δ.\n\n",
                 RenderGapsMarkdown(gaps, gap_options));
  }
  md += StrCat("\n## Per task (success %, mean over Δ, (episodes))\n\n", per_task,
               "\n## Latency metrics (all records, theta ablation included)\n\n",
               "reaction = mean age of the observation behind each executed action; control "
               "freq = chunks landed per second of episode time.\n\n",
               metrics);
  if (!stops.empty()) {
    md +=
        StrCat("\n## Where failed episodes stop (all records, every method pooled)\n\n",
               "Per task, of its failed episodes: the share in which each goal atom held after the "
               "last step / after any step. Per method: `goal_progress.csv`.\n\n",
               RenderGoalProgressMarkdown(stops));
  }
  md += "\n## Plots\n\n";
  for (const auto& f : out.files) {
    if (fs::path(f).extension() == ".png") {
      md += StrCat("![", fs::path(f).stem().string(), "](plots/", fs::path(f).filename().string(),
                   ")\n\n");
    }
  }
  for (const auto& w : out.warnings) md += "> warning: " + w + "\n\n";
  out.markdown = dest + "/report.md";
  Write(out.markdown, md, out);
  return out;
}

}  // namespace foresight
