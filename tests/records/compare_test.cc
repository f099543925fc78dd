// The paired regression gate: McNemar's exact p-values, Holm's adjustment, pairing by episode
// key, the max-drop tolerance and the Markdown verdict.
#include "bench/records/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/error.h"

namespace foresight {
namespace {

EpisodeRecord Ep(const std::string& suite, const std::string& method, int init, bool success,
                 std::optional<double> theta = std::nullopt) {
  EpisodeRecord r;
  r.suite = suite;
  r.task = "task_a";
  r.init_index = init;
  r.method = method;
  r.latency_steps = 5;
  r.expert_latency_steps = 2;
  r.theta = theta;
  r.seed = 11;
  r.success = success;
  return r;
}

// n episodes of (suite, method), the first `successes` of them successful.
std::vector<EpisodeRecord> Episodes(const std::string& suite, const std::string& method, int n,
                                    int successes, int first_init = 0) {
  std::vector<EpisodeRecord> out;
  for (int i = 0; i < n; ++i) out.push_back(Ep(suite, method, first_init + i, i < successes));
  return out;
}

TEST(McNemar, ExactOneSidedValues) {
  EXPECT_DOUBLE_EQ(McNemarDropPValue(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(McNemarDropPValue(0, 7), 1.0);
  EXPECT_NEAR(McNemarDropPValue(5, 0), 1.0 / 32, 1e-12);
  // P(X >= 3 | n = 4) = (4 + 1) / 16
  EXPECT_NEAR(McNemarDropPValue(3, 1), 5.0 / 16, 1e-12);
  // symmetric case: P(X >= 1 | n = 2) = 3 / 4
  EXPECT_NEAR(McNemarDropPValue(1, 1), 0.75, 1e-12);
  // large n stays finite and sensible: 5,100 losses against 4,900 gains is about 2 sigma
  const double p = McNemarDropPValue(5100, 4900);
  EXPECT_GT(p, 0.015);
  EXPECT_LT(p, 0.03);
  EXPECT_THROW(McNemarDropPValue(-1, 2), Error);
}

TEST(ComparePaired, IdenticalRunsHaveNoRegression) {
  const auto base = Episodes("libero_spatial", "sync", 40, 20);
  const CompareResult r = ComparePaired(base, base);
  ASSERT_EQ(r.rows.size(), 1u);  // one suite: no pooled "all" row
  EXPECT_EQ(r.paired, 40);
  EXPECT_EQ(r.rows[0].lost, 0);
  EXPECT_EQ(r.rows[0].gained, 0);
  EXPECT_DOUBLE_EQ(r.rows[0].p_drop, 1.0);
  EXPECT_EQ(r.regressions, 0);
  EXPECT_NE(RenderCompareMarkdown(r, {}, "a", "b").find("result: no regression"),
            std::string::npos);
}

TEST(ComparePaired, TenLossesAndNoGainRegress) {
  const auto base = Episodes("libero_spatial", "sync", 40, 20);
  const auto cand = Episodes("libero_spatial", "sync", 40, 10);  // episodes 10-19 now fail
  const CompareResult r = ComparePaired(base, cand);
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0].lost, 10);
  EXPECT_EQ(r.rows[0].gained, 0);
  EXPECT_NEAR(r.rows[0].p_drop, std::pow(0.5, 10), 1e-12);
  EXPECT_TRUE(r.rows[0].regression);
  EXPECT_EQ(r.regressions, 1);
  const std::string md = RenderCompareMarkdown(r, {}, "base", "cand");
  EXPECT_NE(md.find("result: 1 regression (libero_spatial/sync)"), std::string::npos) << md;
  EXPECT_NE(md.find("| libero_spatial | sync | 40 | 50.0 | 25.0 | -25.0 | 10 | 0 |"),
            std::string::npos)
      << md;
}

TEST(ComparePaired, MaxDropToleratesASmallSignificantFall) {
  const auto base = Episodes("libero_spatial", "sync", 200, 100);
  const auto cand = Episodes("libero_spatial", "sync", 200, 90);  // -5 points, p = 2^-10
  CompareOptions o;
  EXPECT_EQ(ComparePaired(base, cand, o).regressions, 1);
  o.max_drop_points = 5.0;  // "more than 5 points" is needed
  EXPECT_EQ(ComparePaired(base, cand, o).regressions, 0);
}

TEST(ComparePaired, SwappedOutcomesAreNotARegression) {
  // Same success count, different episodes: 8 lost, 8 gained.
  const auto base = Episodes("libero_spatial", "rtc", 40, 20);
  std::vector<EpisodeRecord> cand = base;
  for (int i = 0; i < 8; ++i) cand[i].success = false;
  for (int i = 20; i < 28; ++i) cand[i].success = true;
  const CompareResult r = ComparePaired(base, cand);
  EXPECT_EQ(r.rows[0].lost, 8);
  EXPECT_EQ(r.rows[0].gained, 8);
  EXPECT_GT(r.rows[0].p_drop, 0.5);
  EXPECT_EQ(r.regressions, 0);
}

// 20 episodes of (suite, method) whose successes are inits [first, first + count).
std::vector<EpisodeRecord> Window(const std::string& suite, const std::string& method, int first,
                                  int count) {
  std::vector<EpisodeRecord> out;
  for (int i = 0; i < 20; ++i) out.push_back(Ep(suite, method, i, i >= first && i < first + count));
  return out;
}

TEST(ComparePaired, HolmAdjustsOverRowsAndPoolsSuites) {
  // Two suites x two methods, base successes on inits 0-9. The candidate swaps them to 5-14
  // (5 lost, 5 gained: no change, p = 0.62) except spatial/sync, which keeps only 0-1 (8 lost).
  std::vector<EpisodeRecord> base, cand;
  for (const char* suite : {"libero_spatial", "libero_object"}) {
    for (const char* method : {"sync", "vlash"}) {
      auto b = Window(suite, method, 0, 10);
      base.insert(base.end(), b.begin(), b.end());
      const bool worse = std::string(suite) == "libero_spatial" && std::string(method) == "sync";
      auto c = worse ? Window(suite, method, 0, 2) : Window(suite, method, 5, 10);
      cand.insert(cand.end(), c.begin(), c.end());
    }
  }
  const CompareResult r = ComparePaired(base, cand);
  ASSERT_EQ(r.rows.size(), 6u);  // 4 suite rows + "all" per method
  EXPECT_EQ(r.rows[0].suite, "libero_spatial");
  EXPECT_EQ(r.rows[0].method, "sync");
  EXPECT_EQ(r.rows[4].suite, "all");
  EXPECT_EQ(r.rows[4].method, "sync");
  EXPECT_EQ(r.rows[4].paired, 40);
  EXPECT_EQ(r.rows[4].lost, 13);
  EXPECT_EQ(r.rows[4].gained, 5);
  EXPECT_EQ(r.family, 6);  // every row has 8 or more discordant pairs: 0.5^8 < 0.05 / 6
  // spatial/sync: p = 1/256, the smallest, scaled by 6; all/sync: P(X >= 13 | 18) = 12616/2^18,
  // scaled by 5; the rest reach 1
  EXPECT_NEAR(r.rows[0].p_adjusted, 6.0 / 256, 1e-12);
  EXPECT_NEAR(r.rows[4].p_drop, 12616.0 / 262144, 1e-12);
  EXPECT_NEAR(r.rows[4].p_adjusted, 5 * 12616.0 / 262144, 1e-12);
  EXPECT_DOUBLE_EQ(r.rows[1].p_adjusted, 1.0);
  EXPECT_TRUE(r.rows[0].regression);
  EXPECT_EQ(r.regressions, 1);
  CompareOptions strict;
  strict.alpha = 0.01;  // 0.023 is not below it
  EXPECT_EQ(ComparePaired(base, cand, strict).regressions, 0);
}

// Two suites x two methods; only spatial/sync gets worse (6 losses: p = 1/64); the other rows
// are identical (no discordant pair).
void TwoSuitesSpatialSyncWorse(std::vector<EpisodeRecord>* base, std::vector<EpisodeRecord>* cand) {
  for (const char* suite : {"libero_spatial", "libero_object"}) {
    for (const char* method : {"sync", "vlash"}) {
      auto b = Episodes(suite, method, 20, 10);
      base->insert(base->end(), b.begin(), b.end());
      const bool worse = std::string(suite) == "libero_spatial" && std::string(method) == "sync";
      auto c = Episodes(suite, method, 20, worse ? 4 : 10);
      cand->insert(cand->end(), c.begin(), c.end());
    }
  }
}

TEST(ComparePaired, RowsThatCannotReachSignificanceLeaveTheFamily) {
  std::vector<EpisodeRecord> base, cand;
  TwoSuitesSpatialSyncWorse(&base, &cand);
  const CompareResult r = ComparePaired(base, cand);
  // Without discordant pairs the vlash rows can never fall significantly: Holm counts only the
  // two sync rows, so 1/64 is scaled by 2 (Holm over all six gave 6/64 and passed the fall).
  EXPECT_EQ(r.gated_rows, 6);
  EXPECT_EQ(r.family, 2);
  EXPECT_TRUE(r.rows[0].testable);
  EXPECT_FALSE(r.rows[1].testable);
  EXPECT_DOUBLE_EQ(r.rows[1].p_adjusted, 1.0);
  EXPECT_NEAR(r.rows[0].p_adjusted, 2.0 / 64, 1e-12);
  EXPECT_NEAR(r.rows[4].p_adjusted, 2.0 / 64, 1e-12);
  EXPECT_EQ(r.regressions, 2);
  const std::string md = RenderCompareMarkdown(r, CompareOptions{}, "a", "b");
  EXPECT_NE(md.find("over the 2 rows that could show a fall"), std::string::npos) << md;
  EXPECT_NE(md.find("| - | too few pairs |"), std::string::npos) << md;
  // Four losses of four pairs (p = 1/16) can never pass alpha = 0.05: the gate says it cannot fail.
  const CompareResult tiny =
      ComparePaired(Episodes("s", "sync", 4, 4), Episodes("s", "sync", 4, 0));
  EXPECT_EQ(tiny.family, 0);
  EXPECT_EQ(tiny.regressions, 0);
  EXPECT_NE(RenderCompareMarkdown(tiny, CompareOptions{}, "a", "b").find("this gate cannot fail"),
            std::string::npos);
}

TEST(ComparePaired, PooledGateTestsOnlyThePooledRows) {
  std::vector<EpisodeRecord> base, cand;
  TwoSuitesSpatialSyncWorse(&base, &cand);
  CompareOptions pooled;
  pooled.gate = CompareOptions::Gate::kPooled;
  const CompareResult r = ComparePaired(base, cand, pooled);
  ASSERT_EQ(r.rows.size(), 6u);
  EXPECT_EQ(r.gated_rows, 2);
  EXPECT_EQ(r.family, 1);  // all/vlash has no discordant pair
  EXPECT_TRUE(r.rows[4].gated);
  EXPECT_NEAR(r.rows[4].p_adjusted, 1.0 / 64, 1e-12);
  EXPECT_TRUE(r.rows[4].regression);
  // spatial/sync falls as much but is only shown
  EXPECT_FALSE(r.rows[0].gated);
  EXPECT_NEAR(r.rows[0].p_drop, 1.0 / 64, 1e-12);
  EXPECT_FALSE(r.rows[0].regression);
  EXPECT_EQ(r.regressions, 1);
  const std::string md = RenderCompareMarkdown(r, pooled, "a", "b");
  EXPECT_NE(md.find("Only the pooled rows are gated"), std::string::npos) << md;
  EXPECT_NE(md.find("| not gated |"), std::string::npos) << md;
  EXPECT_NE(md.find("result: 1 regression (all/sync)"), std::string::npos) << md;
  // a single suite has no pooled rows: its own rows are the gate
  const auto one = Episodes("libero_spatial", "sync", 20, 10);
  const auto worse = Episodes("libero_spatial", "sync", 20, 4);
  const CompareResult single = ComparePaired(one, worse, pooled);
  EXPECT_EQ(single.gated_rows, 1);
  EXPECT_EQ(single.regressions, 1);
}

TEST(ComparePaired, GateNamesParse) {
  EXPECT_EQ(ParseCompareGate("all", "--gate"), CompareOptions::Gate::kAll);
  EXPECT_EQ(ParseCompareGate("pooled", "--gate"), CompareOptions::Gate::kPooled);
  try {
    ParseCompareGate("suites", "--gate");
    FAIL() << "accepted 'suites'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--gate: expected all or pooled, got 'suites'"),
              std::string::npos)
        << e.what();
  }
}

