// Parallel batch prefetching: worker threads make batches [first, last) ahead of the training
// thread into a bounded queue (torch-free). Batches come out in step order whatever the worker
// timing, and each batch's content depends only on its step (BatchMaker), so the number of
// workers never changes the result.
#ifndef FORESIGHT_POLICY_TRAIN_BATCH_QUEUE_H_
#define FORESIGHT_POLICY_TRAIN_BATCH_QUEUE_H_

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "policy/train/batch_maker.h"

namespace foresight::train {

class BatchQueue {
 public:
  BatchQueue(const BatchMaker& maker, std::int64_t first_step, std::int64_t last_step,
             int workers, int capacity);
  ~BatchQueue();  // stops and joins the workers
  BatchQueue(const BatchQueue&) = delete;
  BatchQueue& operator=(const BatchQueue&) = delete;

  // The batch of the next step (blocks until made); rethrows a worker's error.
  Batch Next();
  // Seconds the training thread spent waiting in Next() so far.
  double wait_s() const { return wait_s_; }

 private:
  void Work();

  const BatchMaker& maker_;
  std::int64_t next_claim_, next_take_, last_step_;
  int capacity_;
  bool stop_ = false;
  std::string error_;
  std::map<std::int64_t, Batch> ready_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::thread> threads_;
  double wait_s_ = 0;
};

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_BATCH_QUEUE_H_
