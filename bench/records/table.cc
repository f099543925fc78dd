#include "bench/records/table.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/records/wilson.h"
#include "core/format.h"

namespace foresight {
namespace {

// Everything the renderers need, grouped once.
struct TableModel {
  std::vector<std::string> suites;
  std::vector<std::string> columns;  // method columns, Sync excluded
  std::vector<int> deltas;
  std::map<std::tuple<std::string, std::string, int>, TableCell> cells;
  std::map<std::string, TableCell> sync;

  const TableCell* Cell(const std::string& s, const std::string& c, int d) const {
    auto it = cells.find({s, c, d});
    return it == cells.end() ? nullptr : &it->second;
  }
  // Mean over Delta of the cell rates with episodes; pooled counts. Returns false if none.
  bool Average(const std::string& s, const std::string& c, double& mean, TableCell& pooled) const {
    double sum = 0;
    int n = 0;
    pooled = TableCell{};
    for (int d : deltas) {
      const TableCell* cell = Cell(s, c, d);
      if (cell == nullptr || cell->episodes == 0) continue;
      sum += cell->rate();
      ++n;
      pooled.episodes += cell->episodes;
      pooled.successes += cell->successes;
    }
    mean = n == 0 ? 0.0 : sum / n;
    return n > 0;
  }
};

TableModel Build(const std::vector<EpisodeRecord>& records, const TableOptions& opt) {
  TableModel m;
  std::set<int> deltas;
  std::vector<std::string> seen;
  for (const EpisodeRecord& r : records) {
    AddUnique(m.suites, r.suite);
    TableCell* cell;
    if (r.method == opt.sync_method) {
      cell = &m.sync[r.suite];
    } else {
      const std::string col = MethodColumn(r);
      AddUnique(seen, col);
      deltas.insert(r.latency_steps);
      cell = &m.cells[{r.suite, col, r.latency_steps}];
    }
    ++cell->episodes;
    cell->successes += r.success ? 1 : 0;
  }
  m.deltas.assign(deltas.begin(), deltas.end());
  if (opt.methods.empty()) {
    m.columns = seen;
  } else {
    // the requested order, then any column of a listed method (theta variants) in seen order
    for (const std::string& method : opt.methods) {
      for (const std::string& col : seen) {
        if (col == method || col.rfind(method + "@", 0) == 0) AddUnique(m.columns, col);
      }
    }
  }
  return m;
}

std::string Label(const std::string& column, const TableOptions& opt) {
  const size_t at = column.find('@');
  const std::string base = column.substr(0, at);
  auto it = opt.labels.find(base);
  std::string label = it == opt.labels.end() ? base : it->second;
  if (at != std::string::npos) label += " " + column.substr(at + 1);
  return label;
}

std::string MdCell(const TableCell* cell, const TableOptions& opt) {
  if (cell == nullptr || cell->episodes == 0) return "-";
  std::string s = FormatNumber("%.1f", 100.0 * cell->rate());
  if (opt.show_counts) s += " (" + std::to_string(cell->episodes) + ")";
  return s;
}

}  // namespace

std::string MethodColumn(const EpisodeRecord& rec) {
  if (!rec.theta) return rec.method;
  return rec.method + "@theta=" + FormatNumber("%g", *rec.theta);
}

std::string RenderTableMarkdown(const std::vector<EpisodeRecord>& records,
                                const TableOptions& opt) {
  const TableModel m = Build(records, opt);
  // Sync has no Δ: it gets its own column per suite, filled in the Sync row only, so its value
  // never sits under a method's header.
  const bool has_sync = !m.sync.empty();
  auto sync_of = [&](const std::string& suite) -> const TableCell* {
    auto it = m.sync.find(suite);
    return it == m.sync.end() ? nullptr : &it->second;
  };
  std::ostringstream os;
  os << "| Δ |";
  for (const auto& s : m.suites) {
    if (has_sync) os << " " << s << " Sync |";
    for (const auto& c : m.columns) os << " " << s << " " << Label(c, opt) << " |";
  }
  os << "\n|---|";
  const size_t per_suite = m.columns.size() + (has_sync ? 1 : 0);
  for (size_t i = 0; i < m.suites.size() * per_suite; ++i) os << "---|";
  os << "\n";
  if (has_sync) {
    os << "| Sync |";
    for (const auto& s : m.suites) {
      os << " " << MdCell(sync_of(s), opt) << " |";
      for (size_t k = 0; k < m.columns.size(); ++k) os << "  |";
    }
    os << "\n";
  }
  for (int d : m.deltas) {
    os << "| " << d << " |";
    for (const auto& s : m.suites) {
      if (has_sync) os << "  |";
      for (const auto& c : m.columns) os << " " << MdCell(m.Cell(s, c, d), opt) << " |";
    }
    os << "\n";
  }
  os << "| Avg |";
  for (const auto& s : m.suites) {
    if (has_sync) {
      const TableCell* c = sync_of(s);
      os << " "
         << (c == nullptr || c->episodes == 0 ? "-" : FormatNumber("%.1f", 100.0 * c->rate()))
         << " |";
    }
    for (const auto& c : m.columns) {
      double mean;
      TableCell pooled;
      os << " " << (m.Average(s, c, mean, pooled) ? FormatNumber("%.1f", 100.0 * mean) : "-")
         << " |";
    }
  }
  os << "\n";
  if (opt.show_counts) os << "\nSuccess rate in %; (n) = episodes per cell.\n";
  return os.str();
}

std::string RenderTableCsv(const std::vector<EpisodeRecord>& records, const TableOptions& opt) {
  const TableModel m = Build(records, opt);
  std::ostringstream os;
  os << "suite,method,latency_steps,episodes,successes,success_rate,wilson_low,wilson_high\n";
  auto row = [&](const std::string& s, const std::string& method, const std::string& delta,
                 long long n, long long k, double rate) {
    const Interval ci = WilsonInterval(k, n);
    os << s << "," << method << "," << delta << "," << n << "," << k << ","
       << FormatNumber("%.6f", rate) << "," << FormatNumber("%.6f", ci.low) << ","
       << FormatNumber("%.6f", ci.high) << "\n";
  };
  for (const auto& s : m.suites) {
    auto it = m.sync.find(s);
    if (it != m.sync.end()) {
      row(s, opt.sync_method, "sync", it->second.episodes, it->second.successes, it->second.rate());
    }
    for (const auto& c : m.columns) {
      for (int d : m.deltas) {
        const TableCell* cell = m.Cell(s, c, d);
        if (cell != nullptr)
          row(s, c, std::to_string(d), cell->episodes, cell->successes, cell->rate());
      }
      double mean;
      TableCell pooled;
      if (m.Average(s, c, mean, pooled)) row(s, c, "avg", pooled.episodes, pooled.successes, mean);
    }
  }
  return os.str();
}

}  // namespace foresight
