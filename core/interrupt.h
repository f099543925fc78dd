// Graceful interruption of long jobs (sweeps, training).
//
// The first SIGINT or SIGTERM only raises a flag: a job that polls it stops at its next safe
// point (a sweep takes no new episode and lets the ones in flight finish and be recorded), writes
// its bookkeeping, and exits with kInterruptedExitCode, so that rerunning the same command
// resumes. The handler then restores the default action, so a second signal kills at once.
// `timeout --signal=INT` therefore ends a sweep cleanly instead of cutting it mid-episode.
#ifndef FORESIGHT_CORE_INTERRUPT_H_
#define FORESIGHT_CORE_INTERRUPT_H_

#include <atomic>

#include "core/error.h"

namespace foresight {

// 128 + SIGINT, the status a shell gives a process that SIGINT ended.
inline constexpr int kInterruptedExitCode = 130;

// Installs the handler for SIGINT and SIGTERM (idempotent).
void InstallInterruptHandler();

// Set by the handler; never reset. Lock-free, so the handler may store to it.
const std::atomic<bool>& InterruptRequested();

// Thrown by a command that stopped early because of the flag; main() exits with
// kInterruptedExitCode after printing its message.
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& what) : Error(what) {}
};

}  // namespace foresight

#endif  // FORESIGHT_CORE_INTERRUPT_H_
