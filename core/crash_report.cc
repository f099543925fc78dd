#include "core/crash_report.h"

#include <execinfo.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <initializer_list>

namespace foresight {
namespace {

void Write(const char* s) {
  // Only async-signal-safe calls from here on: write(2), backtrace_symbols_fd.
  ssize_t r = write(STDERR_FILENO, s, strlen(s));
  (void)r;
}

void OnFatalSignal(int sig) {
  Write("\nforesight: fatal signal ");
  Write(sig == SIGSEGV   ? "SIGSEGV"
        : sig == SIGBUS  ? "SIGBUS"
        : sig == SIGFPE  ? "SIGFPE"
        : sig == SIGILL  ? "SIGILL"
        : sig == SIGABRT ? "SIGABRT"
                         : "?");
  Write("; stack of the crashing thread:\n");
  void* frames[64];
  const int n = backtrace(frames, 64);
  backtrace_symbols_fd(frames, n, STDERR_FILENO);
  Write("foresight: end of stack\n");
  // SA_RESETHAND restored the default action: re-raise so the exit status names the signal.
  raise(sig);
}

}  // namespace

void InstallCrashReport() {
  // backtrace() loads libgcc on first use, which allocates: do it now, not inside the handler.
  void* warm[1];
  backtrace(warm, 1);
  struct sigaction sa;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = &OnFatalSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(sig, &sa, nullptr);
}

}  // namespace foresight
