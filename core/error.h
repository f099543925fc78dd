// Error type used across foresight.
//
// foresight reports bad input by throwing foresight::Error with a message that names the file,
// the field and the offending value. libtorch, yaml-cpp and MuJoCo report errors their own way;
// each module converts them to foresight::Error at its edge, and the CLI turns any Error into a
// one-line message on stderr and a non-zero exit code.
#ifndef FORESIGHT_CORE_ERROR_H_
#define FORESIGHT_CORE_ERROR_H_

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace foresight {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

namespace internal {
template <typename... Args>
std::string StrCat(Args&&... args) {
  std::ostringstream os;
  (os << ... << std::forward<Args>(args));
  return os.str();
}
}  // namespace internal

// Concatenates the arguments with operator<< into one string.
template <typename... Args>
std::string StrCat(Args&&... args) {
  return internal::StrCat(std::forward<Args>(args)...);
}

}  // namespace foresight

// Throws foresight::Error built from the streamed arguments when `cond` is false.
#define FS_CHECK(cond, ...)                                   \
  do {                                                        \
    if (!(cond)) throw ::foresight::Error(::foresight::StrCat(__VA_ARGS__)); \
  } while (0)

#endif  // FORESIGHT_CORE_ERROR_H_
