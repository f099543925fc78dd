// printf-style formatting of one number into a std::string, for tables and reports.
#ifndef FORESIGHT_CORE_FORMAT_H_
#define FORESIGHT_CORE_FORMAT_H_

#include <cstdio>
#include <string>

namespace foresight {

// `printf_format` holds exactly one conversion for a double ("%.1f", "%+.3g", "%.2fx").
inline std::string FormatNumber(const char* printf_format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), printf_format, v);
  return buf;
}

}  // namespace foresight

#endif  // FORESIGHT_CORE_FORMAT_H_
