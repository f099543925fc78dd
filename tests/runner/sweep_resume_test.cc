// Resumable sweeps: an interrupted-and-resumed sweep equals an uninterrupted one, shards merge
// to the same set, a truncated last line is recovered, a changed config is refused; the
// report renders from the result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "bench/records/jsonl.h"
#include "bench/report/report.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"
#include "tests/runner/test_util.h"

namespace foresight {
namespace {

const char* kConfig =
    "name: resume\nmax_policy_steps: 25\npolicy: {name: scripted}\n"
    "suites: [libero_spatial]\ntasks: [0]\ninit_states: 2\n"
    "methods: [sync, naive_async, foresight, foresight_sched]\nlatency_steps: [2, 4]\n"
    "theta_ablation: {latency_steps: [4], thetas: [-0.2, -0.8]}\n";

// The record set of a run directory, as JSON text without wall times.
std::multiset<std::string> Lines(const std::string& dir) {
  std::multiset<std::string> out;
  for (const auto& r : ReadRunRecords(dir)) {
    nlohmann::json j = ToJson(r);
    j.erase("wall_time_s");
    out.insert(j.dump());
  }
  return out;
}

SweepOptions Opts(const std::string& dir, int jobs) {
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = jobs;
  o.progress = false;
  return o;
}

TEST(SweepResume, ResumedEqualsUninterrupted) {
  const std::string root = testing::TempDir("resume");
  const SweepConfig c = LoadSweepConfig(testing::WriteFile(root + "/c.yaml", kConfig));
  const size_t n = ExpandSweep(c).size();
  ASSERT_EQ(n, 2u * (1 + 3 * 2) + 2u * 2);

  const SweepSummary full = RunSweep(c, Opts(root + "/full", 2));
  EXPECT_TRUE(full.complete);
  EXPECT_EQ(full.ran, static_cast<long long>(n));

  // "kill" after 5 episodes, then again after 3 more, then finish
  SweepOptions o = Opts(root + "/resumed", 2);
  o.stop_after_episodes = 5;
  const SweepSummary a = RunSweep(c, o);
  EXPECT_EQ(a.ran, 5);
  EXPECT_FALSE(a.complete);
  o.stop_after_episodes = 3;
  const SweepSummary b = RunSweep(c, o);
  EXPECT_EQ(b.already_done, 5);
  EXPECT_EQ(b.ran, 3);
  // an interrupted write: half a line at the end
  {
    std::ofstream f(root + "/resumed/episodes.jsonl", std::ios::app);
    f << "{\"suite\": \"libero_spa";
  }
  o.stop_after_episodes = -1;
  const SweepSummary d = RunSweep(c, Opts(root + "/resumed", 1));
  EXPECT_EQ(d.already_done, 8);
  EXPECT_EQ(d.ran, static_cast<long long>(n) - 8);
  EXPECT_TRUE(d.complete);
  const EpisodeLog log = ReadEpisodeLog(root + "/resumed/episodes.jsonl");
  EXPECT_FALSE(log.truncated_tail);
  EXPECT_EQ(log.records.size(), n);
  EXPECT_EQ(Lines(root + "/resumed"), Lines(root + "/full"));

  // nothing left to do
  const SweepSummary e = RunSweep(c, Opts(root + "/resumed", 2));
  EXPECT_EQ(e.ran, 0);

  // shards, one of them interrupted and resumed, merge to the same set
  for (int i = 0; i < 3; ++i) {
    SweepOptions s = Opts(root + "/sharded", 1);
    s.shard = Shard{i, 3};
    if (i == 1) {
      s.stop_after_episodes = 2;
      RunSweep(c, s);
      s.stop_after_episodes = -1;
    }
    EXPECT_TRUE(RunSweep(c, s).complete);
  }
  const MergeSummary m = MergeRun(root + "/sharded");
  EXPECT_EQ(m.records, static_cast<long long>(n));
  EXPECT_EQ(m.missing, 0);
  EXPECT_EQ(ReadEpisodeLog(m.path).records.size(), n);
  EXPECT_EQ(Lines(root + "/sharded"), Lines(root + "/full"));

  // a different config in the same directory is refused
  const SweepConfig other = LoadSweepConfig(root + "/c.yaml", {"latency_steps=[3]"});
  EXPECT_THROW(RunSweep(other, Opts(root + "/full", 1)), Error);

  // the report renders tables and (gnuplot permitting) plots
  ReportOptions ro;
  const ReportOutputs r = WriteReport(root + "/full", ro);
  EXPECT_EQ(r.episodes, static_cast<long long>(n));
  EXPECT_NE(r.table_markdown.find("| Sync |"), std::string::npos) << r.table_markdown;
  EXPECT_NE(r.table_markdown.find("+Sched"), std::string::npos) << r.table_markdown;
  EXPECT_TRUE(std::filesystem::exists(root + "/full/table1.csv"));
  EXPECT_TRUE(std::filesystem::exists(root + "/full/per_task.csv"));
  EXPECT_TRUE(std::filesystem::exists(root + "/full/plots/theta_ablation.dat"));
  EXPECT_TRUE(std::filesystem::exists(root + "/full/plots/confidence_episode.gp"));
}

}  // namespace
}  // namespace foresight
