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

TEST(ComparePaired, HolmAdjustsOverRowsAndPoolsSuites) {
  // Two suites x two methods; only spatial/sync gets worse (6 losses: p = 1/64).
  std::vector<EpisodeRecord> base, cand;
  for (const char* suite : {"libero_spatial", "libero_object"}) {
    for (const char* method : {"sync", "vlash"}) {
      auto b = Episodes(suite, method, 20, 10);
      base.insert(base.end(), b.begin(), b.end());
      const bool worse = std::string(suite) == "libero_spatial" && std::string(method) == "sync";
      auto c = Episodes(suite, method, 20, worse ? 4 : 10);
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
  EXPECT_EQ(r.rows[4].lost, 6);
  // Both sync rows have p = 1/64; the other four have p = 1. Holm: the two smallest are
  // scaled by 6 and 5, then made monotone, so both become 6/64.
  EXPECT_NEAR(r.rows[0].p_adjusted, 6.0 / 64, 1e-12);
  EXPECT_NEAR(r.rows[4].p_adjusted, 6.0 / 64, 1e-12);
  EXPECT_DOUBLE_EQ(r.rows[1].p_adjusted, 1.0);
  EXPECT_EQ(r.regressions, 0);  // 0.094 > 0.05: not significant after six tests
  CompareOptions loose;
  loose.alpha = 0.1;
  EXPECT_EQ(ComparePaired(base, cand, loose).regressions, 2);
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
