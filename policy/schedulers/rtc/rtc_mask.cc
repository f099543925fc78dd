#include "policy/schedulers/rtc/rtc_mask.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace foresight {

RtcSchedule ParseRtcSchedule(const std::string& text, const std::string& where) {
  if (text == "exp") return RtcSchedule::kExp;
  if (text == "linear") return RtcSchedule::kLinear;
  if (text == "hard") return RtcSchedule::kHard;
  throw Error(StrCat(where, ": unknown RTC schedule '", text, "' (expected exp, linear, hard)"));
}

std::vector<double> RtcPrefixWeights(int chunk_len, int delay_steps, int exec_horizon,
                                     RtcSchedule schedule) {
  FS_CHECK(chunk_len >= 1 && delay_steps >= 0 && exec_horizon >= 0 && exec_horizon <= chunk_len,
           "RtcPrefixWeights: bad arguments H=", chunk_len, " d=", delay_steps,
           " s=", exec_horizon);
  const int end = chunk_len - exec_horizon;
  const int start = std::min(delay_steps, end);
  std::vector<double> w(static_cast<size_t>(chunk_len), 0.0);
  for (int i = 0; i < chunk_len; ++i) {
    if (i < start) {
      w[i] = 1.0;
    } else if (i < end) {
      const double c = static_cast<double>(end - i) / static_cast<double>(end - start + 1);
      switch (schedule) {
        case RtcSchedule::kExp:
          w[i] = c * std::expm1(c) / std::expm1(1.0);
          break;
        case RtcSchedule::kLinear:
          w[i] = c;
          break;
        case RtcSchedule::kHard:
          w[i] = 0.0;
          break;
      }
    }
  }
  return w;
}

double RtcGuidanceWeight(double tau, double beta) {
  if (tau <= 0.0 || tau >= 1.0) return beta;
  const double w = (tau * tau + (1 - tau) * (1 - tau)) / (tau * (1 - tau));
  return std::min(beta, w);
}

}  // namespace foresight
