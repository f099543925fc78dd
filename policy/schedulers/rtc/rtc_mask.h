// RTC's soft inpainting mask over the new chunk's indices (Black et al., get_prefix_weights).
#ifndef FORESIGHT_POLICY_SCHEDULERS_RTC_RTC_MASK_H_
#define FORESIGHT_POLICY_SCHEDULERS_RTC_RTC_MASK_H_

#include <string>
#include <vector>

namespace foresight {

enum class RtcSchedule { kExp, kLinear, kHard };

// Parses "exp" | "linear" | "hard"; throws foresight::Error naming `where` otherwise.
RtcSchedule ParseRtcSchedule(const std::string& text, const std::string& where);

// Weights W_i, i = 0 .. chunk_len-1, for delay d and execution horizon s:
//   W_i = 1                          for i < d             (committed, frozen softly)
//   W_i = c_i (e^{c_i} - 1)/(e - 1)  for d <= i < H - s    (kExp; kLinear: c_i; kHard: 0)
//         with c_i = (H - s - i) / (H - s - d + 1)
//   W_i = 0                          for i >= H - s        (beyond the previous chunk)
// If H - s < d the start is pushed down to H - s, as the reference does.
std::vector<double> RtcPrefixWeights(int chunk_len, int delay_steps, int exec_horizon,
                                     RtcSchedule schedule);

// The guidance weight min(beta, (tau^2 + (1-tau)^2) / (tau (1-tau))) at flow time tau (either
// convention: it is symmetric in tau <-> 1 - tau); beta at tau = 0 or 1. For policies.
double RtcGuidanceWeight(double tau, double beta);

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_RTC_RTC_MASK_H_
