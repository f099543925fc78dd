// PolicyBatcher: batches the policy calls of parallel environments.
//
// One sweep worker runs `members` episodes at once, one per member thread, in rounds. The
// members take turns (exactly one runs at any time, so a worker still uses one core): a member
// runs until its scheduler calls the policy, then hands the turn to the next member. When
// every member still in the round is waiting on a policy call, the waiting calls run as
// batches: calls of the same kind (EncodePrefix, Denoise, PredictFuture) on the same Policy
// instance share one Policy::*Batch call. Every member then continues with its own result. A
// round ends when every member's body has returned; the next starts with all members.
//
// Deterministic: turns go round-robin in member order and a batch forms only when all members
// of the round wait, so which calls share a batch depends on the round's episodes alone, never
// on thread timing. A batched forward may round differently from single calls, so a caller
// that wants reproducible results must give every round the same episodes (bench/sweep does:
// fixed groups of `batch` points). Only the Policy interface is used (no torch, no MuJoCo).
#ifndef FORESIGHT_BENCH_RUNNER_POLICY_BATCHER_H_
#define FORESIGHT_BENCH_RUNNER_POLICY_BATCHER_H_

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "policy/policy.h"

namespace foresight {

// Counters for throughput accounting and tests.
struct BatcherCounters {
  std::int64_t rounds = 0;         // times all live members waited and their calls ran
  std::int64_t batched_calls = 0;  // Policy::*Batch calls made
  std::int64_t requests = 0;       // single calls served (sum of batch sizes)
  int max_batch = 0;               // largest batch served
};

class PolicyBatcher {
 public:
  explicit PolicyBatcher(int members);
  ~PolicyBatcher();
  PolicyBatcher(const PolicyBatcher&) = delete;
  PolicyBatcher& operator=(const PolicyBatcher&) = delete;

  int members() const { return static_cast<int>(members_.size()); }

  // A Policy for member `member` whose calls go through the batcher to `target`. Use it only
  // on that member's thread inside Run(); `target` must outlive it.
  std::unique_ptr<Policy> Wrap(int member, Policy& target);

  // Runs rounds on one thread per member (the threads live through all rounds, so per-thread
  // state such as a GL context stays with its member). Before each round next_round() runs
  // once, while no member runs; when it returns false, or after a round in which a body threw,
  // Run returns. In a round body(m) runs for every member m, taking turns as described above.
  // The first exception a body (or next_round) threw is rethrown; an exception of a batched
  // call reaches every member whose call was in that batch.
  void Run(const std::function<bool()>& next_round, const std::function<void(int member)>& body);
  // One round.
  void RunOnce(const std::function<void(int member)>& body);

  const BatcherCounters& counters() const { return counters_; }

 private:
  class Proxy;
  enum class State { kReady, kWaiting, kDone };
  enum class CallKind { kEncode, kDenoise, kFuture };
  struct Call {  // a waiting single call; the pointers belong to the blocked member
    CallKind kind = CallKind::kEncode;
    Policy* target = nullptr;
    const Observation* obs = nullptr;
    const std::string* prompt = nullptr;
    const PrefixState* prefix = nullptr;
    const DenoiseRequest* request = nullptr;
    const Proprio* proprio = nullptr;
    const ActionChunk* committed = nullptr;
    // Results.
    std::unique_ptr<PrefixState> prefix_out;
    ActionChunk chunk_out;
    FuturePrediction future_out;
    std::exception_ptr error;
  };
  struct Member {
    State state = State::kReady;
    Call call;
  };

  // Called by member m (holding the turn) once its state is kWaiting or kDone: passes the turn
  // on, running the waiting calls when nobody is ready and starting the next round when the
  // round is over; then, if m waits, blocks until m has its result and the turn again.
  void Yield(std::unique_lock<std::mutex>& lock, int m);
  // Runs every waiting call (the lock is held: no member runs meanwhile).
  void Serve();
  // Ends a round: asks next_round_ and starts the next round or finishes.
  void NextRound();
  // Posts member m's call and blocks until it is served; rethrows the call's error.
  void Submit(int m, Call& call);

  std::vector<Member> members_;
  std::mutex mu_;
  std::condition_variable cv_;
  int turn_ = 0;    // the member allowed to run; -1 between rounds
  long round_ = 0;  // rounds started
  bool finished_ = false;
  std::function<bool()> next_round_;
  std::exception_ptr error_;  // the first exception of a body or of next_round
  BatcherCounters counters_;
};

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RUNNER_POLICY_BATCHER_H_