TEST(ComparePaired, PairsByKeyAndCountsTheRest) {
  const auto base = Episodes("libero_spatial", "sync", 10, 5);                    // inits 0-9
  const auto cand = Episodes("libero_spatial", "sync", 10, 5, /*first_init=*/4);  // inits 4-13
  const CompareResult r = ComparePaired(base, cand);
  EXPECT_EQ(r.paired, 6);
  EXPECT_EQ(r.base_only, 4);
  EXPECT_EQ(r.candidate_only, 4);
  // theta is part of the key and of the row: two thresholds are two rows
  std::vector<EpisodeRecord> ab = {Ep("s", "foresight_sched", 0, true, -1.0),
                                   Ep("s", "foresight_sched", 0, true, -2.0)};
  EXPECT_EQ(ComparePaired(ab, ab).rows.size(), 2u);
}

TEST(ComparePaired, RejectsDisjointRunsDuplicatesAndBadOptions) {
  const auto base = Episodes("libero_spatial", "sync", 4, 2);
  const auto other = Episodes("libero_spatial", "sync", 4, 2, /*first_init=*/10);
  EXPECT_THROW(ComparePaired(base, other), Error);
  std::vector<EpisodeRecord> dup = base;
  dup.push_back(base[0]);
  EXPECT_THROW(ComparePaired(dup, base), Error);
  CompareOptions bad;
  bad.alpha = 0.0;
  EXPECT_THROW(ComparePaired(base, base, bad), Error);
  bad.alpha = 0.05;
  bad.max_drop_points = -1;
  EXPECT_THROW(ComparePaired(base, base, bad), Error);
}

}  // namespace
}  // namespace foresight
