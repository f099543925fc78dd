// Resumable sweeps: an interrupted-and-resumed sweep equals an uninterrupted one, shards merge
// to the same set, a truncated last line is recovered, a changed config is refused; the
// report renders from the result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/records/jsonl.h"
#include "bench/report/report.h"
#include "bench/runner/policy_factory.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"
#include "core/interrupt.h"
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
  EXPECT_EQ(r.expected, static_cast<long long>(n));
  EXPECT_EQ(r.covered, static_cast<long long>(n));
  for (const auto& w : r.warnings) EXPECT_EQ(w.find("partial run"), std::string::npos) << w;
  EXPECT_NE(r.table_markdown.find("| Sync |"), std::string::npos) << r.table_markdown;
  EXPECT_NE(r.table_markdown.find("+Sched"), std::string::npos) << r.table_markdown;
  EXPECT_TRUE(std::filesystem::exists(root + "/full/table1.csv"));
  EXPECT_TRUE(std::filesystem::exists(root + "/full/per_task.csv"));
  EXPECT_TRUE(std::filesystem::exists(root + "/full/gaps.csv"));
  std::ifstream md(r.markdown);
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Paired gaps: foresight_sched"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(root + "/full/plots/theta_ablation.dat"));
  EXPECT_TRUE(std::filesystem::exists(root + "/full/plots/confidence_episode.gp"));
}

// The scripted policy, except that a batched PredictFuture shifts each confidence by 1e-3 x
// the batch size, as a batched forward that rounds differently would: the records then show
// which episodes shared batches.
class BatchSensitivePolicy : public Policy {
 public:
  explicit BatchSensitivePolicy(std::unique_ptr<Policy> inner) : inner_(std::move(inner)) {}
  PolicyCapabilities capabilities() const override { return inner_->capabilities(); }
  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override {
    return inner_->EncodePrefix(obs, prompt);
  }
  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override {
    return inner_->Denoise(prefix, request);
  }
  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                 const ActionChunk& committed) override {
    return inner_->PredictFuture(prefix, proprio, committed);
  }
  std::vector<FuturePrediction> PredictFutureBatch(const std::vector<const PrefixState*>& p,
                                                   const std::vector<Proprio>& q,
                                                   const std::vector<ActionChunk>& c) override {
    std::vector<FuturePrediction> out = Policy::PredictFutureBatch(p, q, c);
    for (auto& f : out) f.confidence += 1e-3 * static_cast<double>(out.size());
    return out;
  }

 private:
  std::unique_ptr<Policy> inner_;
};

const bool kBatchSensitiveRegistered = [] {
  PolicyEntry scripted = FindPolicy("scripted");
  RegisterPolicy({"batch_sensitive", "test: scripted with batch-dependent confidences",
                  scripted.needs_images, true,
                  [scripted](const YamlFields& f) {
                    return std::make_unique<BatchSensitivePolicy>(scripted.create(f));
                  },
                  /*fingerprint=*/{}});
  return true;
}();

// step_confidence: foresight_sched keeps the series only where the report's confidence
// figure reads it; the rest of each record is unchanged; bad values name the field.
TEST(SweepResume, StepConfidenceKeepsOnlyWhatIsAskedFor) {
  const std::string root = testing::TempDir("stepconf");
  const SweepConfig all = LoadSweepConfig(testing::WriteFile(root + "/a.yaml", kConfig));
  const SweepConfig sched = LoadSweepConfig(testing::WriteFile(
      root + "/s.yaml", std::string(kConfig) + "step_confidence: foresight_sched\n"));
  EXPECT_EQ(ResolvedSweepYaml(all).find("step_confidence"), std::string::npos);
  EXPECT_NE(ResolvedSweepYaml(sched).find("step_confidence: foresight_sched"), std::string::npos);
  RunSweep(all, Opts(root + "/all", 2));
  RunSweep(sched, Opts(root + "/sched", 2));
  std::map<std::string, EpisodeRecord> full;
  for (auto& r : ReadRunRecords(root + "/all")) full[EpisodeKey(r)] = r;
  const std::vector<EpisodeRecord> kept = ReadRunRecords(root + "/sched");
  ASSERT_EQ(kept.size(), full.size());
  int with_series = 0;
  for (EpisodeRecord r : kept) {
    EpisodeRecord ref = full.at(EpisodeKey(r));
    ASSERT_FALSE(ref.step_confidence.empty());
    if (r.method == "foresight_sched") {
      EXPECT_EQ(r.step_confidence, ref.step_confidence);
      ++with_series;
    } else {
      EXPECT_TRUE(r.step_confidence.empty()) << r.method;
    }
    r.step_confidence.clear();
    ref.step_confidence.clear();
    nlohmann::json a = ToJson(r), b = ToJson(ref);
    a.erase("wall_time_s");
    b.erase("wall_time_s");
    EXPECT_EQ(a, b);
  }
  EXPECT_GT(with_series, 0);
  try {
    LoadSweepConfig(
        testing::WriteFile(root + "/bad.yaml", std::string(kConfig) + "step_confidence: some\n"));
    FAIL() << "accepted step_confidence: some";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("step_confidence"), std::string::npos) << e.what();
  }
}

