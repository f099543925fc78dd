// Small string predicates shared by the file-name checks of several modules.
#ifndef FORESIGHT_CORE_STRINGS_H_
#define FORESIGHT_CORE_STRINGS_H_

#include <string>

namespace foresight {

inline bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace foresight

#endif  // FORESIGHT_CORE_STRINGS_H_
