// Append-only JSON Lines storage of episode records, safe to interrupt.
//
// A sweep appends one line per finished episode and flushes it, so a crash loses at most the
// episode being written. On resume, ReadEpisodeLog() returns the completed episodes and their
// keys (skip those), ignoring a truncated last line, and EpisodeLogWriter cuts that partial line
// off before appending so the file stays valid JSONL.
#ifndef FORESIGHT_BENCH_RECORDS_JSONL_H_
#define FORESIGHT_BENCH_RECORDS_JSONL_H_

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "bench/records/episode_record.h"
#include "core/file_lock.h"

namespace foresight {

struct EpisodeLog {
  std::vector<EpisodeRecord> records;  // in file order
  std::set<std::string> completed;     // EpisodeKey of every record
  bool truncated_tail = false;         // the last line was incomplete and was ignored
  long long valid_bytes = 0;           // length of the file's complete-lines prefix
};

// Reads `path`; a missing file gives an empty log. A last line without its newline that does
// not parse is an interrupted write and is ignored; any other bad line throws foresight::Error
// naming "<path>:<line>". Duplicate keys throw too (a sweep must never repeat an episode).
// A path ending in ".jsonl.gz" is a packed log (gzip; results/full ships its records so) and is
// read whole; its last line must be complete too. Only readers take packed logs: sweeps append
// to plain ones.
EpisodeLog ReadEpisodeLog(const std::string& path);
bool IsPackedLog(const std::string& path);

class EpisodeLogWriter {
 public:
  // Opens `path` for appending (creating it and its parent folder), first cutting off a
  // truncated last line. Holds an exclusive lock on it until destroyed (core/file_lock.h).
  // Throws foresight::Error if it cannot, or when another process is writing the file.
  explicit EpisodeLogWriter(const std::string& path);
  ~EpisodeLogWriter();
  EpisodeLogWriter(const EpisodeLogWriter&) = delete;
  EpisodeLogWriter& operator=(const EpisodeLogWriter&) = delete;

  // Writes one line and flushes it to the OS.
  void Append(const EpisodeRecord& rec);

 private:
  static std::string Prepare(const std::string& path);  // makes the parent folder

  std::string path_;
  FileLock lock_;  // before any read or truncation of the file
  std::FILE* file_ = nullptr;
};

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RECORDS_JSONL_H_