// A scripted policy whose "weights" are the file its `weights` key names: its fingerprint is
// that file's content, as pi05's is its checkpoint's files.
const bool kFileWeightedRegistered = [] {
  PolicyEntry scripted = FindPolicy("scripted");
  RegisterPolicy({"file_weighted", "test: scripted with a fingerprinted weights file",
                  scripted.needs_images, false,
                  [scripted](const YamlFields& f) {
                    YAML::Node rest(YAML::NodeType::Map);
                    return scripted.create(YamlFields(rest, f.file()));
                  },
                  [](const YamlFields& f) {
                    std::ifstream in(f.Get<std::string>("weights"));
                    std::stringstream text;
                    text << in.rdbuf();
                    return "w:" + text.str();
                  }});
  return true;
}();

// Resuming after the policy's files changed in place is refused (the records would mix two
// models); unchanged files resume as before.
TEST(SweepResume, ChangedWeightsAreRefused) {
  ASSERT_TRUE(kFileWeightedRegistered);
  const std::string root = testing::TempDir("weights");
  const std::string weights = testing::WriteFile(root + "/w.bin", "first");
  const std::string cfg_text = StrCat(
      "name: weights\nmax_policy_steps: 10\n"
      "policy: {name: file_weighted, config: {weights: ",
      weights,
      "}}\n"
      "suites: [libero_spatial]\ntasks: [0]\ninit_states: 1\nmethods: [sync, naive_async]\n"
      "latency_steps: [2]\n");
  const SweepConfig c = LoadSweepConfig(testing::WriteFile(root + "/c.yaml", cfg_text));
  SweepOptions o = Opts(root + "/run", 1);
  o.stop_after_episodes = 1;
  RunSweep(c, o);
  ASSERT_TRUE(std::filesystem::exists(root + "/run/policy_fingerprints.yaml"));

  o.stop_after_episodes = -1;
  testing::WriteFile(weights, "retrained");
  try {
    RunSweep(c, o);
    FAIL() << "resumed with changed weights";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("policy_fingerprints.yaml: policy's files changed"), std::string::npos) << m;
    EXPECT_NE(m.find("w:first"), std::string::npos) << m;
    EXPECT_NE(m.find("w:retrained"), std::string::npos) << m;
  }
  EXPECT_EQ(ReadRunRecords(root + "/run").size(), 1u);  // nothing appended

  testing::WriteFile(weights, "first");
  const SweepSummary done = RunSweep(c, o);
  EXPECT_TRUE(done.complete);
  EXPECT_EQ(done.already_done, 1);
}

