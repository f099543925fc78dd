#include "bench/records/wilson.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace foresight {

Interval WilsonInterval(long long successes, long long trials, double z) {
  FS_CHECK(trials >= 0 && successes >= 0 && successes <= trials,
           "WilsonInterval: need 0 <= successes <= trials, got ", successes, " of ", trials);
  if (trials == 0) return Interval{0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double center = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return Interval{std::max(0.0, center - half), std::min(1.0, center + half)};
}

}  // namespace foresight
