// Episode records: JSON round trip, resumable JSONL, Wilson intervals, Table-1 rendering.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bench/records/jsonl.h"
#include "bench/records/table.h"
#include "bench/records/wilson.h"
#include "core/error.h"
#include "tests/records/record_fixture.h"

namespace foresight {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("foresight_records_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(EpisodeRecord, JsonRoundTripKeepsEveryField) {
  EpisodeRecord r = Rec("libero_goal", "foresight_sched", 5, true, 3, -0.5);
  r.seed = 0xFFFFFFFFFFFFFFF0ULL;
  r.failure_reason = "";
  r.step_confidence = {-0.1, -0.25};
  r.vlm_call_steps = {0, 12};
  r.wall_time_s = 1.25;
  r.goal_atoms_final = {true, false};
  r.goal_atoms_first_step = {12, 40};
  const EpisodeRecord back = EpisodeRecordFromJson(ToJson(r), "t");
  EXPECT_EQ(back.goal_atoms_first_step, r.goal_atoms_first_step);
  EXPECT_EQ(ToJson(back), ToJson(r));
  EXPECT_EQ(EpisodeKey(back), EpisodeKey(r));
  EXPECT_EQ(*back.theta, -0.5);
  EXPECT_EQ(back.seed, r.seed);
  nlohmann::json bad = ToJson(r);
  bad["steps"] = "many";
  EXPECT_THROW(EpisodeRecordFromJson(bad, "t"), Error);
  bad.erase("steps");
  EXPECT_THROW(EpisodeRecordFromJson(bad, "t"), Error);
  // Records from before goal atoms were kept still read; mismatched atom lists do not.
  nlohmann::json old = ToJson(r);
  old.erase("goal_atoms_final");
  old.erase("goal_atoms_first_step");
  EXPECT_TRUE(EpisodeRecordFromJson(old, "t").goal_atoms_first_step.empty());
  nlohmann::json uneven = ToJson(r);
  uneven["goal_atoms_final"] = {true};
  EXPECT_THROW(EpisodeRecordFromJson(uneven, "t"), Error);
}

TEST(EpisodeRecord, FillFromStatsDerivesMsAndHz) {
  SchedulerStats s;
  s.vlm_calls = 3;
  s.expert_calls = 5;
  s.chunk_switches = 4;
  s.step_obs_age = {-1, 2, 3, 4, -1, 5, 6, 7, 8, 9};
  s.step_request_age = s.step_obs_age;
  s.step_confidence.assign(10, -0.2);
  RequestRecord full;
  full.issue_step = 0;
  RequestRecord expert;
  expert.issue_step = 4;
  expert.kind = RequestKind::kExpertOnly;
  s.requests = {full, expert};
  EpisodeRecord r;
  FillFromStats(s, 20.0, r);
  EXPECT_EQ(r.steps, 10);
  EXPECT_DOUBLE_EQ(r.reaction_steps, 5.5);
  EXPECT_DOUBLE_EQ(r.reaction_ms, 275.0);
  EXPECT_DOUBLE_EQ(r.effective_control_hz, 8.0);  // 4 chunks in 0.5 s
  EXPECT_DOUBLE_EQ(r.mean_confidence, -0.2);
  EXPECT_EQ(r.vlm_call_steps, (std::vector<std::int64_t>{0}));
}

TEST(Jsonl, ResumesAfterATruncatedLastLine) {
  const std::string path = TempPath("resume.jsonl");
  fs::remove(path);
  {
    EpisodeLogWriter w(path);
    w.Append(Rec("s", "rtc", 1, true, 0));
    w.Append(Rec("s", "rtc", 1, false, 1));
  }
  // simulate a crash in the middle of writing the third record
  const std::string third = ToJson(Rec("s", "rtc", 1, true, 2)).dump();
  {
    std::ofstream out(path, std::ios::app | std::ios::binary);
    out << third.substr(0, third.size() / 2);
  }
  EpisodeLog log = ReadEpisodeLog(path);
  EXPECT_TRUE(log.truncated_tail);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.completed.count(EpisodeKey(Rec("s", "rtc", 1, true, 1))), 1u);
  EXPECT_EQ(log.completed.count(EpisodeKey(Rec("s", "rtc", 1, true, 2))), 0u);
  // the resumed sweep appends the missing episode; the partial line is gone
  {
    EpisodeLogWriter w(path);
    w.Append(Rec("s", "rtc", 1, true, 2));
  }
  log = ReadEpisodeLog(path);
  EXPECT_FALSE(log.truncated_tail);
  ASSERT_EQ(log.records.size(), 3u);
  EXPECT_EQ(log.records[2].init_index, 2);
  // and equals an uninterrupted run byte for byte
  const std::string clean = TempPath("clean.jsonl");
  fs::remove(clean);
  {
    EpisodeLogWriter w(clean);
    for (int i = 0; i < 3; ++i) w.Append(Rec("s", "rtc", 1, i != 1, i));
  }
  EXPECT_EQ(Slurp(path), Slurp(clean));
}