// --rerun-changed: the records of the methods a changed checkpoint serves move to
// superseded/ (raw lines, nothing lost), the others stay byte for byte, those methods run
// again, and the new fingerprints are recorded.
TEST(SweepResume, RerunChangedSetsTheChangedMethodsAside) {
  ASSERT_TRUE(kFileWeightedRegistered);
  const std::string root = testing::TempDir("rerun");
  const std::string weights = testing::WriteFile(root + "/w.bin", "first");
  const SweepConfig c = LoadSweepConfig(testing::WriteFile(
      root + "/c.yaml",
      StrCat("name: rerun\nmax_policy_steps: 10\npolicy: {name: scripted}\n"
             "method_policies: {naive_async: {name: file_weighted, config: {weights: ",
             weights,
             "}}}\n"
             "suites: [libero_spatial]\ntasks: [0]\ninit_states: 2\n"
             "methods: [sync, naive_async]\nlatency_steps: [2]\n")));
  SweepOptions o = Opts(root + "/run", 1);
  ASSERT_TRUE(RunSweep(c, o).complete);
  const std::string log = root + "/run/episodes.jsonl";
  const std::multiset<std::string> before = Lines(root + "/run");
  std::vector<std::string> sync_lines;
  {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      if (line.find("\"method\":\"sync\"") != std::string::npos) sync_lines.push_back(line);
    }
  }
  ASSERT_EQ(sync_lines.size(), 2u);
  {
    std::ofstream f(log, std::ios::app);
    f << "{\"suite\": \"libero_spa";  // an interrupted write is dropped, not moved
  }

  testing::WriteFile(weights, "retrained");
  EXPECT_THROW(RunSweep(c, o), Error);  // refused by default
  o.rerun_changed = true;
  const SweepSummary s = RunSweep(c, o);
  EXPECT_EQ(s.rerun_methods, std::vector<std::string>{"naive_async"});
  EXPECT_EQ(s.superseded, 2);
  EXPECT_EQ(s.already_done, 2);
  EXPECT_EQ(s.ran, 2);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(Lines(root + "/run"), before);  // the scripted policy ignores its weights

  const EpisodeLog aside = ReadEpisodeLog(root + "/run/superseded/episodes.jsonl");
  ASSERT_EQ(aside.records.size(), 2u);
  for (const auto& r : aside.records) EXPECT_EQ(r.method, "naive_async");
  std::ifstream in(log);
  std::vector<std::string> head;
  for (std::string line; head.size() < 2 && std::getline(in, line);) head.push_back(line);
  EXPECT_EQ(head, sync_lines);  // kept records first, unchanged

  o.rerun_changed = false;  // the new fingerprints were recorded: a plain resume is accepted
  const SweepSummary again = RunSweep(c, o);
  EXPECT_EQ(again.ran, 0);
  EXPECT_TRUE(again.rerun_methods.empty());
}

// Batched workers run fixed groups of points: the records depend on the batch size, but not
// on the jobs or on an interruption; with a policy whose batched calls are its single calls,
// they equal the unbatched run's.
TEST(SweepResume, BatchedRunsFixedGroups) {
  ASSERT_TRUE(kBatchSensitiveRegistered);
  const std::string root = testing::TempDir("batched");
  const SweepConfig c = LoadSweepConfig(testing::WriteFile(root + "/c.yaml", kConfig));
  const size_t n = ExpandSweep(c).size();
  RunSweep(c, Opts(root + "/plain", 1));
  const SweepConfig c3 = LoadSweepConfig(root + "/c.yaml", {"batch=3"});
  SweepOptions o = Opts(root + "/batched", 2);
  o.stop_after_episodes = 4;
  EXPECT_EQ(RunSweep(c3, o).ran, 4);
  o.stop_after_episodes = -1;
  const SweepSummary s = RunSweep(c3, o);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.already_done + s.ran, static_cast<long long>(n));
  EXPECT_EQ(Lines(root + "/batched"), Lines(root + "/plain"));

  const SweepConfig sens =
      LoadSweepConfig(root + "/c.yaml", {"policy={name: batch_sensitive}", "batch=3"});
  RunSweep(sens, Opts(root + "/sens_b3_j1", 1));
  SweepOptions two = Opts(root + "/sens_b3_j2", 2);
  two.stop_after_episodes = 5;
  RunSweep(sens, two);
  two.stop_after_episodes = -1;
  EXPECT_TRUE(RunSweep(sens, two).complete);
  EXPECT_EQ(Lines(root + "/sens_b3_j2"), Lines(root + "/sens_b3_j1"));
  const SweepConfig sens1 = LoadSweepConfig(root + "/c.yaml", {"policy={name: batch_sensitive}"});
  RunSweep(sens1, Opts(root + "/sens_b1", 2));
  EXPECT_NE(Lines(root + "/sens_b1"), Lines(root + "/sens_b3_j1"));
  // A run directory keeps its batch size: resuming with another is a changed config.
  EXPECT_THROW(RunSweep(LoadSweepConfig(root + "/c.yaml", {"batch=2"}), o), Error);
  EXPECT_THROW(LoadSweepConfig(root + "/c.yaml", {"batch=0"}), Error);
}

