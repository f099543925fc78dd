// openpi's norm_stats.json and the state/action normalisation built on it (torch-free).
//
// File: {"norm_stats": {"state": {"mean": [..], "std": [..], "q01": [..], "q99": [..]},
//                       "actions": {...}}}; q01/q99 may be absent or null (then only z-score
// normalisation is possible).
#ifndef FORESIGHT_POLICY_PREPROCESS_NORM_STATS_H_
#define FORESIGHT_POLICY_PREPROCESS_NORM_STATS_H_

#include <map>
#include <string>
#include <vector>

namespace foresight::preprocess {

// Per-dimension statistics of one array (state or actions), in its physical units.
struct NormStats {
  std::vector<double> mean, std, q01, q99;
  bool has_quantiles() const { return !q01.empty(); }
  int dims() const { return static_cast<int>(mean.size()); }
};

// Keyed by array name ("state", "actions").
using NormStatsSet = std::map<std::string, NormStats>;

enum class NormMode {
  kQuantile,  // 2 (x - q01) / (q99 - q01 + 1e-6) - 1 (π0.5; not clipped)
  kZScore,    // (x - mean) / (std + 1e-6) (π0)
};
// "quantile" / "zscore"; throws otherwise.
NormMode ParseNormMode(const std::string& name);

// Reads norm_stats.json; throws foresight::Error naming the file and field
// ("norm_stats.actions.q01[3]") on any problem.
NormStatsSet LoadNormStats(const std::string& path);
// Writes norm_stats.json in openpi's layout; throws on IO errors.
void WriteNormStats(const std::string& path, const NormStatsSet& stats);
// The named entry; throws naming `source` and the name when absent.
const NormStats& GetStats(const NormStatsSet& set, const std::string& name,
                          const std::string& source = "norm stats");

// Normalises the first min(x.size(), stats.dims()) values; the rest pass through, as openpi
// truncates the stats to x's dims. Throws when kQuantile is asked of stats without quantiles.
std::vector<float> Normalize(const std::vector<float>& x, const NormStats& stats, NormMode mode);
// The exact inverse of Normalize (up to float rounding).
std::vector<float> Unnormalize(const std::vector<float>& x, const NormStats& stats, NormMode mode);

// Zero-pads to `dims` (the model's 32); throws if x is longer.
std::vector<float> PadTo(const std::vector<float>& x, int dims);

// Statistics of `rows` x `dims` row-major samples: mean, population std, and the 1% / 99%
// quantiles with numpy's linear interpolation (exact, where openpi uses a 5000-bin histogram).
NormStats ComputeNormStats(const std::vector<float>& samples, int dims);

}  // namespace foresight::preprocess

#endif  // FORESIGHT_POLICY_PREPROCESS_NORM_STATS_H_
