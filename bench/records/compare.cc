#include "bench/records/compare.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>

#include "bench/records/table.h"
#include "core/error.h"
#include "core/format.h"

namespace foresight {
namespace {

std::unordered_map<std::string, const EpisodeRecord*> ByKey(const std::vector<EpisodeRecord>& run,
                                                            const char* which) {
  std::unordered_map<std::string, const EpisodeRecord*> out;
  for (const EpisodeRecord& r : run) {
    const std::string key = EpisodeKey(r);
    FS_CHECK(out.emplace(key, &r).second, "the ", which, " run holds episode ", key, " twice");
  }
  return out;
}

// Tarone (1990): a row with n discordant pairs cannot reach a p-value below 0.5^n whatever
// its outcome, so counting it in the family only dilutes the others (the main job's theta
// ablation rows hold 4 episodes: p >= 1/16). The family is the rows able to reach alpha / K for
// the smallest K that holds no more than K of them. It depends on which pairs are discordant,
// not on which way they went, so under no change the gate keeps its family-wise error rate.
void MarkTestable(std::vector<CompareRow>& rows, double alpha) {
  std::vector<CompareRow*> gated;
  for (CompareRow& r : rows) {
    if (r.gated && r.paired > 0) gated.push_back(&r);
  }
  auto reachable = [](const CompareRow& r, double level) {
    return McNemarDropPValue(r.lost + r.gained, 0) <= level;
  };
  size_t k = 1;
  for (; k < gated.size(); ++k) {
    const double level = alpha / static_cast<double>(k);
    const auto able = std::count_if(gated.begin(), gated.end(),
                                    [&](const CompareRow* r) { return reachable(*r, level); });
    if (static_cast<size_t>(able) <= k) break;
  }
  for (CompareRow* r : gated) r->testable = reachable(*r, alpha / static_cast<double>(k));
}

// Holm-Bonferroni over the testable rows: the i-th smallest of m p-values is scaled by (m - i)
// and the adjusted values are made monotone, so that rejecting where adjusted < alpha controls
// the family-wise error.
int HolmAdjust(std::vector<CompareRow>& rows) {
  std::vector<size_t> order;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].testable) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rows[a].p_drop < rows[b].p_drop; });
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (size_t rank = 0; rank < order.size(); ++rank) {
    CompareRow& row = rows[order[rank]];
    running = std::max(running, std::min(1.0, (m - static_cast<double>(rank)) * row.p_drop));
    row.p_adjusted = running;
  }
  return static_cast<int>(order.size());
}

}  // namespace

CompareOptions::Gate ParseCompareGate(const std::string& value, const std::string& where) {
  if (value == "all") return CompareOptions::Gate::kAll;
  if (value == "pooled") return CompareOptions::Gate::kPooled;
  throw Error(StrCat(where, ": expected all or pooled, got '", value, "'"));
}

double McNemarDropPValue(long long lost, long long gained) {
  FS_CHECK(lost >= 0 && gained >= 0, "McNemarDropPValue: counts must be >= 0, got ", lost, ", ",
           gained);
  const long long n = lost + gained;
  if (n == 0 || lost == 0) return 1.0;
  // P(X >= lost), X ~ Binomial(n, 1/2), summed in log space: n runs to the tens of thousands.
  const double log_half_n = -static_cast<double>(n) * std::log(2.0);
  const double lg_n1 = std::lgamma(static_cast<double>(n) + 1.0);
  std::vector<double> terms;
  terms.reserve(static_cast<size_t>(n - lost + 1));
  for (long long k = lost; k <= n; ++k) {
    terms.push_back(lg_n1 - std::lgamma(static_cast<double>(k) + 1.0) -
                    std::lgamma(static_cast<double>(n - k) + 1.0) + log_half_n);
  }
  const double top = *std::max_element(terms.begin(), terms.end());
  double sum = 0.0;
  for (double t : terms) sum += std::exp(t - top);
  return std::min(1.0, std::exp(top + std::log(sum)));
}

