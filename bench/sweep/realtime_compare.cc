#include "bench/sweep/realtime_compare.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "bench/records/wilson.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"
#include "core/paths.h"
#include "core/progress.h"

namespace foresight {
namespace {

struct Row {
  long long n = 0, rt_ok = 0, sim_ok = 0, identical = 0;
  double planned = 0, planned_ae = 0, eff = 0, eff_max = 0, eff_ae = 0, stalls = 0, late = 0;
  double full_ms = 0;
  long long full_n = 0;
};

std::string F(double v, const char* f = "%.1f") {
  char b[32];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

}  // namespace

RealtimeCompareSummary RunRealtimeComparison(const SweepConfig& config,
                                             const RealtimeCompareOptions& options) {
  const std::string dir =
      options.out_dir.empty() ? RepoPath("results/" + config.name) : options.out_dir;
  std::filesystem::create_directories(dir);
  const std::vector<SweepPoint> points = ExpandSweep(config);
  const RunnerOptions ropt = RunnerOptionsFor(config);
  EpisodeRunner runner(config.policy, ropt);
  EpisodeRunner sim_runner(config.policy, ropt);
  std::ofstream log(dir + "/realtime.jsonl", std::ios::trunc);
  FS_CHECK(log.good(), dir, "/realtime.jsonl: cannot write");
  std::map<std::string, Row> rows;
  std::vector<std::string> order;
  RealtimeCompareSummary sum;
  Progress progress("realtime vs virtual clock", static_cast<long long>(points.size()));
  for (const auto& p : points) {
    const RealtimeResult rt = RunRealtimeEpisode(runner, p.spec, options.realtime);
    EpisodeSpec sim_spec = p.spec;
    sim_spec.latency.latency_steps = rt.stats.planned_latency_steps;
    sim_spec.latency.expert_latency_steps = rt.stats.planned_expert_latency_steps;
    const EpisodeRecord sim = sim_runner.Run(sim_spec);
    nlohmann::json a = ToJson(rt.record), b = ToJson(sim);
    a.erase("wall_time_s");
    b.erase("wall_time_s");
    const bool same = a == b;
    nlohmann::json line;
    line["realtime"] = ToJson(rt.record);
    line["realtime_stats"] = ToJson(rt.stats);
    line["virtual_clock"] = ToJson(sim);
    line["identical"] = same;
    log << line.dump() << "\n";
    log.flush();
    if (!rows.count(p.spec.method)) order.push_back(p.spec.method);
    Row& r = rows[p.spec.method];
    ++r.n;
    r.rt_ok += rt.record.success;
    r.sim_ok += sim.success;
    r.identical += same;
    r.planned += rt.stats.planned_latency_steps;
    r.planned_ae += rt.stats.planned_expert_latency_steps;
    r.eff += rt.stats.mean_effective_delta;
    r.eff_max = std::max<double>(r.eff_max, rt.stats.max_effective_delta);
    r.eff_ae += rt.stats.mean_effective_delta_ae;
    r.stalls += rt.stats.stall_ticks;
    r.late += rt.stats.late_ticks;
    for (double ms : rt.stats.full_request_ms) {
      r.full_ms += ms;
      ++r.full_n;
    }
    ++sum.episodes;
    sum.identical += same;
    if (options.progress) progress.Advance(1, p.spec.method);
  }
  progress.Finish();
  std::string md =
      "| method | episodes | success % real time | success % virtual clock | planned Δ / Δ_ae | "
      "measured full request (ms) | effective Δ mean / max | effective Δ_ae mean | stall "
      "ticks / ep | late ticks / ep | identical records |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : order) {
    const Row& r = rows[m];
    const double n = static_cast<double>(r.n);
    md += StrCat("| ", m, " | ", r.n, " | ", F(100.0 * r.rt_ok / n), " | ", F(100.0 * r.sim_ok / n),
                 " | ", F(r.planned / n), " / ", F(r.planned_ae / n), " | ",
                 F(r.full_n ? r.full_ms / r.full_n : 0.0), " | ", F(r.eff / n, "%.2f"), " / ",
                 F(r.eff_max, "%.0f"), " | ", F(r.eff_ae / n, "%.2f"), " | ", F(r.stalls / n),
                 " | ", F(r.late / n), " | ", r.identical, " / ", r.n, " |\n");
  }
  sum.table = md;
  sum.markdown_path = dir + "/realtime_compare.md";
  std::ofstream f(sum.markdown_path, std::ios::trunc);
  f << "# Real-time executor vs virtual clock\n\n"
    << "Config `" << config.file << "`, policy `" << config.policy.name << "`";
  if (config.policy.emulate_vlm_ms > 0 || config.policy.emulate_expert_ms > 0) {
    f << " with emulated latency (real sleeps) vlm " << config.policy.emulate_vlm_ms
      << " ms, expert " << config.policy.emulate_expert_ms << " ms, correction "
      << config.policy.emulate_correction_ms << " ms";
  }
  f << ", control " << options.realtime.control_hz << " Hz wall clock; machine "
    << MachineDescription() << ", git " << GitRevision() << ".\n\n"
    << "The real-time run plans with the Δ calibrated from measured policy calls; the "
       "virtual-clock run uses that same Δ. With no stall ticks (every request finished "
       "within its planned Δ) the two records must be identical. Request times and effective Δ "
       "leave out each episode's step-0 request, which the robot waits for before it starts "
       "(in realtime.jsonl as startup_request_ms).\n\n"
    << md;
  return sum;
}

}  // namespace foresight
