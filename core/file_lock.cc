#include "core/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace foresight {

FileLock::FileLock(const std::string& path, const std::string& what) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  FS_CHECK(fd_ >= 0, path, ": cannot open the ", what, " to lock it: ", std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    FS_CHECK(err != EWOULDBLOCK, path, ": another process is writing this ", what,
             " (a second run on the same --out and shard?); wait for it to finish, or use "
             "another --out or --shard");
    throw Error(StrCat(path, ": cannot lock the ", what, ": ", std::strerror(err)));
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace foresight
