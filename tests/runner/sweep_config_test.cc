// Sweep configs: expansion, shards, overrides, the resolved round trip and bad-config errors.
#include "bench/sweep/sweep_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/paths.h"
#include "tests/runner/test_util.h"

namespace foresight {
namespace {

std::string ErrorOf(const std::string& yaml) {
  const std::string dir = testing::TempDir("cfg");
  const std::string path = testing::WriteFile(dir + "/bad.yaml", yaml);
  try {
    LoadSweepConfig(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kBase =
    "name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\ntasks: [0]\n"
    "init_states: 2\nmethods: [sync, rtc]\nlatency_steps: [1, 5]\n";

// The default sweep names the pi05 policy, which only the app registers (it needs libtorch):
// the expansion tests swap in the scripted one; tests/train/shipped_checkpoints_test.cc loads
// the checkpoints themselves.
const std::vector<std::string> kScriptedPolicy = {"policy={name: scripted}", "method_policies={}"};

TEST(SweepConfig, DefaultExpandsToTheProduct) {
  const SweepConfig c = LoadSweepConfig(RepoPath("configs/sweeps/default.yaml"), kScriptedPolicy);
  const auto points = ExpandSweep(c);
  // 4 suites x 2 tasks x 2 inits x (sync once + 5 methods x 3 Delta) + theta ablation
  // (1 suite x 2 tasks x 2 inits x 4 thetas other than the main -1.0; foresight at Delta 5 is
  // already in the main product)
  EXPECT_EQ(points.size(), 4u * 2 * 2 * 16 + 2 * 2 * 4);
  std::set<std::string> keys;
  for (const auto& p : points) EXPECT_TRUE(keys.insert(PointKey(p)).second) << PointKey(p);
  // ordered by start so scenes are reused
  for (size_t i = 1; i < points.size(); ++i) {
    if (points[i].spec.task_id == points[i - 1].spec.task_id) {
      EXPECT_GE(points[i].spec.init_index, points[i - 1].spec.init_index);
    }
  }
}

TEST(SweepConfig, FullHasTheWholeTable) {
  const SweepConfig c = LoadSweepConfig(RepoPath("configs/sweeps/full.yaml"), kScriptedPolicy);
  EXPECT_EQ(c.latency_steps.size(), 9u);
  EXPECT_EQ(c.init_states.size(), 20u);
  const auto points = ExpandSweep(c);
  EXPECT_EQ(points.size(), 40u * 20 * (1 + 5 * 9) + 10 * 20 * 8);
}

TEST(SweepConfig, ShardsPartitionTheProductExactlyOnce) {
  const auto points =
      ExpandSweep(LoadSweepConfig(RepoPath("configs/sweeps/default.yaml"), kScriptedPolicy));
  for (int n : {1, 3, 7}) {
    std::multiset<std::string> seen;
    for (int i = 0; i < n; ++i) {
      for (const auto& p :
           ShardPoints(points, ParseShard(std::to_string(i) + "/" + std::to_string(n)))) {
        seen.insert(PointKey(p));
      }
    }
    ASSERT_EQ(seen.size(), points.size());
    for (const auto& p : points) EXPECT_EQ(seen.count(PointKey(p)), 1u);
  }
  EXPECT_THROW(ParseShard("3/3"), Error);
  EXPECT_THROW(ParseShard("1"), Error);
  EXPECT_THROW(ParseShard("a/2"), Error);
  EXPECT_THROW(ParseShard("-1/2"), Error);
}

// Batch groups: the same members as cutting the kind-sorted points into runs of `batch` (the
// records depend on that), every point once over the shards, and within a shard the kinds
// interleaved, so a run cut short has reached every method.
TEST(SweepConfig, BatchGroupsKeepTheirMembersAndInterleaveKinds) {
  const auto points =
      ExpandSweep(LoadSweepConfig(RepoPath("configs/sweeps/default.yaml"), kScriptedPolicy));
  auto kind = [](const SweepPoint& p) {
    return StrCat(p.spec.method, "|", p.spec.latency.latency_steps, "|",
                  p.spec.latency.expert_latency_steps, "|", p.spec.theta.value_or(0.0),
                  p.spec.theta ? "t" : "");
  };
  std::vector<SweepPoint> sorted = points;
  std::stable_sort(sorted.begin(), sorted.end(), [&](const SweepPoint& a, const SweepPoint& b) {
    const EpisodeSpec &x = a.spec, &y = b.spec;
    return std::make_tuple(x.method, x.latency.latency_steps, x.latency.expert_latency_steps,
                           x.theta.has_value(), x.theta.value_or(0.0)) <
           std::make_tuple(y.method, y.latency.latency_steps, y.latency.expert_latency_steps,
                           y.theta.has_value(), y.theta.value_or(0.0));
  });
  const int batch = 4;
  std::set<std::string> expected;  // each group as its members' keys
  for (size_t i = 0; i < sorted.size(); i += batch) {
    std::string g;
    for (size_t j = i; j < std::min(sorted.size(), i + batch); ++j) g += PointKey(sorted[j]) + ";";
    expected.insert(g);
  }
  for (int n : {1, 3}) {
    std::set<std::string> got;
    for (int i = 0; i < n; ++i) {
      const auto groups = BatchGroups(points, batch, ParseShard(StrCat(i, "/", n)));
      std::set<std::string> kinds_seen;
      size_t first_repeat = groups.size();
      for (size_t g = 0; g < groups.size(); ++g) {
        std::string members;
        for (const auto& p : groups[g]) members += PointKey(p) + ";";
        EXPECT_TRUE(got.insert(members).second) << "group twice: " << members;
        if (!kinds_seen.insert(kind(groups[g].front())).second && first_repeat == groups.size()) {
          first_repeat = g;
        }
      }
      // No kind runs a second group before every kind of this shard has run its first.
      EXPECT_EQ(first_repeat, std::min(groups.size(), kinds_seen.size())) << n << " " << i;
    }
    EXPECT_EQ(got, expected) << n << " shards";
  }
}

TEST(SweepConfig, OverridesAndResolvedRoundTrip) {
  const std::string dir = testing::TempDir("rt");
  const std::string path = testing::WriteFile(dir + "/c.yaml", kBase);
  const SweepConfig c = LoadSweepConfig(path, {"latency_steps=[2,3,4]", "theta=-0.25"});
  EXPECT_EQ(c.latency_steps, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(c.theta, -0.25);
  const std::string resolved = testing::WriteFile(dir + "/r.yaml", ResolvedSweepYaml(c));
  const SweepConfig again = LoadSweepConfig(resolved);
  EXPECT_EQ(ResolvedSweepYaml(again), ResolvedSweepYaml(c));
  EXPECT_EQ(ExpandSweep(again).size(), ExpandSweep(c).size());
  EXPECT_EQ(ExpandSweep(c).size(), 2u * (1 + 3));
}

TEST(SweepConfig, DeviceProfileGivesDelta) {
  const std::string dir = testing::TempDir("dev");
  const std::string path = testing::WriteFile(
      dir + "/c.yaml",
      "name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\ntasks: [0]\n"
      "init_states: 1\nmethods: [foresight]\ndevice: {profile: configs/devices/a6000.yaml}\n");
  const SweepConfig c = LoadSweepConfig(path);
  EXPECT_EQ(c.latency_steps, (std::vector<int>{3}));  // ceil(128.2 ms * 20 Hz)
  EXPECT_EQ(c.expert_latency_steps, 2);               // ceil(50.2 ms * 20 Hz)
}

TEST(SweepConfig, BadConfigsNameFileLineAndField) {
  struct Case {
    std::string yaml, must_contain;
  };
  const std::string b = kBase;
  const std::vector<Case> cases = {
      {b + "lantency_steps: [1]\n", "lantency_steps"},
      {"name: t\npolicy: {name: nope}\nsuites: [libero_spatial]\ntasks: [0]\ninit_states: 1\n"
       "methods: [sync]\nlatency_steps: [1]\n",
       "unknown policy 'nope'"},
      {"name: t\npolicy: {name: scripted}\nsuites: [libero_spatal]\ntasks: [0]\n"
       "init_states: 1\nmethods: [sync]\nlatency_steps: [1]\n",
       "bad.yaml:3"},
      {"name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\ntasks: [0]\n"
       "init_states: 1\nmethods: [sync, rtcc]\nlatency_steps: [1]\n",
       "rtcc"},
      {"name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\ntasks: [0]\n"
       "init_states: 1\nmethods: [sync]\nlatency_steps: [x]\n",
       "bad.yaml:7"},
      {"name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\ntasks: [42]\n"
       "init_states: 1\nmethods: [sync]\nlatency_steps: [1]\n",
       "task index 42"},
      {"name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\ntasks: [0]\n"
       "init_states: 0\nmethods: [sync]\nlatency_steps: [1]\n",
       "init_states"},
      {b + "schedulers: {vlash: {exec_horizon: 3}}\n", "not in methods"},
      {b + "theta_ablation: {thetas: [-0.1]}\n", "theta_ablation.latency_steps"},
  };
  for (const auto& c : cases) {
    const std::string msg = ErrorOf(c.yaml);
    EXPECT_NE(msg.find(c.must_contain), std::string::npos) << "yaml:\n"
                                                           << c.yaml << "\nerror: " << msg;
  }
  // combinations a scheduler rejects fail before any episode runs
  const std::string dir = testing::TempDir("val");
  const SweepConfig c = LoadSweepConfig(testing::WriteFile(
      dir + "/c.yaml",
      "name: t\npolicy: {name: scripted}\nsuites: [libero_spatial]\n"
      "tasks: [0]\ninit_states: 1\nmethods: [naive_async]\nlatency_steps: [12]\n"));
  try {
    ValidateSweep(c, ExpandSweep(c));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("naive_async"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("12"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foresight
