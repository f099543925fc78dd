// PolicyBatcher: members take turns, waiting calls of one kind on one policy share a batch,
// every member gets its own result, batches are the same on every run, and errors reach the
// members whose calls failed.
#include "bench/runner/policy_batcher.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"

namespace foresight {
namespace {

class TagPrefix : public PrefixState {
 public:
  explicit TagPrefix(double v) : value(v) {}
  double value;
};

// Answers from its inputs alone and logs every batch it is asked for.
class LoggingPolicy : public Policy {
 public:
  PolicyCapabilities capabilities() const override {
    PolicyCapabilities c;
    c.future_correction = true;
    return c;
  }
  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override {
    singles++;
    return std::make_unique<TagPrefix>(obs.proprio[0] + static_cast<double>(prompt.size()));
  }
  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override {
    singles++;
    if (request.num_steps == 99) throw Error("bad steps");
    Action a = NoOpAction();
    a[0] = dynamic_cast<const TagPrefix&>(prefix).value + static_cast<double>(request.noise_seed);
    return ActionChunk(2, a);
  }
  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio&,
                                 const ActionChunk& committed) override {
    singles++;
    FuturePrediction p;
    p.confidence =
        dynamic_cast<const TagPrefix&>(prefix).value * 10 + static_cast<double>(committed.size());
    return p;
  }
  std::vector<std::unique_ptr<PrefixState>> EncodePrefixBatch(
      const std::vector<const Observation*>& obs,
      const std::vector<std::string>& prompts) override {
    log.push_back("E" + std::to_string(obs.size()));
    return Policy::EncodePrefixBatch(obs, prompts);
  }
  std::vector<ActionChunk> DenoiseBatch(const std::vector<const PrefixState*>& p,
                                        const std::vector<DenoiseRequest>& r) override {
    log.push_back("D" + std::to_string(p.size()));
    return Policy::DenoiseBatch(p, r);
  }
  std::vector<FuturePrediction> PredictFutureBatch(const std::vector<const PrefixState*>& p,
                                                   const std::vector<Proprio>& q,
                                                   const std::vector<ActionChunk>& c) override {
    log.push_back("F" + std::to_string(p.size()));
    return Policy::PredictFutureBatch(p, q, c);
  }
  std::vector<std::string> log;
  int singles = 0;
};

// Member m makes `rounds[m]` rounds of EncodePrefix + Denoise (+ PredictFuture on odd members).
std::map<int, std::vector<double>> RunMembers(PolicyBatcher& b, Policy& target,
                                              const std::vector<int>& rounds) {
  std::map<int, std::vector<double>> got;
  b.RunOnce([&](int m) {
    auto policy = b.Wrap(m, target);
    for (int r = 0; r < rounds[m]; ++r) {
      Observation obs;
      obs.proprio[0] = 100.0 * m + r;
      auto prefix = policy->EncodePrefix(obs, "ab");
      DenoiseRequest req;
      req.noise_seed = static_cast<std::uint64_t>(m);
      got[m].push_back(policy->Denoise(*prefix, req)[0][0]);
      if (m % 2 == 1)
        got[m].push_back(policy->PredictFuture(*prefix, {}, ActionChunk(3)).confidence);
    }
  });
  return got;
}

TEST(PolicyBatcher, BatchesTheCallsOfAllWaitingMembers) {
  LoggingPolicy target;
  PolicyBatcher b(3);
  auto got = RunMembers(b, target, {2, 2, 1});
  // Each member's results are those of the single calls.
  EXPECT_EQ(got[0], (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(got[1], (std::vector<double>{103.0, 1023.0, 104.0, 1033.0}));
  EXPECT_EQ(got[2], (std::vector<double>{204.0}));
  // Round 1: all three encode, then all three denoise, then member 1 alone predicts; round 2
  // without member 2. Member 0 encodes round 2 while member 1 still waits on its prediction,
  // so kinds split into separate batches.
  EXPECT_EQ(target.log, (std::vector<std::string>{"E3", "D3", "E1", "F1", "D1", "E1", "D1", "F1"}));
  EXPECT_EQ(b.counters().max_batch, 3);
  EXPECT_EQ(b.counters().requests, target.singles);
}

TEST(PolicyBatcher, SameBatchesOnEveryRun) {
  std::vector<std::string> first;
  for (int run = 0; run < 5; ++run) {
    LoggingPolicy target;
    PolicyBatcher b(4);
    RunMembers(b, target, {3, 1, 2, 3});
    if (run == 0) first = target.log;
    EXPECT_EQ(target.log, first) << "run " << run;
  }
}

TEST(PolicyBatcher, DifferentPoliciesNeverShareABatch) {
  LoggingPolicy a, c;
  PolicyBatcher b(2);
  b.RunOnce([&](int m) {
    auto policy = b.Wrap(m, m == 0 ? static_cast<Policy&>(a) : static_cast<Policy&>(c));
    policy->EncodePrefix(Observation{}, "x");
  });
  EXPECT_EQ(a.log, std::vector<std::string>{"E1"});
  EXPECT_EQ(c.log, std::vector<std::string>{"E1"});
}

TEST(PolicyBatcher, ErrorsReachTheirMembersAndRunRethrows) {
  LoggingPolicy target;
  PolicyBatcher b(3);
  std::vector<std::string> seen(3);
  b.RunOnce([&](int m) {
    auto policy = b.Wrap(m, target);
    auto prefix = policy->EncodePrefix(Observation{}, "x");
    DenoiseRequest req;
    req.num_steps = m == 1 ? 99 : 10;
    try {
      policy->Denoise(*prefix, req);
      seen[m] = "ok";
    } catch (const Error& e) {
      seen[m] = e.what();
    }
  });
  // The batch fails as a whole (a batched forward cannot fail for one row alone).
  for (const auto& s : seen) EXPECT_NE(s.find("bad steps"), std::string::npos) << s;

  PolicyBatcher b2(2);
  EXPECT_THROW(b2.RunOnce([&](int m) {
    auto policy = b2.Wrap(m, target);
    policy->EncodePrefix(Observation{}, "x");
    if (m == 1) throw std::runtime_error("member failed");
  }),
               std::runtime_error);
}

TEST(PolicyBatcher, RoundsKeepTheirThreadsAndStartTogether) {
  LoggingPolicy target;
  PolicyBatcher b(3);
  int rounds = 0;
  std::vector<std::thread::id> ids(3);
  std::vector<int> runs(3, 0);
  bool same_threads = true;
  b.Run([&] { return ++rounds <= 3; },
        [&](int m) {
          if (runs[m]++ == 0) ids[m] = std::this_thread::get_id();
          same_threads = same_threads && ids[m] == std::this_thread::get_id();
          auto policy = b.Wrap(m, target);
          // Member 0 makes two calls a round, the others one: the round waits for member 0.
          for (int k = 0; k < (m == 0 ? 2 : 1); ++k) policy->EncodePrefix(Observation{}, "x");
        });
  EXPECT_EQ(rounds, 4);
  EXPECT_EQ(runs, (std::vector<int>{3, 3, 3}));
  EXPECT_TRUE(same_threads);
  // Every round starts with all three members: E3 then member 0 alone.
  EXPECT_EQ(target.log, (std::vector<std::string>{"E3", "E1", "E3", "E1", "E3", "E1"}));
  // next_round returning false at once runs nothing.
  PolicyBatcher idle(2);
  int bodies = 0;
  idle.Run([] { return false; }, [&](int) { ++bodies; });
  EXPECT_EQ(bodies, 0);
}

TEST(PolicyBatcher, RejectsBadMemberCounts) {
  EXPECT_THROW(PolicyBatcher(0), Error);
  LoggingPolicy target;
  PolicyBatcher b(2);
  EXPECT_THROW(b.Wrap(2, target), Error);
}

}  // namespace
}  // namespace foresight
