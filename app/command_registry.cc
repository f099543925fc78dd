#include <algorithm>
#include <cstdio>

#include "app/command.h"

namespace foresight::app {
namespace {

std::vector<CommandEntry>& Registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}

DefaultJobFn& DefaultJob() {
  static DefaultJobFn fn = nullptr;
  return fn;
}

}  // namespace

bool RegisterCommand(const char* name, AddCommandFn add) {
  Registry().push_back({name, add});
  return true;
}

std::vector<CommandEntry> Commands() {
  std::vector<CommandEntry> out = Registry();
  std::sort(out.begin(), out.end(),
            [](const CommandEntry& a, const CommandEntry& b) { return a.name < b.name; });
  return out;
}

bool RegisterDefaultJob(DefaultJobFn fn) {
  DefaultJob() = fn;
  return true;
}

int RunDefaultJob() {
  if (DefaultJob() == nullptr) {
    std::fprintf(stderr, "foresight: no default job is registered in this build\n");
    return 1;
  }
  return DefaultJob()();
}

}  // namespace foresight::app