// An interrupt (the CLI's SIGINT flag) starts no new unit but lets the one in flight finish and
// be recorded; run_info marks the invocation, and the resumed run equals an uninterrupted one.
TEST(SweepResume, InterruptFinishesTheWorkInFlight) {
  const std::string root = testing::TempDir("interrupt");
  testing::WriteFile(root + "/c.yaml", kConfig);
  const SweepConfig c3 = LoadSweepConfig(root + "/c.yaml", {"batch=3"});
  const auto groups = BatchGroups(ExpandSweep(c3), 3, Shard{});
  ASSERT_GT(groups.size(), 2u);
  RunSweep(c3, Opts(root + "/plain", 1));

  std::atomic<bool> flag{true};  // raised before the start: nothing runs
  SweepOptions o = Opts(root + "/run", 1);
  o.interrupt = &flag;
  const SweepSummary a = RunSweep(c3, o);
  EXPECT_EQ(a.ran, 0);
  EXPECT_TRUE(a.interrupted);
  flag = false;
  o.interrupt_after_episodes = 1;  // raised when the first group's first episode is recorded
  const SweepSummary b = RunSweep(c3, o);
  EXPECT_EQ(b.ran, static_cast<long long>(groups[0].size()));
  EXPECT_TRUE(b.interrupted);
  EXPECT_FALSE(b.complete);
  try {
    ThrowIfInterrupted(b, "rerun");
    ADD_FAILURE() << "an interrupted sweep did not throw";
  } catch (const Interrupted& e) {
    EXPECT_EQ(std::string(e.what()), StrCat("interrupted after ", groups[0].size(), " of ",
                                            b.total_points, " episodes (all recorded); rerun"));
  }
  o.interrupt_after_episodes = -1;
  const SweepSummary d = RunSweep(c3, o);
  EXPECT_TRUE(d.complete);
  EXPECT_FALSE(d.interrupted);
  EXPECT_NO_THROW(ThrowIfInterrupted(d, "rerun"));
  EXPECT_EQ(Lines(root + "/run"), Lines(root + "/plain"));

  std::ifstream info(root + "/run/run_info.jsonl");
  std::vector<bool> marked;
  for (std::string line; std::getline(info, line);) {
    marked.push_back(nlohmann::json::parse(line).value("interrupted", false));
  }
  EXPECT_EQ(marked, (std::vector<bool>{true, true, false}));
}

