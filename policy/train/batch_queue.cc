#include "policy/train/batch_queue.h"

#include <chrono>

#include "core/error.h"

namespace foresight::train {

BatchQueue::BatchQueue(const BatchMaker& maker, std::int64_t first_step, std::int64_t last_step,
                       int workers, int capacity)
    : maker_(maker),
      next_claim_(first_step),
      next_take_(first_step),
      last_step_(last_step),
      capacity_(std::max(1, capacity)) {
  for (int i = 0; i < std::max(1, workers); ++i) threads_.emplace_back([this] { Work(); });
}

BatchQueue::~BatchQueue() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void BatchQueue::Work() {
  for (;;) {
    std::int64_t step;
    {
      std::unique_lock<std::mutex> lock(mu_);
      // Claim only within `capacity` of the consumer, so memory stays bounded.
      cv_.wait(lock, [&] {
        return stop_ || next_claim_ >= last_step_ || next_claim_ < next_take_ + capacity_;
      });
      if (stop_ || next_claim_ >= last_step_) return;
      step = next_claim_++;
    }
    Batch b;
    std::string err;
    try {
      b = maker_.Make(step);
    } catch (const std::exception& e) {
      err = e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!err.empty() && error_.empty()) error_ = err;
      ready_[step] = std::move(b);
    }
    cv_.notify_all();
  }
}

Batch BatchQueue::Next() {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mu_);
  FS_CHECK(next_take_ < last_step_, "BatchQueue: no batches left (last step ", last_step_, ")");
  cv_.wait(lock, [&] { return !error_.empty() || ready_.count(next_take_) > 0; });
  FS_CHECK(error_.empty(), "batch worker failed: ", error_);
  Batch b = std::move(ready_[next_take_]);
  ready_.erase(next_take_);
  ++next_take_;
  lock.unlock();
  cv_.notify_all();
  wait_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

}  // namespace foresight::train
