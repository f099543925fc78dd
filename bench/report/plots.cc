#include "bench/report/plots.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "bench/records/table.h"
#include "core/error.h"

namespace foresight {
namespace {

struct Agg {
  long long n = 0, ok = 0;
  double hz_sum = 0;
  double rate() const { return n ? 100.0 * ok / n : 0.0; }
  double hz() const { return n ? hz_sum / n : 0.0; }
  void Add(const EpisodeRecord& r) {
    ++n;
    ok += r.success ? 1 : 0;
    hz_sum += r.effective_control_hz;
  }
};

std::string Label(const std::string& method) {
  const TableOptions t;
  auto it = t.labels.find(method);
  return it == t.labels.end() ? method : it->second;
}

void WriteFile(const std::string& path, const std::string& text, ReportOutputs& out) {
  std::ofstream f(path, std::ios::binary);
  FS_CHECK(f.good(), path, ": cannot write");
  f << text;
  out.files.push_back(path);
}

// Runs gnuplot on `script`; records the PNG or a warning.
void RunGnuplot(const std::string& script, const std::string& png, const ReportOptions& opt,
                ReportOutputs& out) {
  if (!opt.plots) return;
  const std::string cmd = opt.gnuplot + " '" + script + "' 2>'" + script + ".log'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 || !std::filesystem::exists(png)) {
    out.warnings.push_back(StrCat("gnuplot failed for ", script, " (exit ", rc, "; see ", script,
                                  ".log; install Debian gnuplot-nox)"));
    return;
  }
  std::filesystem::remove(script + ".log");
  out.files.push_back(png);
}

const char* kStyle =
    "set terminal pngcairo size %d,%d font 'DejaVu Sans,10'\n"
    "set output '%s'\n"
    "set grid\n"
    "set key outside right top box\n"  // outside the axes: no point hidden behind it
    "set termoption noenhanced\n"
    "set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\n";

std::string Header(int w, int h, const std::string& png) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), kStyle, w, h, png.c_str());
  return buf;
}

void SuccessVsDelta(const std::vector<EpisodeRecord>& recs, const std::string& dir,
                    const ReportOptions& opt, ReportOutputs& out) {
  std::vector<std::string> suites, methods;
  std::map<std::string, std::map<std::string, std::map<int, Agg>>> cells;
  std::map<std::string, Agg> sync;
  for (const auto& r : recs) {
    AddUnique(suites, r.suite);
    if (r.method == "sync") {
      sync[r.suite].Add(r);
      continue;
    }
    const std::string m = MethodColumn(r);
    AddUnique(methods, m);
    cells[r.suite][m][r.latency_steps].Add(r);
  }
  if (suites.empty()) return;
  const std::string dat = dir + "/success_vs_delta.dat";
  std::string text = "# suite method delta success_pct episodes\n";
  // one gnuplot data block per (suite, method), separated by two blank lines
  std::string plot;
  int block = 0;
  std::map<std::string, std::vector<int>> suite_blocks;
  for (const auto& s : suites) {
    for (const auto& m : methods) {
      auto it = cells[s].find(m);
      if (it == cells[s].end()) continue;
      text += "# " + s + " " + m + "\n";
      for (const auto& [d, a] : it->second) {
        text += StrCat(s, " ", m, " ", d, " ", a.rate(), " ", a.n, "\n");
      }
      text += "\n\n";
      suite_blocks[s].push_back(block++);
    }
  }
  WriteFile(dat, text, out);
  const std::string png = dir + "/success_vs_delta.png";
  const int cols = std::min<int>(2, static_cast<int>(suites.size()));
  const int rows = (static_cast<int>(suites.size()) + cols - 1) / cols;
  std::string gp = Header(560 * cols + 160, 380 * rows, png);
  gp += StrCat("set multiplot layout ", rows, ",", cols, " title 'Success rate vs latency'\n");
  gp += "set xlabel 'latency Δ (control steps)'\nset ylabel 'success rate (%)'\n";
  gp += "set yrange [0:100]\n";
  int b = 0;
  for (const auto& s : suites) {
    gp += "set title '" + s + "' noenhanced\n";
    std::string line = "plot ";
    bool first = true;
    int mi = 0;
    for (const auto& m : methods) {
      if (cells[s].count(m) == 0) continue;
      line += StrCat(first ? "" : ", ", "'", dat, "' index ", b++,
                     " using 3:4 with linespoints lw 2 pt ", 5 + mi, " title '", Label(m),
                     "' noenhanced");
      first = false;
      ++mi;
    }
    if (sync.count(s)) {
      line += StrCat(first ? "" : ", ", sync[s].rate(),
                     " with lines dt 2 lw 2 lc rgb 'black' title 'Sync'");
      first = false;
    }
    if (first) line += "NaN notitle";
    gp += line + "\n";
  }
  gp += "unset multiplot\n";
  const std::string script = dir + "/success_vs_delta.gp";
  WriteFile(script, gp, out);
  RunGnuplot(script, png, opt, out);
}

