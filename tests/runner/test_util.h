// Shared fixtures for the runner tests: short real episodes on one LIBERO-like task.
#ifndef FORESIGHT_TESTS_RUNNER_TEST_UTIL_H_
#define FORESIGHT_TESTS_RUNNER_TEST_UTIL_H_

#include <filesystem>
#include <fstream>
#include <string>

#include "bench/runner/episode_runner.h"

namespace foresight::testing {

// A task every build has, with few objects (cheap physics).
inline const char* kTask = "libero_spatial/0";

inline std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("foresight_runner_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return path;
}

inline PolicySpec ScriptedSpec() {
  PolicySpec s;
  s.name = "scripted";
  return s;
}

}  // namespace foresight::testing

#endif  // FORESIGHT_TESTS_RUNNER_TEST_UTIL_H_
