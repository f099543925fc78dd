#include "core/paths.h"

#include <ftw.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "core/error.h"

#ifndef FORESIGHT_SOURCE_DIR
#error "FORESIGHT_SOURCE_DIR must be defined by the build"
#endif
// Generated at every build by core/git_revision.cmake.
#include "git_revision.inc"

namespace foresight {

std::string RepoRoot() {
  if (const char* env = std::getenv("FORESIGHT_ROOT"); env != nullptr && env[0] != '\0') {
    return env;
  }
  return FORESIGHT_SOURCE_DIR;
}

std::string RepoPath(const std::string& relative) {
  if (!relative.empty() && relative[0] == '/') return relative;
  return RepoRoot() + "/" + relative;
}

std::string GitRevision() { return FORESIGHT_GIT_REVISION; }

namespace {

// nftw is C: its callback reports failure by return value, not by exception.
thread_local std::string failed_path;
thread_local int failed_errno = 0;

int RemoveEntry(const char* path, const struct stat*, int, struct FTW*) {
  if (std::remove(path) == 0) return 0;
  failed_errno = errno;
  failed_path = path;
  return -1;
}

}  // namespace

void RemoveTree(const std::string& path) {
  struct stat st;
  if (lstat(path.c_str(), &st) != 0) {
    FS_CHECK(errno == ENOENT, path, ": cannot remove: ", std::strerror(errno));
    return;
  }
  failed_path.clear();
  failed_errno = 0;
  // Depth first, so directories are empty when their turn comes.
  if (nftw(path.c_str(), RemoveEntry, 16, FTW_DEPTH | FTW_PHYS) != 0) {
    const int err = failed_errno != 0 ? failed_errno : errno;
    throw Error(
        StrCat(failed_path.empty() ? path : failed_path, ": cannot remove: ", std::strerror(err)));
  }
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  const std::string tmp = StrCat(path, ".tmp.", ::getpid(), ".", counter++);
  {
    std::ofstream f(tmp, std::ios::binary);
    FS_CHECK(f.good(), tmp, ": cannot write");
    f << text;
    f.flush();
    FS_CHECK(f.good(), tmp, ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw Error(StrCat(path, ": cannot replace: ", std::strerror(err)));
  }
}

}  // namespace foresight
