// Setting a run directory's records of some methods aside, so that a resumed sweep runs them
// again: what `foresight eval --rerun-changed` does for the methods whose checkpoint changed.
//
// Nothing is deleted: the records move to <dir>/superseded/<log file name>, appended, in the
// order they had (read them with ReadEpisodeLog). The sweep never reads that folder.
#ifndef FORESIGHT_BENCH_SWEEP_SUPERSEDE_H_
#define FORESIGHT_BENCH_SWEEP_SUPERSEDE_H_

#include <set>
#include <string>

namespace foresight {

struct SupersedeSummary {
  long long moved = 0;  // records set aside
  long long kept = 0;   // records left in place
};

// For every episodes*.jsonl of `dir`: appends the records whose method is in `methods` to
// superseded/<same name> (flushed before the log changes), then rewrites the log atomically
// with the other records, byte for byte as they were. A truncated last line (an interrupted
// write) is dropped. Only while no other process writes to `dir`. Throws foresight::Error
// naming the file on a bad line or a failed write; a failure part way leaves every record in
// the log or in superseded/ (possibly in both), so running it again completes the move.
SupersedeSummary SupersedeMethods(const std::string& dir, const std::set<std::string>& methods);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_SWEEP_SUPERSEDE_H_