// --inits runs a sweep coarse-to-fine: ranges that cover every init state add up to the whole
// run, record for record, batched or not, and a range runs only the units that start in it.
TEST(SweepResume, InitRangesPartitionTheSweep) {
  ASSERT_TRUE(kBatchSensitiveRegistered);
  const std::string root = testing::TempDir("inits");
  const std::string cfg = testing::WriteFile(root + "/c.yaml", kConfig);
  for (const char* batch : {"batch=1", "batch=2"}) {
    const SweepConfig c =
        LoadSweepConfig(cfg, {"policy={name: batch_sensitive}", "init_states=4", batch});
    long long low = 0, high = 0;
    for (const auto& p : ExpandSweep(c)) ++(p.spec.init_index < 2 ? low : high);
    ASSERT_GT(low, 0);
    ASSERT_GT(high, 0);
    const std::string whole = root + "/whole_" + batch, parts = root + "/parts_" + batch;
    RunSweep(c, Opts(whole, 2));
    SweepOptions o = Opts(parts, 2);
    o.inits = ParseInitRange("0:2");
    const SweepSummary first = RunSweep(c, o);
    EXPECT_TRUE(first.complete);
    EXPECT_EQ(first.ran, low) << batch;
    for (const auto& r : ReadRunRecords(parts)) EXPECT_LT(r.init_index, 2) << batch;
    // the report of the half-filled run says how far it is
    const ReportOutputs half = WriteReport(parts);
    EXPECT_EQ(half.covered, low);
    EXPECT_EQ(half.expected, low + high);
    ASSERT_FALSE(half.warnings.empty());
    EXPECT_NE(half.warnings.back().find("partial run"), std::string::npos);
    o.inits = ParseInitRange("2:");
    EXPECT_EQ(RunSweep(c, o).ran, high) << batch;
    EXPECT_EQ(Lines(parts), Lines(whole)) << batch;
    EXPECT_EQ(WriteReport(parts).covered, low + high);
    // one block's report, written elsewhere: complete for that block, every task weighed alike
    ReportOptions block;
    block.plots = false;
    block.inits = ParseInitRange("0:2");
    block.out_dir = root + "/block_" + batch;
    const ReportOutputs b = WriteReport(parts, block);
    EXPECT_EQ(b.episodes, low);
    EXPECT_EQ(b.expected, low);
    EXPECT_EQ(b.covered, low);
    EXPECT_EQ(b.markdown, block.out_dir + "/report.md");
    EXPECT_TRUE(std::filesystem::exists(block.out_dir + "/table1.md"));
    block.inits = ParseInitRange("10:");  // no such init state: a clear error, nothing written
    block.out_dir = root + "/none_" + batch;
    EXPECT_THROW(WriteReport(parts, block), Error);
    EXPECT_FALSE(std::filesystem::exists(block.out_dir));
  }
  EXPECT_EQ(ParseInitRange("3:7").begin, 3);
  EXPECT_EQ(ParseInitRange("3:7").end, 7);
  EXPECT_TRUE(ParseInitRange("all").IsAll());
  EXPECT_TRUE(ParseInitRange("5:").Contains(1000));
  for (const char* text : {"all", "5:", "3:7"}) EXPECT_EQ(ParseInitRange(text).ToString(), text);
  for (const char* bad : {"4:4", "5:2", ":3", "-1:2", "a:b", "3", "1:2x"}) {
    try {
      ParseInitRange(bad);
      FAIL() << "accepted --inits " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

// A balanced report takes, per suite, the init states 0..K-1 whose every point is recorded, so
// a sweep filled unevenly across suites reports each suite on its own complete block.
TEST(SweepResume, BalancedReportTakesEachSuitesCompletePrefix) {
  const std::string root = testing::TempDir("balanced");
  const SweepConfig c = LoadSweepConfig(
      testing::WriteFile(root + "/c.yaml",
                         "name: balanced\nmax_policy_steps: 25\npolicy: {name: scripted}\n"
                         "suites: [libero_spatial, libero_object]\ntasks: [0]\ninit_states: 4\n"
                         "methods: [sync, naive_async]\nlatency_steps: [2]\n"));
  const std::string whole = root + "/whole";
  ASSERT_TRUE(RunSweep(c, Opts(whole, 2)).complete);
  // A run directory holding the records `keep` accepts, with the run's config.
  const auto subset = [&](const std::string& name, auto keep) {
    const std::string dir = root + "/" + name;
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(whole + "/config.resolved.yaml", dir + "/config.resolved.yaml");
    std::ifstream in(whole + "/episodes.jsonl");
    std::ofstream out(dir + "/episodes.jsonl");
    for (std::string line; std::getline(in, line);) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (keep(j["suite"].get<std::string>(), j["init_index"].get<int>(),
               j["method"].get<std::string>())) {
        out << line << "\n";
      }
    }
    return dir;
  };
  ReportOptions o;
  o.plots = false;
  o.balanced = true;
  o.out_dir = root + "/report";
  // spatial: init 1 missing (init 2 recorded past the gap); object: init 3 half recorded
  const std::string uneven =
      subset("uneven", [](const std::string& suite, int init, const std::string& method) {
        return suite == "libero_spatial" ? init != 1 : init < 3 || method == "sync";
      });
  const ReportOutputs r = WriteReport(uneven, o);
  EXPECT_EQ(r.prefix, (std::map<std::string, int>{{"libero_object", 3}, {"libero_spatial", 1}}));
  EXPECT_EQ(r.episodes, 2 * (1 + 3));  // two points (sync, naive_async at Delta 2) per init state
  EXPECT_EQ(r.expected, r.episodes);
  EXPECT_EQ(r.covered, r.expected);
  for (const auto& w : r.warnings) EXPECT_EQ(w.find("partial run"), std::string::npos) << w;
  std::ifstream md(r.markdown);
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("(libero_object 0:3, libero_spatial 0:1)"), std::string::npos) << text;

  // a suite whose init state 0 is incomplete is left out, and named
  const std::string no_spatial =
      subset("no_spatial", [](const std::string& suite, int init, const std::string& method) {
        return suite == "libero_object" || init > 0 || method == "sync";
      });
  const ReportOutputs n = WriteReport(no_spatial, o);
  EXPECT_EQ(n.prefix.at("libero_spatial"), 0);
  EXPECT_EQ(n.prefix.at("libero_object"), 4);
  EXPECT_EQ(n.episodes, 2 * 4);
  EXPECT_NE(n.table_markdown.find("libero_object"), std::string::npos);
  EXPECT_EQ(n.table_markdown.find("libero_spatial"), std::string::npos) << n.table_markdown;

  // a per-suite prefix and an init range do not combine; without the config there is no prefix
  ReportOptions both = o;
  both.inits = ParseInitRange("0:2");
  EXPECT_THROW(WriteReport(uneven, both), Error);
  std::filesystem::remove(uneven + "/config.resolved.yaml");
  try {
    WriteReport(uneven, o);
    ADD_FAILURE() << "a balanced report without config.resolved.yaml";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("config.resolved.yaml"), std::string::npos) << e.what();
  }
}

