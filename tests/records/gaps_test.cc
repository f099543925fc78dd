// Paired gaps within a run: the differences pair on (task, init state), sync pairs with every
// Delta, the Avg row needs every Delta of a pair, and the verdict reads the margin.
#include "bench/records/gaps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "tests/records/record_fixture.h"

namespace foresight {
namespace {

EpisodeRecord Ep(const std::string& suite, const std::string& method, int init, int delta,
                 bool success, std::optional<double> theta = std::nullopt) {
  return Rec(suite, method, delta, success, init, theta);
}

// One suite: init states 0-3; sync 1110; +sched at Delta 1 1010, at Delta 2 1110; VLASH at
// Delta 1 0010, at Delta 2 1100.
void AddSuite(const std::string& suite, std::vector<EpisodeRecord>& out) {
  const bool sync[] = {1, 1, 1, 0}, s1[] = {1, 0, 1, 0}, s2[] = {1, 1, 1, 0};
  const bool v1[] = {0, 0, 1, 0}, v2[] = {1, 1, 0, 0};
  for (int i = 0; i < 4; ++i) {
    out.push_back(Ep(suite, "sync", i, 0, sync[i]));
    out.push_back(Ep(suite, "foresight_sched", i, 1, s1[i]));
    out.push_back(Ep(suite, "foresight_sched", i, 2, s2[i]));
    out.push_back(Ep(suite, "vlash", i, 1, v1[i]));
    out.push_back(Ep(suite, "vlash", i, 2, v2[i]));
  }
}

const Gap& Find(const std::vector<Gap>& gaps, const std::string& suite, const std::string& ref,
                int delta) {
  for (const auto& g : gaps) {
    if (g.suite == suite && g.reference == ref && g.delta == delta) return g;
  }
  ADD_FAILURE() << "no gap " << suite << " " << ref << " " << delta;
  static const Gap none;
  return none;
}

TEST(PairedGaps, PairsOnTaskAndInitState) {
  std::vector<EpisodeRecord> recs;
  AddSuite("suite_a", recs);
  // a theta-ablation record is its own column, not the method's
  recs.push_back(Ep("suite_a", "foresight_sched", 0, 1, false, -2.0));
  const std::vector<Gap> gaps = PairedGaps(recs);
  ASSERT_EQ(gaps.size(), 6u);  // sync and vlash (rtc has no records) x Delta 1, 2, Avg
  const double z = 1.959963984540054;

  // sync pairs with every Delta: differences 0, -100, 0, 0 at Delta 1
  const Gap& s1 = Find(gaps, "suite_a", "sync", 1);
  EXPECT_EQ(s1.pairs, 4);
  EXPECT_DOUBLE_EQ(s1.method_rate, 50.0);
  EXPECT_DOUBLE_EQ(s1.diff, -25.0);
  EXPECT_NEAR(s1.high - s1.diff, z * 25.0, 1e-9);  // sd 50 over 4 pairs
  const Gap& s2 = Find(gaps, "suite_a", "sync", 2);
  EXPECT_DOUBLE_EQ(s2.diff, 0.0);
  EXPECT_DOUBLE_EQ(s2.low, 0.0);  // identical outcomes: no spread
  // Avg pairs the per-(task, init) means over Delta: 0, -50, 0, 0
  const Gap& sa = Find(gaps, "suite_a", "sync", -1);
  EXPECT_DOUBLE_EQ(sa.diff, -12.5);
  EXPECT_NEAR(sa.high - sa.diff, z * 12.5, 1e-9);
  // VLASH pairs Delta with Delta
  EXPECT_DOUBLE_EQ(Find(gaps, "suite_a", "vlash", 1).diff, 25.0);
  EXPECT_DOUBLE_EQ(Find(gaps, "suite_a", "vlash", 2).diff, 25.0);
  EXPECT_DOUBLE_EQ(Find(gaps, "suite_a", "vlash", -1).diff, 25.0);

  const std::string md = RenderGapsMarkdown(gaps);
  EXPECT_NE(md.find("within 2 points of sync at 1 of 2 Δ (2)"), std::string::npos) << md;
  EXPECT_NE(md.find("ahead of vlash on the Δ average: yes (interval spans 0)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1 | 50.0 | -25.0 ["), std::string::npos) << md;
  const std::string csv = RenderGapsCsv(gaps);
  EXPECT_EQ(csv.rfind("suite,reference,latency_steps,pairs,method_rate,diff_points,low,high\n", 0),
            0u);
  EXPECT_NE(csv.find("suite_a,sync,avg,4,62.5000,-12.5000,"), std::string::npos) << csv;
}

TEST(PairedGaps, MeanOfSuitesAndMissingDelta) {
  std::vector<EpisodeRecord> recs;
  AddSuite("suite_a", recs);
  AddSuite("suite_b", recs);
  // init state 4 of suite_b has +sched at Delta 1 only: in that row, not in the Avg
  recs.push_back(Ep("suite_b", "sync", 4, 0, true));
  recs.push_back(Ep("suite_b", "foresight_sched", 4, 1, true));
  const std::vector<Gap> gaps = PairedGaps(recs);
  EXPECT_EQ(Find(gaps, "suite_b", "sync", 1).pairs, 5);
  EXPECT_EQ(Find(gaps, "suite_b", "sync", -1).pairs, 4);
  // no Delta-1 VLASH episode at init 4: that pair is left out, not counted as a failure
  EXPECT_EQ(Find(gaps, "suite_b", "vlash", 1).pairs, 4);
  const Gap& m = Find(gaps, "mean", "sync", -1);
  EXPECT_DOUBLE_EQ(m.diff, -12.5);
  EXPECT_EQ(m.pairs, 8);
  // two independent suites with the same standard error: it shrinks by sqrt(2)
  const Gap& a = Find(gaps, "suite_a", "sync", -1);
  EXPECT_NEAR(m.high - m.diff, (a.high - a.diff) / std::sqrt(2.0), 1e-9);
  EXPECT_NE(RenderGapsMarkdown(gaps).find("### Mean of the suites"), std::string::npos);
  // a method with no episodes: nothing
  GapOptions other;
  other.method = "rtc";
  EXPECT_TRUE(PairedGaps(recs, other).empty());
  EXPECT_TRUE(RenderGapsMarkdown({}).empty());
}

}  // namespace
}  // namespace foresight
