#include "sim/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <atomic>
#include <cstdio>
#include <mutex>

#include "core/error.h"
#include "sim/mujoco_block_cache.h"

namespace foresight::sim {
namespace {

std::atomic<std::int64_t> g_warning_count{0};
std::mutex g_last_mutex;
std::string& LastWarning() {
  static std::string last;
  return last;
}

// Logged warnings are capped so a diverging sweep does not flood stderr.
constexpr std::int64_t kMaxLoggedWarnings = 20;

void WarningHandler(const char* msg) {
  const std::int64_t n = ++g_warning_count;
  {
    std::lock_guard<std::mutex> lock(g_last_mutex);
    LastWarning() = msg;
  }
  if (n <= kMaxLoggedWarnings) std::fprintf(stderr, "foresight: MuJoCo warning: %s\n", msg);
}

// Must not return: MuJoCo would carry on with invalid state.
void ErrorHandler(const char* msg) { throw Error(StrCat("MuJoCo error: ", msg)); }

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = &WarningHandler;
    mju_user_error = &ErrorHandler;
    InstallMujocoBlockCache();
  });
}

std::int64_t MujocoWarningCount() { return g_warning_count.load(); }

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(g_last_mutex);
  return LastWarning();
}

}  // namespace foresight::sim
