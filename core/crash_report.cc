#include "core/crash_report.h"

#include <dlfcn.h>
#include <execinfo.h>
#include <signal.h>
#include <string.h>
#include <ucontext.h>
#include <unistd.h>

#include <cstdint>
#include <initializer_list>

namespace foresight {
namespace {

void Write(const char* s) {
  // Only async-signal-safe calls from here on: write(2), backtrace_symbols_fd.
  ssize_t r = write(STDERR_FILENO, s, strlen(s));
  (void)r;
}

void WriteHex(const char* label, std::uintptr_t v) {
  char buf[2 + 16 + 1];
  int n = 0;
  buf[n++] = '0';
  buf[n++] = 'x';
  for (int shift = 60; shift >= 0; shift -= 4) buf[n++] = "0123456789abcdef"[(v >> shift) & 0xf];
  buf[n] = 0;
  Write(label);
  Write(buf);
}

// " in <object> +<offset> (<symbol>)" for a code address; false if no object maps it.
bool WriteObject(std::uintptr_t addr) {
  Dl_info dl;
  if (addr == 0 || dladdr(reinterpret_cast<void*>(addr), &dl) == 0 || dl.dli_fname == nullptr) {
    return false;
  }
  Write(" in ");
  Write(dl.dli_fname);
  WriteHex(" +", addr - reinterpret_cast<std::uintptr_t>(dl.dli_fbase));
  if (dl.dli_sname != nullptr) {
    Write(" (");
    Write(dl.dli_sname);
    Write(")");
  }
  return true;
}

#if defined(__x86_64__)
// Lists the words above sp that point into loaded objects. It reads whole stack frames,
// sanitizer redzones included, so AddressSanitizer must not instrument it.
__attribute__((no_sanitize_address)) void ScanStack(const std::uintptr_t* sp) {
  if (sp == nullptr) return;
  Write("\nforesight: addresses into loaded objects on the stack above sp:");
  int found = 0;
  for (int i = 0; i < 512 && found < 12; ++i) {
    const std::uintptr_t word = sp[i];
    Dl_info probe;
    if (word < 4096 || dladdr(reinterpret_cast<void*>(word), &probe) == 0) continue;
    WriteHex("\n  sp+", static_cast<std::uintptr_t>(i * 8));
    WriteHex(": ", word);
    WriteObject(word);
    ++found;
  }
}
#endif

void OnFatalSignal(int sig, siginfo_t* info, void* uctx) {
  Write("\nforesight: fatal signal ");
  Write(sig == SIGSEGV   ? "SIGSEGV"
        : sig == SIGBUS  ? "SIGBUS"
        : sig == SIGFPE  ? "SIGFPE"
        : sig == SIGILL  ? "SIGILL"
        : sig == SIGABRT ? "SIGABRT"
                         : "?");
  // The faulting instruction and which mapped object holds it: the unwinder below stops at
  // code without unwind tables (JIT-compiled code, e.g. llvmpipe's shaders), so say where the
  // PC is even then. dladdr is not async-signal-safe; the process is dying anyway.
  std::uintptr_t pc = 0;
#if defined(__x86_64__)
  pc = static_cast<std::uintptr_t>(static_cast<ucontext_t*>(uctx)->uc_mcontext.gregs[REG_RIP]);
#else
  (void)uctx;
#endif
  WriteHex(" at pc ", pc);
  WriteHex(", fault address ", reinterpret_cast<std::uintptr_t>(info->si_addr));
  if (!WriteObject(pc)) Write(" in no mapped object (JIT code?)");
#if defined(__x86_64__)
  // pc 0 is a call through a null function pointer: the return address on top of the stack
  // names the caller. Otherwise the words above the stack pointer that point into mapped
  // code approximate the call chain where the unwinder below cannot walk (JIT frames).
  ScanStack(reinterpret_cast<const std::uintptr_t*>(
      static_cast<ucontext_t*>(uctx)->uc_mcontext.gregs[REG_RSP]));
#endif
  Write("\nforesight: stack of the crashing thread:\n");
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
  sa.sa_sigaction = &OnFatalSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_SIGINFO;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(sig, &sa, nullptr);
}

}  // namespace foresight
