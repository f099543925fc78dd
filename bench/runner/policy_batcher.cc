#include "bench/runner/policy_batcher.h"

#include <algorithm>
#include <thread>
#include <utility>

#include "core/error.h"

namespace foresight {

class PolicyBatcher::Proxy : public Policy {
 public:
  Proxy(PolicyBatcher& batcher, int member, Policy& target)
      : batcher_(batcher), member_(member), target_(target) {}

  PolicyCapabilities capabilities() const override { return target_.capabilities(); }

  std::unique_ptr<PrefixState> EncodePrefix(const Observation& obs,
                                            const std::string& prompt) override {
    Call c;
    c.kind = CallKind::kEncode;
    c.obs = &obs;
    c.prompt = &prompt;
    Submit(c);
    return std::move(c.prefix_out);
  }

  ActionChunk Denoise(const PrefixState& prefix, const DenoiseRequest& request) override {
    Call c;
    c.kind = CallKind::kDenoise;
    c.prefix = &prefix;
    c.request = &request;
    Submit(c);
    return std::move(c.chunk_out);
  }

  FuturePrediction PredictFuture(const PrefixState& prefix, const Proprio& proprio,
                                 const ActionChunk& committed) override {
    Call c;
    c.kind = CallKind::kFuture;
    c.prefix = &prefix;
    c.proprio = &proprio;
    c.committed = &committed;
    Submit(c);
    return std::move(c.future_out);
  }

 private:
  void Submit(Call& c) {
    c.target = &target_;
    batcher_.Submit(member_, c);
  }

