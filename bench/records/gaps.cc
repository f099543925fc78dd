#include "bench/records/gaps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "bench/records/table.h"
#include "core/error.h"
#include "core/format.h"

namespace foresight {
namespace {

constexpr double kZ95 = 1.959963984540054;

struct Moments {
  long long n = 0;
  double sum = 0.0, sq = 0.0;
  void Add(double x) {
    ++n;
    sum += x;
    sq += x * x;
  }
  double Mean() const { return n == 0 ? 0.0 : sum / n; }
  // Standard error of the mean; 0 below two samples (no spread to estimate).
  double Se() const {
    if (n < 2) return 0.0;
    const double var = std::max(0.0, (sq - sum * sum / n) / (n - 1));
    return std::sqrt(var / n);
  }
};

struct Outcome {  // successes over episodes of one (task, init, Delta) of one column
  double ok = 0.0;
  int n = 0;
  double Rate() const { return ok / n; }
};

using PointKey3 = std::tuple<std::string, int, int>;  // task, init state, Delta
using Column = std::map<PointKey3, Outcome>;

Gap MakeGap(const std::string& suite, const std::string& ref, int delta, const Moments& d,
            const Moments& rate) {
  Gap g;
  g.suite = suite;
  g.reference = ref;
  g.delta = delta;
  g.pairs = d.n;
  g.method_rate = rate.Mean();
  g.diff = d.Mean();
  g.low = g.diff - kZ95 * d.Se();
  g.high = g.diff + kZ95 * d.Se();
  return g;
}

std::string Cell(const Gap& g) {
  return StrCat(FormatNumber("%+.1f", g.diff), " [", FormatNumber("%+.1f", g.low), ", ",
                FormatNumber("%+.1f", g.high), "]");
}
std::string DeltaLabel(int delta) { return delta < 0 ? "Avg" : std::to_string(delta); }
// Delta rows ascending, the Avg row (-1) last.
int RowOrder(int delta) { return delta < 0 ? 1 << 30 : delta; }

}  // namespace

std::vector<Gap> PairedGaps(const std::vector<EpisodeRecord>& records, const GapOptions& options) {
  std::map<std::string, std::map<std::string, Column>> columns;  // column -> suite -> points
  std::vector<std::string> suites;
  for (const auto& r : records) {
    const std::string col = MethodColumn(r);
    const bool is_ref = std::find(options.references.begin(), options.references.end(), col) !=
                        options.references.end();
    if (col != options.method && !is_ref) continue;
    const int delta = col == options.sync_method ? 0 : r.latency_steps;
    Outcome& o = columns[col][r.suite][{r.task, r.init_index, delta}];
    o.ok += r.success ? 1.0 : 0.0;
    ++o.n;
    if (col == options.method) AddUnique(suites, r.suite);
  }
  std::vector<Gap> gaps;
  for (const auto& suite : suites) {
    const Column& mine = columns[options.method][suite];
    std::set<int> deltas;
    for (const auto& [k, o] : mine) deltas.insert(std::get<2>(k));
    for (const auto& ref : options.references) {
      if (ref == options.method) continue;
      const auto rc = columns.find(ref);
      if (rc == columns.end() || rc->second.count(suite) == 0) continue;
      const Column& theirs = rc->second.at(suite);
      const bool flat = ref == options.sync_method;
      std::map<int, Moments> diff, rate;
      std::map<std::pair<std::string, int>, std::pair<Moments, Moments>> per_pair;
      for (const auto& [k, o] : mine) {
        const auto& [task, init, delta] = k;
        const auto it = theirs.find(flat ? PointKey3{task, init, 0} : k);
        if (it == theirs.end()) continue;
        const double d = 100.0 * (o.Rate() - it->second.Rate());
        diff[delta].Add(d);
        rate[delta].Add(100.0 * o.Rate());
        per_pair[{task, init}].first.Add(d);
        per_pair[{task, init}].second.Add(100.0 * o.Rate());
      }
      for (const auto& [delta, m] : diff)
        gaps.push_back(MakeGap(suite, ref, delta, m, rate[delta]));
      Moments avg, avg_rate;
      for (const auto& [pair, dm] : per_pair) {
        if (dm.first.n != static_cast<long long>(deltas.size())) continue;  // Delta missing
        avg.Add(dm.first.Mean());
        avg_rate.Add(dm.second.Mean());
      }
      if (avg.n > 0 && deltas.size() > 1) gaps.push_back(MakeGap(suite, ref, -1, avg, avg_rate));
    }
  }
  if (suites.size() < 2) return gaps;
  // The mean of the suites, where every suite has the cell.
  std::map<std::pair<std::string, int>, std::vector<const Gap*>> cells;
  for (const auto& g : gaps) cells[{g.reference, g.delta}].push_back(&g);
  std::vector<Gap> mean;
  for (const auto& ref : options.references) {
    std::vector<std::pair<int, const std::vector<const Gap*>*>> rows;
    for (const auto& [key, list] : cells) {
      if (key.first == ref && list.size() == suites.size()) rows.push_back({key.second, &list});
    }
    std::sort(rows.begin(), rows.end(),
              [](const auto& a, const auto& b) { return RowOrder(a.first) < RowOrder(b.first); });
    for (const auto& [delta, list] : rows) {
      Gap g;
      g.suite = "mean";
      g.reference = ref;
      g.delta = delta;
      double var = 0.0;
      for (const Gap* s : *list) {
        g.pairs += s->pairs;
        g.method_rate += s->method_rate / list->size();
        g.diff += s->diff / list->size();
        const double se = (s->high - s->low) / (2.0 * kZ95);
        var += se * se;
      }
      const double se = std::sqrt(var) / list->size();
      g.low = g.diff - kZ95 * se;
      g.high = g.diff + kZ95 * se;
      mean.push_back(g);
    }
  }
  gaps.insert(gaps.end(), mean.begin(), mean.end());
  return gaps;
}

std::string RenderGapsMarkdown(const std::vector<Gap>& gaps, const GapOptions& options) {
  std::vector<std::string> suites;
  std::map<std::string, std::vector<std::string>> refs;  // suite -> references present
  std::map<std::tuple<std::string, std::string, int>, const Gap*> at;
  std::map<std::string, std::vector<int>> rows;  // suite -> Delta rows in order
  for (const auto& g : gaps) {
    AddUnique(suites, g.suite);
    AddUnique(refs[g.suite], g.reference);
    AddUnique(rows[g.suite], g.delta);
    at[{g.suite, g.reference, g.delta}] = &g;
  }
  std::string md;
  for (const auto& suite : suites) {
    auto& d = rows[suite];
    std::stable_sort(d.begin(), d.end(), [](int a, int b) { return RowOrder(a) < RowOrder(b); });
    md += StrCat("### ", suite == "mean" ? std::string("Mean of the suites") : suite, "\n\n| Δ | ",
                 options.method, " % |");
    std::string sep = "|---|---|";
    for (const auto& ref : refs[suite]) {
      md += " − " + ref + " |";
      sep += "---|";
    }
    md += "\n" + sep + "\n";
    for (int delta : d) {
      const Gap* first = nullptr;
      std::string cells;
      for (const auto& ref : refs[suite]) {
        const auto it = at.find({suite, ref, delta});
        if (it == at.end()) {
          cells += " - |";
          continue;
        }
        if (first == nullptr) first = it->second;
        cells += " " + Cell(*it->second) + " |";
      }
      md += StrCat("| ", DeltaLabel(delta), " | ",
                   FormatNumber("%.1f", first ? first->method_rate : 0.0), " |", cells, "\n");
    }
    // Where the target stands: within the margin of sync at each Delta, ahead on the average.
    std::string verdict;
    for (const auto& ref : refs[suite]) {
      if (ref == options.sync_method) {
        std::string met;
        int n = 0, k = 0;
        for (int delta : d) {
          const auto it = at.find({suite, ref, delta});
          if (delta < 0 || it == at.end()) continue;
          ++n;
          if (it->second->diff >= -options.margin_points) {
            ++k;
            met += StrCat(met.empty() ? "" : ", ", delta);
          }
        }
        verdict += StrCat(verdict.empty() ? "" : "; ", "within ",
                          FormatNumber("%g", options.margin_points), " points of ", ref, " at ", k,
                          " of ", n, " Δ", met.empty() ? std::string() : " (" + met + ")");
      } else {
        const auto it = at.find({suite, ref, -1});
        if (it == at.end()) continue;
        const Gap& g = *it->second;
        verdict += StrCat(verdict.empty() ? "" : "; ", "ahead of ", ref,
                          " on the Δ average: ", g.diff > 0 ? "yes" : "no",
                          g.low > 0 || g.high < 0 ? "" : " (interval spans 0)");
      }
    }
    md += StrCat("\n", options.method, ": ", verdict, ".\n\n");
  }
  return md;
}

std::string RenderGapsCsv(const std::vector<Gap>& gaps) {
  std::string csv = "suite,reference,latency_steps,pairs,method_rate,diff_points,low,high\n";
  for (const auto& g : gaps) {
    csv +=
        StrCat(g.suite, ",", g.reference, ",", g.delta < 0 ? "avg" : std::to_string(g.delta), ",",
               g.pairs, ",", FormatNumber("%.4f", g.method_rate), ",", FormatNumber("%.4f", g.diff),
               ",", FormatNumber("%.4f", g.low), ",", FormatNumber("%.4f", g.high), "\n");
  }
  return csv;
}

}  // namespace foresight
