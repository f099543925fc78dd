// An exclusive advisory lock (flock) on a file, held for the object's lifetime.
//
// The sweep's append-only episode logs and their merge take one, so that two processes never
// write the same file: a second `foresight eval` on one --out and shard (or one started while
// the last is still finishing its episodes) would otherwise repeat episodes, or cut a line
// another process is writing as if it were a crash's partial line.
#ifndef FORESIGHT_CORE_FILE_LOCK_H_
#define FORESIGHT_CORE_FILE_LOCK_H_

#include <string>

namespace foresight {

class FileLock {
 public:
  // Locks `path` (creating an empty file if missing) without waiting; throws foresight::Error
  // naming the file when another process holds it or it cannot be opened. `what` says what the
  // file is, for the message.
  FileLock(const std::string& path, const std::string& what);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace foresight

#endif  // FORESIGHT_CORE_FILE_LOCK_H_