  PolicyBatcher& batcher_;
  const int member_;
  Policy& target_;
};

PolicyBatcher::PolicyBatcher(int members) {
  FS_CHECK(members >= 1 && members <= 1024, "PolicyBatcher: members must be in [1, 1024], got ",
           members);
  members_.resize(members);
}

PolicyBatcher::~PolicyBatcher() = default;

std::unique_ptr<Policy> PolicyBatcher::Wrap(int member, Policy& target) {
  FS_CHECK(member >= 0 && member < members(), "PolicyBatcher::Wrap: member ", member,
           " outside [0, ", members(), ")");
  return std::make_unique<Proxy>(*this, member, target);
}

void PolicyBatcher::Run(const std::function<bool()>& next_round,
                        const std::function<void(int member)>& body) {
  const int n = members();
  {
    std::lock_guard<std::mutex> lock(mu_);
    next_round_ = next_round;
    error_ = nullptr;
    finished_ = false;
    round_ = 0;
    NextRound();
  }
  std::vector<std::thread> threads;
  for (int m = 0; m < n; ++m) {
    threads.emplace_back([this, m, &body] {
      for (long round = 1;; ++round) {
        {
          std::unique_lock<std::mutex> lock(mu_);
          cv_.wait(lock, [&] { return finished_ || (round_ == round && turn_ == m); });
          if (finished_) return;
        }
        try {
          body(m);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mu_);
          if (!error_) error_ = std::current_exception();
        }
        std::unique_lock<std::mutex> lock(mu_);
        members_[m].state = State::kDone;
        Yield(lock, m);
      }
    });
  }
  for (auto& t : threads) t.join();
  next_round_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void PolicyBatcher::RunOnce(const std::function<void(int member)>& body) {
  bool first = true;
  Run([&first] { return std::exchange(first, false); }, body);
}

void PolicyBatcher::NextRound() {
  bool more = false;
  if (!error_) {
    try {
      more = next_round_();
    } catch (...) {
      error_ = std::current_exception();
    }
  }
  if (more) {
    for (Member& m : members_) m = Member{};
    ++round_;
    turn_ = 0;
  } else {
    finished_ = true;
    turn_ = -1;
  }
  cv_.notify_all();
}

void PolicyBatcher::Submit(int m, Call& call) {
  std::unique_lock<std::mutex> lock(mu_);
  FS_CHECK(turn_ == m, "PolicyBatcher: member ", m, " called the policy outside its turn");
  Member& me = members_[m];
  me.call = std::move(call);
  me.state = State::kWaiting;
  Yield(lock, m);
  call = std::move(me.call);
  if (call.error) std::rethrow_exception(call.error);
}

void PolicyBatcher::Yield(std::unique_lock<std::mutex>& lock, int m) {
  const int n = members();
  auto next_ready = [&](int after) {
    for (int k = 1; k <= n; ++k) {
      const int j = (after + k) % n;
      if (members_[j].state == State::kReady) return j;
    }
    return -1;
  };
  int next = next_ready(m);
  if (next < 0) {
    const bool any_waiting = std::any_of(members_.begin(), members_.end(), [](const Member& x) {
      return x.state == State::kWaiting;
    });
    if (!any_waiting) {  // every member is done: the round is over
      NextRound();
      return;
    }
    Serve();
    next = next_ready(n - 1);  // the lowest ready member
  }
  turn_ = next;
  cv_.notify_all();
  if (members_[m].state == State::kDone) return;
  cv_.wait(lock, [&] { return turn_ == m; });
}

void PolicyBatcher::Serve() {
  ++counters_.rounds;
  const int n = members();
  std::vector<bool> handled(n, false);
  for (int i = 0; i < n; ++i) {
    if (members_[i].state != State::kWaiting || handled[i]) continue;
    const Call& lead = members_[i].call;
    std::vector<Call*> group;
    for (int j = i; j < n; ++j) {
      Call& c = members_[j].call;
      if (members_[j].state == State::kWaiting && !handled[j] && c.kind == lead.kind &&
          c.target == lead.target) {
        group.push_back(&c);
        handled[j] = true;
        members_[j].state = State::kReady;
      }
    }
    Policy& policy = *lead.target;
    try {
      if (lead.kind == CallKind::kEncode) {
        std::vector<const Observation*> obs;
        std::vector<std::string> prompts;
        for (Call* c : group) {
          obs.push_back(c->obs);
          prompts.push_back(*c->prompt);
        }
        auto out = policy.EncodePrefixBatch(obs, prompts);
        FS_CHECK(out.size() == group.size(), "EncodePrefixBatch returned ", out.size(),
                 " prefixes for ", group.size(), " observations");
        for (size_t k = 0; k < group.size(); ++k) group[k]->prefix_out = std::move(out[k]);
      } else if (lead.kind == CallKind::kDenoise) {
        std::vector<const PrefixState*> prefixes;
        std::vector<DenoiseRequest> requests;
        for (Call* c : group) {
          prefixes.push_back(c->prefix);
          requests.push_back(*c->request);
        }
        auto out = policy.DenoiseBatch(prefixes, requests);
        FS_CHECK(out.size() == group.size(), "DenoiseBatch returned ", out.size(), " chunks for ",
                 group.size(), " requests");
        for (size_t k = 0; k < group.size(); ++k) group[k]->chunk_out = std::move(out[k]);
      } else {
        std::vector<const PrefixState*> prefixes;
        std::vector<Proprio> proprios;
        std::vector<ActionChunk> committed;
        for (Call* c : group) {
          prefixes.push_back(c->prefix);
          proprios.push_back(*c->proprio);
          committed.push_back(*c->committed);
        }
        auto out = policy.PredictFutureBatch(prefixes, proprios, committed);
        FS_CHECK(out.size() == group.size(), "PredictFutureBatch returned ", out.size(),
                 " predictions for ", group.size(), " requests");
        for (size_t k = 0; k < group.size(); ++k) group[k]->future_out = std::move(out[k]);
      }
    } catch (...) {
      for (Call* c : group) c->error = std::current_exception();
    }
    ++counters_.batched_calls;
    counters_.requests += static_cast<std::int64_t>(group.size());
    counters_.max_batch = std::max(counters_.max_batch, static_cast<int>(group.size()));
  }
}

}  // namespace foresight
