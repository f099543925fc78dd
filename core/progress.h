// A terminal progress bar with rate and ETA for long jobs (demos, sweeps, training).
//
// Writes one carriage-return-updated line to stderr, at most every `min_interval_s`; when stderr
// is not a terminal it prints a plain line every 10% instead, so CI logs stay short.
// Thread-safe: Advance() may be called from worker threads.
#ifndef FORESIGHT_CORE_PROGRESS_H_
#define FORESIGHT_CORE_PROGRESS_H_

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace foresight {

class Progress {
 public:
  // total: number of units of work; already_done: units finished before this run (resume).
  Progress(std::string label, std::int64_t total, std::int64_t already_done = 0,
           double min_interval_s = 0.5);
  ~Progress();

  // Marks `n` more units done; `status` (e.g. "loss 0.123") is shown after the counts.
  void Advance(std::int64_t n = 1, const std::string& status = "");
  // Prints the final line (also done by the destructor).
  void Finish();

  std::int64_t done() const;
  // Units per second over this run (excluding already_done).
  double Rate() const;

 private:
  void PrintLocked(bool final_line);

  std::string label_;
  std::int64_t total_;
  std::int64_t start_done_;
  std::int64_t done_;
  double min_interval_s_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = -1;
  std::string status_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  mutable std::mutex mu_;
};

// "1h02m", "3m05s", "12s".
std::string FormatDuration(double seconds);

}  // namespace foresight

#endif  // FORESIGHT_CORE_PROGRESS_H_
