// Small helpers shared by the policy IO tests.
#ifndef FORESIGHT_TESTS_POLICY_IO_TEST_UTIL_H_
#define FORESIGHT_TESTS_POLICY_IO_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"

namespace foresight::testing_util {

inline std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "policy_io_" + name;
}

inline std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void WriteBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Runs `fn`, expects a foresight::Error and returns its message ("" if none was thrown).
inline std::string ErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a foresight::Error";
  return "";
}

}  // namespace foresight::testing_util

#endif  // FORESIGHT_TESTS_POLICY_IO_TEST_UTIL_H_
