#include "policy/preprocess/norm_stats.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace foresight::preprocess {
namespace {

using nlohmann::json;

constexpr double kEps = 1e-6;  // openpi's denominator epsilon

std::vector<double> ReadArray(const json& obj, const std::string& key, const std::string& where,
                              bool optional) {
  const std::string field = where + "." + key;
  if (!obj.contains(key) || obj[key].is_null()) {
    FS_CHECK(optional, field, " is missing");
    return {};
  }
  const json& a = obj[key];
  FS_CHECK(a.is_array(), field, " must be an array of numbers, got ", a.type_name());
  std::vector<double> v;
  for (size_t i = 0; i < a.size(); ++i) {
    FS_CHECK(a[i].is_number(), field, "[", i, "] must be a number, got ", a[i].dump());
    v.push_back(a[i].get<double>());
    FS_CHECK(std::isfinite(v.back()), field, "[", i, "] is not finite");
  }
  return v;
}

double Quantile(std::vector<float>& v, double q) {
  // numpy's default ("linear"): position q * (n - 1) between order statistics.
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  const double a = v[lo];
  const double b = hi == lo ? a : *std::min_element(v.begin() + lo + 1, v.end());
  return a + (b - a) * (pos - static_cast<double>(lo));
}

}  // namespace

NormMode ParseNormMode(const std::string& name) {
  if (name == "quantile") return NormMode::kQuantile;
  if (name == "zscore") return NormMode::kZScore;
  throw Error(StrCat("unknown normalisation '", name, "' (expected quantile or zscore)"));
}

NormStatsSet LoadNormStats(const std::string& path) {
  std::ifstream in(path);
  FS_CHECK(in.good(), path, ": cannot open norm stats");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw Error(StrCat(path, ": not valid JSON: ", e.what()));
  }
  FS_CHECK(j.is_object() && j.contains("norm_stats") && j["norm_stats"].is_object(), path,
           ": field 'norm_stats' (an object) is missing");
  NormStatsSet set;
  for (auto it = j["norm_stats"].begin(); it != j["norm_stats"].end(); ++it) {
    const std::string where = StrCat(path, ": norm_stats.", it.key());
    FS_CHECK(it->is_object(), where, " must be an object");
    NormStats s;
    s.mean = ReadArray(*it, "mean", where, false);
    s.std = ReadArray(*it, "std", where, false);
    s.q01 = ReadArray(*it, "q01", where, true);
    s.q99 = ReadArray(*it, "q99", where, true);
    FS_CHECK(s.std.size() == s.mean.size(), where, ".std has ", s.std.size(),
             " values but mean has ", s.mean.size());
    FS_CHECK(s.q01.empty() == s.q99.empty(), where, ": q01 and q99 must both be given or absent");
    FS_CHECK(s.q01.empty() || s.q01.size() == s.mean.size(), where, ".q01 has ", s.q01.size(),
             " values but mean has ", s.mean.size());
    FS_CHECK(s.q99.size() == s.q01.size(), where, ".q99 has ", s.q99.size(), " values but q01 has ",
             s.q01.size());
    set[it.key()] = std::move(s);
  }
  return set;
}

void WriteNormStats(const std::string& path, const NormStatsSet& stats) {
  json root;
  root["norm_stats"] = json::object();
  for (const auto& [name, s] : stats) {
    json e = {{"mean", s.mean}, {"std", s.std}};
    if (s.has_quantiles()) {
      e["q01"] = s.q01;
      e["q99"] = s.q99;
    }
    root["norm_stats"][name] = e;
  }
  std::ofstream out(path);
  FS_CHECK(out.good(), path, ": cannot write norm stats");
  out << root.dump(2) << "\n";
  out.flush();
  FS_CHECK(out.good(), path, ": write failed");
}

const NormStats& GetStats(const NormStatsSet& set, const std::string& name,
                          const std::string& source) {
  auto it = set.find(name);
  FS_CHECK(it != set.end(), source, ": no norm stats for '", name, "'");
  return it->second;
}

std::vector<float> Normalize(const std::vector<float>& x, const NormStats& stats, NormMode mode) {
  FS_CHECK(mode != NormMode::kQuantile || stats.has_quantiles(),
           "quantile normalisation needs q01/q99, which these norm stats lack");
  std::vector<float> y = x;
  const size_t n = std::min(x.size(), static_cast<size_t>(stats.dims()));
  for (size_t i = 0; i < n; ++i) {
    if (mode == NormMode::kQuantile) {
      y[i] = static_cast<float>((x[i] - stats.q01[i]) / (stats.q99[i] - stats.q01[i] + kEps) * 2.0 -
                                1.0);
    } else {
      y[i] = static_cast<float>((x[i] - stats.mean[i]) / (stats.std[i] + kEps));
    }
  }
  return y;
}

std::vector<float> Unnormalize(const std::vector<float>& x, const NormStats& stats, NormMode mode) {
  FS_CHECK(mode != NormMode::kQuantile || stats.has_quantiles(),
           "quantile normalisation needs q01/q99, which these norm stats lack");
  std::vector<float> y = x;
  const size_t n = std::min(x.size(), static_cast<size_t>(stats.dims()));
  for (size_t i = 0; i < n; ++i) {
    if (mode == NormMode::kQuantile) {
      y[i] = static_cast<float>((x[i] + 1.0) / 2.0 * (stats.q99[i] - stats.q01[i] + kEps) +
                                stats.q01[i]);
    } else {
      y[i] = static_cast<float>(x[i] * (stats.std[i] + kEps) + stats.mean[i]);
    }
  }
  return y;
}

std::vector<float> PadTo(const std::vector<float>& x, int dims) {
  FS_CHECK(static_cast<int>(x.size()) <= dims, "cannot pad ", x.size(), " values to ", dims);
  std::vector<float> y = x;
  y.resize(dims, 0.0f);
  return y;
}

NormStats ComputeNormStats(const std::vector<float>& samples, int dims) {
  FS_CHECK(dims > 0, "norm stats need a positive dimension, got ", dims);
  FS_CHECK(!samples.empty() && samples.size() % dims == 0, "norm stats: ", samples.size(),
           " values are not a non-empty multiple of ", dims, " dims");
  const size_t rows = samples.size() / dims;
  NormStats s;
  std::vector<float> column(rows);
  for (int d = 0; d < dims; ++d) {
    double sum = 0;
    for (size_t r = 0; r < rows; ++r) {
      column[r] = samples[r * dims + d];
      FS_CHECK(std::isfinite(column[r]), "norm stats: sample ", r, " dim ", d, " is not finite");
      sum += column[r];
    }
    const double mean = sum / rows;
    double var = 0;
    for (float v : column) var += (v - mean) * (v - mean);
    s.mean.push_back(mean);
    s.std.push_back(std::sqrt(var / rows));
    s.q01.push_back(Quantile(column, 0.01));
    s.q99.push_back(Quantile(column, 0.99));
  }
  return s;
}

}  // namespace foresight::preprocess