TEST(Jsonl, ASecondWriterOfOneLogIsRefusedAndLeavesItIntact) {
  const std::string path = TempPath("locked.jsonl");
  fs::remove(path);
  {
    EpisodeLogWriter first(path);
    first.Append(Rec("s", "rtc", 1, true, 0));
    // The first writer is mid-line: a second one would have cut this off as a crash's leftover.
    const std::string partial = ToJson(Rec("s", "rtc", 1, true, 1)).dump().substr(0, 20);
    { std::ofstream(path, std::ios::app | std::ios::binary) << partial; }
    try {
      EpisodeLogWriter second(path);
      FAIL() << "a second writer opened a locked log";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("another process"), std::string::npos) << e.what();
    }
    EXPECT_EQ(Slurp(path), ToJson(Rec("s", "rtc", 1, true, 0)).dump() + "\n" + partial);
  }
  // Once the first is gone the log opens again (the lock died with it).
  EpisodeLogWriter again(path);
  again.Append(Rec("s", "rtc", 1, true, 1));
  EXPECT_EQ(ReadEpisodeLog(path).records.size(), 2u);
}

TEST(Jsonl, NonFiniteNumbersSurviveAsNull) {
  EpisodeRecord r = Rec("s", "foresight", 3, true);
  r.step_confidence = {std::nan(""), -0.5};
  r.mean_confidence = std::nan("");
  const EpisodeRecord back = EpisodeRecordFromJson(nlohmann::json::parse(ToJson(r).dump()), "t");
  EXPECT_TRUE(std::isnan(back.step_confidence[0]));
  EXPECT_EQ(back.step_confidence[1], -0.5);
  EXPECT_TRUE(std::isnan(back.mean_confidence));
}

TEST(Jsonl, WholeLastRecordWithoutNewlineIsKept) {
  const std::string path = TempPath("no_newline.jsonl");
  {
    std::ofstream out(path, std::ios::trunc | std::ios::binary);
    out << ToJson(Rec("s", "rtc", 1, true, 0)).dump();  // crash right before the newline
  }
  EpisodeLog log = ReadEpisodeLog(path);
  EXPECT_FALSE(log.truncated_tail);
  ASSERT_EQ(log.records.size(), 1u);
  {
    EpisodeLogWriter w(path);
    w.Append(Rec("s", "rtc", 1, true, 1));
  }
  log = ReadEpisodeLog(path);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[1].init_index, 1);
}

TEST(Jsonl, MissingFileIsEmptyCorruptMiddleLineIsAnError) {
  EXPECT_TRUE(ReadEpisodeLog(TempPath("does_not_exist.jsonl")).records.empty());
  const std::string path = TempPath("corrupt.jsonl");
  {
    std::ofstream out(path, std::ios::trunc);
    out << ToJson(Rec("s", "rtc", 1, true)).dump() << "\n{broken\n"
        << ToJson(Rec("s", "rtc", 2, true)).dump() << "\n";
  }
  try {
    ReadEpisodeLog(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt.jsonl:2"), std::string::npos) << e.what();
  }
  const std::string dup = TempPath("dup.jsonl");
  {
    std::ofstream out(dup, std::ios::trunc);
    const std::string line = ToJson(Rec("s", "rtc", 1, true)).dump();
    out << line << "\n" << line << "\n";
  }
  EXPECT_THROW(ReadEpisodeLog(dup), Error);
}

// gzip(1) writes the packed file, as scripts/full_sweep.sh does.
void Gzip(const std::string& path) {
  ASSERT_EQ(std::system(("gzip -f -9 '" + path + "'").c_str()), 0) << path;
}

TEST(Jsonl, PackedLogReadsAsThePlainOneAndADamagedOneNamesItsFile) {
  const std::string path = TempPath("packed.jsonl");
  {
    std::ofstream out(path, std::ios::trunc);
    for (int i = 0; i < 3; ++i) out << ToJson(Rec("s", "rtc", i, i != 1)).dump() << "\n";
  }
  const EpisodeLog plain = ReadEpisodeLog(path);
  Gzip(path);
  ASSERT_FALSE(fs::exists(path));
  const EpisodeLog packed = ReadEpisodeLog(path + ".gz");
  ASSERT_EQ(packed.records.size(), 3u);
  EXPECT_EQ(packed.completed, plain.completed);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(ToJson(packed.records[i]), ToJson(plain.records[i])) << i;
  }
  EXPECT_TRUE(ReadEpisodeLog(TempPath("absent.jsonl.gz")).records.empty());

  // A cut last line is an interrupted write in a plain log, damage in a packed one.
  const std::string cut = TempPath("cut.jsonl");
  { std::ofstream(cut, std::ios::trunc) << ToJson(Rec("s", "rtc", 1, true)).dump() << "\n{\"sui"; }
  EXPECT_TRUE(ReadEpisodeLog(cut).truncated_tail);
  Gzip(cut);
  try {
    ReadEpisodeLog(cut + ".gz");
    FAIL() << "a packed log with a cut last line was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.jsonl.gz:2"), std::string::npos) << e.what();
  }
  // Not gzip at all (a truncated download, a renamed file).
  const std::string bogus = TempPath("bogus.jsonl.gz");
  { std::ofstream(bogus, std::ios::trunc) << "\x1f\x8b\x08 not really"; }
  try {
    ReadEpisodeLog(bogus);
    FAIL() << "a broken gzip file was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bogus.jsonl.gz"), std::string::npos) << e.what();
  }
}

