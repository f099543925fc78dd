#include "core/interrupt.h"

#include <signal.h>
#include <unistd.h>

namespace foresight {
namespace {

std::atomic<bool> g_interrupt{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler stores to it");

void OnSignal(int) {
  g_interrupt.store(true);
  static const char kMsg[] =
      "\nforesight: interrupted: finishing the work in flight (signal again to kill)\n";
  // write(2) is async-signal-safe; a short write only shortens the notice.
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, kMsg, sizeof(kMsg) - 1);
}

}  // namespace

void InstallInterruptHandler() {
  struct sigaction sa = {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;  // the second signal takes the default action
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

const std::atomic<bool>& InterruptRequested() { return g_interrupt; }

}  // namespace foresight