// results/full ships its records packed (episodes.jsonl.gz): report and compare read them as
// they are; a sweep refuses to resume there (packed records could be neither appended to nor
// superseded) and leaves the file alone.
TEST(SweepResume, PackedRecordsReportAsPlainOnesAndASweepRefusesThem) {
  const std::string root = testing::TempDir("packed");
  const SweepConfig c = LoadSweepConfig(
      testing::WriteFile(root + "/c.yaml",
                         "name: packed\nmax_policy_steps: 25\npolicy: {name: scripted}\n"
                         "suites: [libero_spatial]\ntasks: [0]\ninit_states: 2\n"
                         "methods: [sync, naive_async]\nlatency_steps: [2]\n"));
  const std::string plain = root + "/plain", packed = root + "/packed";
  ASSERT_TRUE(RunSweep(c, Opts(plain, 1)).complete);
  std::filesystem::create_directories(packed);
  std::filesystem::copy_file(plain + "/config.resolved.yaml", packed + "/config.resolved.yaml");
  std::filesystem::copy_file(plain + "/episodes.jsonl", packed + "/episodes.jsonl");
  ASSERT_EQ(std::system(("gzip -9 '" + packed + "/episodes.jsonl'").c_str()), 0);
  const std::string gz = packed + "/episodes.jsonl.gz";
  ASSERT_EQ(RunLogFiles(packed), std::vector<std::string>{gz});
  EXPECT_EQ(Lines(packed), Lines(plain));
  ReportOptions o;
  o.plots = false;
  o.out_dir = root + "/report_plain";
  const std::string plain_table = WriteReport(plain, o).table_markdown;
  o.out_dir = root + "/report_packed";
  EXPECT_EQ(WriteReport(packed, o).table_markdown, plain_table);

  const auto size = std::filesystem::file_size(gz);
  try {
    RunSweep(c, Opts(packed, 1));
    ADD_FAILURE() << "a sweep resumed over a packed log";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(gz), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gunzip"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::file_size(gz), size);
  EXPECT_FALSE(std::filesystem::exists(packed + "/episodes.jsonl"));
}

}  // namespace
}  // namespace foresight