CompareResult ComparePaired(const std::vector<EpisodeRecord>& base,
                            const std::vector<EpisodeRecord>& candidate,
                            const CompareOptions& options) {
  FS_CHECK(std::isfinite(options.alpha) && options.alpha > 0 && options.alpha < 1,
           "compare: alpha must lie in (0, 1), got ", options.alpha);
  FS_CHECK(std::isfinite(options.max_drop_points) && options.max_drop_points >= 0,
           "compare: max_drop_points must be >= 0, got ", options.max_drop_points);
  ByKey(base, "base");  // for its duplicate check: then candidate_only is a difference
  const auto cand_keys = ByKey(candidate, "candidate");

  CompareResult out;
  std::map<std::pair<std::string, std::string>, size_t> index;  // (suite, column) -> row
  std::vector<std::string> suites, columns;
  auto row_of = [&](const std::string& suite, const std::string& column) -> CompareRow& {
    auto [it, fresh] = index.emplace(std::make_pair(suite, column), out.rows.size());
    if (fresh) {
      out.rows.push_back(CompareRow{});
      out.rows.back().suite = suite;
      out.rows.back().method = column;
      AddUnique(suites, suite);
      AddUnique(columns, column);
    }
    return out.rows[it->second];
  };
  std::map<std::string, CompareRow> pooled;  // column -> the "all" row
  for (const EpisodeRecord& b : base) {      // the base run's order, not the hash map's
    auto it = cand_keys.find(EpisodeKey(b));
    if (it == cand_keys.end()) {
      ++out.base_only;
      continue;
    }
    const EpisodeRecord& c = *it->second;
    const std::string column = MethodColumn(b);
    for (CompareRow* row : {&row_of(b.suite, column), &pooled[column]}) {
      row->paired += 1;
      row->base_successes += b.success ? 1 : 0;
      row->candidate_successes += c.success ? 1 : 0;
      row->lost += (b.success && !c.success) ? 1 : 0;
      row->gained += (!b.success && c.success) ? 1 : 0;
    }
    ++out.paired;
  }
  out.candidate_only = static_cast<decltype(out.candidate_only)>(candidate.size()) - out.paired;
  FS_CHECK(out.paired > 0, "compare: the two runs share no episode (pairs need the same suite, ",
           "task, init state, method, Delta, Delta_ae, theta and seed: the same sweep config); ",
           "base has ", base.size(), ", candidate ", candidate.size());
  // Sort the per-suite rows by the order suites and columns first appeared, then the pooled
  // rows; a single suite needs no pooled row.
  std::stable_sort(out.rows.begin(), out.rows.end(), [&](const CompareRow& a, const CompareRow& b) {
    auto pos = [](const std::vector<std::string>& v, const std::string& s) {
      return std::find(v.begin(), v.end(), s) - v.begin();
    };
    return std::make_pair(pos(suites, a.suite), pos(columns, a.method)) <
           std::make_pair(pos(suites, b.suite), pos(columns, b.method));
  });
  if (suites.size() > 1) {
    for (const std::string& column : columns) {
      CompareRow row = pooled[column];
      row.suite = "all";
      row.method = column;
      out.rows.push_back(row);
    }
  }
  const bool pooled_only = options.gate == CompareOptions::Gate::kPooled && suites.size() > 1;
  for (CompareRow& row : out.rows) {
    row.p_drop = McNemarDropPValue(row.lost, row.gained);
    row.gated = !pooled_only || row.suite == "all";
    out.gated_rows += row.gated ? 1 : 0;
  }
  MarkTestable(out.rows, options.alpha);
  out.family = HolmAdjust(out.rows);
  for (CompareRow& row : out.rows) {
    const double drop_points = 100.0 * (row.base_rate() - row.candidate_rate());
    row.regression =
        row.testable && row.p_adjusted < options.alpha && drop_points > options.max_drop_points;
    out.regressions += row.regression ? 1 : 0;
  }
  return out;
}

std::string RenderCompareMarkdown(const CompareResult& result, const CompareOptions& options,
                                  const std::string& base_label,
                                  const std::string& candidate_label) {
  std::string md = StrCat("# Paired comparison: ", base_label, " -> ", candidate_label, "\n\n");
  md += StrCat("Episodes paired by (suite, task, init state, method, Δ, Δ_ae, θ, seed): ",
               result.paired, "; only in the base run: ", result.base_only,
               "; only in the candidate run: ", result.candidate_only, ".\n\n");
  md += StrCat("Gate: a row regresses when its success rate falls by more than ",
               FormatNumber("%g", options.max_drop_points),
               " points and McNemar's exact one-sided p-value (losses against gains among the "
               "discordant pairs), Holm-adjusted over the ",
               result.family, " rows that could show a fall, is below ",
               FormatNumber("%g", options.alpha),
               ". Rows pool the Δ of a suite and method; suite \"all\" pools the suites. A row "
               "with too few discordant pairs to reach that level whatever their outcome is left "
               "out of the family (Tarone 1990; Holm p \"-\", verdict \"too few pairs\").",
               result.gated_rows < static_cast<int>(result.rows.size())
                   ? " Only the pooled rows are gated (`--gate pooled`); the per-suite rows are "
                     "shown, not gated."
                   : "",
               "\n\n");
  if (result.family == 0) {
    md +=
        "**No row has enough discordant pairs to show a significant fall: this gate cannot "
        "fail on these runs.** Run more episodes a row, or gate the pooled rows only "
        "(`--gate pooled`).\n\n";
  }
  md +=
      "| suite | method | paired | base % | candidate % | change (points) | lost | gained | "
      "p (drop) | Holm p | verdict |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareRow& r : result.rows) {
    md += StrCat("| ", r.suite, " | ", r.method, " | ", r.paired, " | ",
                 FormatNumber("%.1f", 100.0 * r.base_rate()), " | ",
                 FormatNumber("%.1f", 100.0 * r.candidate_rate()), " | ",
                 FormatNumber("%+.1f", 100.0 * (r.candidate_rate() - r.base_rate())), " | ", r.lost,
                 " | ", r.gained, " | ", FormatNumber("%.3g", r.p_drop), " | ",
                 r.testable ? FormatNumber("%.3g", r.p_adjusted) : std::string("-"), " | ",
                 !r.gated       ? "not gated"
                 : !r.testable  ? "too few pairs"
                 : r.regression ? "**regression**"
                                : "ok",
                 " |\n");
  }
  md += "\n";
  if (result.regressions == 0) {
    md += "result: no regression\n";
  } else {
    std::string names;
    for (const CompareRow& r : result.rows) {
      if (r.regression) names += StrCat(names.empty() ? "" : ", ", r.suite, "/", r.method);
    }
    md += StrCat("result: ", result.regressions, " regression", result.regressions == 1 ? "" : "s",
                 " (", names, ")\n");
  }
  return md;
}

}  // namespace foresight
