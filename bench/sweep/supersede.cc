#include "bench/sweep/supersede.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "bench/records/jsonl.h"
#include "bench/sweep/sweep_run.h"
#include "core/error.h"
#include "core/file_lock.h"
#include "core/paths.h"

namespace foresight {

namespace fs = std::filesystem;

SupersedeSummary SupersedeMethods(const std::string& dir, const std::set<std::string>& methods) {
  SupersedeSummary sum;
  for (const std::string& path : RunLogFiles(dir)) {
    FS_CHECK(!IsPackedLog(path), path, ": a packed episode log cannot be rewritten; unpack it");
    const FileLock lock(path, "episode log");  // no run appends while it is rewritten
    const EpisodeLog log = ReadEpisodeLog(path);
    std::ifstream in(path, std::ios::binary);
    FS_CHECK(in.good(), path, ": cannot read");
    std::string text(static_cast<size_t>(log.valid_bytes), '\0');
    in.read(text.data(), log.valid_bytes);
    FS_CHECK(in.gcount() == log.valid_bytes, path, ": changed while being read");
    // ReadEpisodeLog accepted every complete line as one record, in file order, so line i is
    // records[i]: the raw lines move, not a re-serialisation of them.
    std::string keep, move;
    std::istringstream lines(text);
    size_t i = 0;
    for (std::string line; std::getline(lines, line); ++i) {
      FS_CHECK(i < log.records.size(), path, ":", i + 1, ": more lines than records");
      const bool set_aside = methods.count(log.records[i].method) == 1;
      (set_aside ? move : keep) += line + "\n";
      ++(set_aside ? sum.moved : sum.kept);
    }
    FS_CHECK(i == log.records.size(), path, ": ", log.records.size(), " records but ", i, " lines");
    if (move.empty() && !log.truncated_tail) continue;
    if (!move.empty()) {
      const fs::path aside = fs::path(dir) / "superseded" / fs::path(path).filename();
      fs::create_directories(aside.parent_path());
      std::ofstream out(aside, std::ios::binary | std::ios::app);
      out << move;
      out.flush();
      FS_CHECK(out.good(), aside.string(), ": cannot write the superseded records");
    }
    WriteFileAtomically(path, keep);
  }
  return sum;
}

}  // namespace foresight