void ThetaAblationPlot(const std::vector<EpisodeRecord>& all, const SweepConfig& c,
                       const std::string& dir, const ReportOptions& opt, ReportOutputs& out) {
  if (!c.theta_ablation) return;
  const ThetaAblation& t = *c.theta_ablation;
  std::map<std::pair<int, double>, Agg> sched;  // (Delta, theta)
  std::map<int, Agg> ref;                       // foresight without scheduling
  for (const auto& r : all) {
    if (std::find(t.suites.begin(), t.suites.end(), r.suite) == t.suites.end()) continue;
    if (std::find(t.latency_steps.begin(), t.latency_steps.end(), r.latency_steps) ==
        t.latency_steps.end()) {
      continue;
    }
    if (r.method == "foresight_sched" && r.theta) sched[{r.latency_steps, *r.theta}].Add(r);
    if (r.method == "foresight") ref[r.latency_steps].Add(r);
  }
  if (sched.empty()) return;
  const std::string dat = dir + "/theta_ablation.dat";
  std::string text = "# delta theta success_pct control_hz episodes\n";
  for (int d : t.latency_steps) {
    text += StrCat("# Delta ", d, "\n");
    for (const auto& [k, a] : sched) {
      if (k.first == d)
        text += StrCat(d, " ", k.second, " ", a.rate(), " ", a.hz(), " ", a.n, "\n");
    }
    text += "\n\n";
  }
  WriteFile(dat, text, out);
  const std::string png = dir + "/theta_ablation.png";
  std::string gp = Header(1100, 420, png);
  gp += "set multiplot layout 1,2 title 'Confidence threshold θ (foresight+sched)'\n";
  gp += "set xlabel 'θ'\nset format x '%.2f'\nset key below box\n";
  for (int panel = 0; panel < 2; ++panel) {
    gp += panel == 0 ? "set ylabel 'success rate (%)'\nset yrange [0:100]\n"
                     : "set ylabel 'control frequency (chunks / s)'\nset autoscale y\n";
    std::string line = "plot ";
    for (size_t i = 0; i < t.latency_steps.size(); ++i) {
      const int d = t.latency_steps[i];
      line += StrCat(i ? ", " : "", "'", dat, "' index ", i, " using 2:", panel == 0 ? 3 : 4,
                     " with linespoints lw 2 pt 7 title '+Sched Δ=", d, "'");
      if (ref.count(d)) {
        line += StrCat(", ", panel == 0 ? ref[d].rate() : ref[d].hz(),
                       " with lines dt 2 lw 2 title 'Ours w/o sched Δ=", d, "'");
      }
    }
    gp += line + "\n";
  }
  gp += "unset multiplot\n";
  const std::string script = dir + "/theta_ablation.gp";
  WriteFile(script, gp, out);
  RunGnuplot(script, png, opt, out);
}

void ConfidencePlot(const std::vector<EpisodeRecord>& all, const std::string& dir,
                    const ReportOptions& opt, ReportOutputs& out) {
  // The foresight_sched episode with the most VLM calls (the most to look at), at the largest
  // Delta with expert-only rounds; first in file order on ties.
  const EpisodeRecord* best = nullptr;
  for (const auto& r : all) {
    if (r.method != "foresight_sched" || r.step_confidence.empty()) continue;
    if (best == nullptr || r.latency_steps > best->latency_steps ||
        (r.latency_steps == best->latency_steps && r.vlm_calls > best->vlm_calls)) {
      best = &r;
    }
  }
  if (best == nullptr) return;
  const std::string dat = dir + "/confidence_episode.dat";
  std::string text =
      StrCat("# ", best->task, " init ", best->init_index, " Delta ", best->latency_steps,
             " theta ", best->theta ? *best->theta : 0.0, "\n# step confidence\n");
  for (size_t i = 0; i < best->step_confidence.size(); ++i) {
    text += StrCat(i, " ", best->step_confidence[i], "\n");
  }
  text += "\n\n# VLM call steps\n";
  for (auto s : best->vlm_call_steps) {
    const double c = s < static_cast<std::int64_t>(best->step_confidence.size())
                         ? best->step_confidence[static_cast<size_t>(s)]
                         : 0.0;
    text += StrCat(s, " ", c, "\n");
  }
  WriteFile(dat, text, out);
  const std::string png = dir + "/confidence_episode.png";
  std::string gp = Header(1000, 400, png);
  gp += StrCat("set title '", best->task, " (init ", best->init_index, ", Δ=", best->latency_steps,
               "): confidence over time, VLM calls marked' noenhanced\n");
  gp += "set xlabel 'control step'\nset ylabel 'confidence κ of the chunk in use'\n";
  gp += StrCat("plot '", dat, "' index 0 using 1:2 with steps lw 2 title 'confidence', '", dat,
               "' index 1 using 1:2 with impulses lw 1 lc rgb 'red' notitle, '", dat,
               "' index 1 using 1:2 with points pt 7 ps 1 lc rgb 'red' title 'VLM call'");
  if (best->theta) {
    gp += StrCat(", ", *best->theta, " with lines dt 2 lc rgb 'black' title 'θ'");
  }
  gp += "\n";
  const std::string script = dir + "/confidence_episode.gp";
  WriteFile(script, gp, out);
  RunGnuplot(script, png, opt, out);
}

}  // namespace

void WritePlots(const std::vector<EpisodeRecord>& main_records,
                const std::vector<EpisodeRecord>& all_records,
                const std::optional<SweepConfig>& config, const std::string& plot_dir,
                const ReportOptions& options, ReportOutputs& out) {
  std::filesystem::create_directories(plot_dir);
  SuccessVsDelta(main_records, plot_dir, options, out);
  if (config) ThetaAblationPlot(all_records, *config, plot_dir, options, out);
  ConfidencePlot(all_records, plot_dir, options, out);
}

}  // namespace foresight