TEST(Wilson, KnownValues) {
  Interval i = WilsonInterval(8, 10);
  EXPECT_NEAR(i.low, 0.4902, 1e-4);
  EXPECT_NEAR(i.high, 0.9433, 1e-4);
  i = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(i.low, 0.0);
  EXPECT_NEAR(i.high, 0.2775, 1e-4);
  i = WilsonInterval(50, 50);
  EXPECT_NEAR(i.low, 0.9287, 1e-4);
  EXPECT_DOUBLE_EQ(i.high, 1.0);
  i = WilsonInterval(1, 2);
  EXPECT_NEAR(i.low, 0.0945, 1e-4);
  EXPECT_NEAR(i.high, 0.9055, 1e-4);
  i = WilsonInterval(0, 0);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 1.0);
  EXPECT_THROW(WilsonInterval(3, 2), Error);
}

std::vector<EpisodeRecord> SampleRecords() {
  std::vector<EpisodeRecord> v;
  for (int i = 0; i < 4; ++i) v.push_back(Rec("spatial", "sync", 0, i < 3, i));  // 75%
  for (int i = 0; i < 2; ++i) v.push_back(Rec("goal", "sync", 0, true, i));      // 100%
  for (const char* m : {"vlash", "rtc"}) {
    for (int d : {1, 5}) {
      for (int i = 0; i < 2; ++i) {
        v.push_back(Rec("spatial", m, d, std::string(m) == "rtc" || i == 0, i));
        v.push_back(Rec("goal", m, d, d == 1, i));
      }
    }
  }
  return v;
}

TEST(Table, MarkdownHasTable1Shape) {
  TableOptions opt;
  opt.methods = {"vlash", "rtc"};
  const std::string md = RenderTableMarkdown(SampleRecords(), opt);
  const std::string expected =
      "| Δ | spatial Sync | spatial VLASH | spatial RTC | goal Sync | goal VLASH | goal RTC |\n"
      "|---|---|---|---|---|---|---|\n"
      "| Sync | 75.0 (4) |  |  | 100.0 (2) |  |  |\n"
      "| 1 |  | 50.0 (2) | 100.0 (2) |  | 100.0 (2) | 100.0 (2) |\n"
      "| 5 |  | 50.0 (2) | 100.0 (2) |  | 0.0 (2) | 0.0 (2) |\n"
      "| Avg | 75.0 | 50.0 | 100.0 | 100.0 | 50.0 | 50.0 |\n"
      "\nSuccess rate in %; (n) = episodes per cell.\n";
  EXPECT_EQ(md, expected);
}

TEST(Table, SyncOnlyRunStillShowsItsRates) {
  std::vector<EpisodeRecord> v;
  for (int i = 0; i < 4; ++i) v.push_back(Rec("spatial", "sync", 0, i == 0, i));
  TableOptions opt;
  opt.methods = {"vlash", "rtc"};
  EXPECT_EQ(RenderTableMarkdown(v, opt),
            "| Δ | spatial Sync |\n|---|---|\n| Sync | 25.0 (4) |\n| Avg | 25.0 |\n"
            "\nSuccess rate in %; (n) = episodes per cell.\n");
}

TEST(Table, CsvRowsWithWilsonAndThetaColumns) {
  auto recs = SampleRecords();
  recs.push_back(Rec("goal", "foresight_sched", 1, true, 0, -0.5));
  recs.push_back(Rec("goal", "foresight_sched", 1, false, 0, -1.0));
  const std::string csv = RenderTableCsv(recs);
  EXPECT_EQ(csv.rfind("suite,method,latency_steps,episodes,successes,success_rate,", 0), 0u);
  EXPECT_NE(csv.find("spatial,sync,sync,4,3,0.750000,"), std::string::npos);
  EXPECT_NE(csv.find("goal,rtc,avg,4,2,0.500000,"), std::string::npos);
  EXPECT_NE(csv.find("goal,foresight_sched@theta=-0.5,1,1,1,1.000000,0.206549,1.000000"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("goal,foresight_sched@theta=-1,1,1,0,"), std::string::npos);
  const std::string md = RenderTableMarkdown(recs);
  EXPECT_NE(md.find("goal +Sched theta=-0.5"), std::string::npos) << md;
}

}  // namespace
}  // namespace foresight
