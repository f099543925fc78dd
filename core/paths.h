// Where foresight finds its data files (scenes/, configs/) and writes results.
#ifndef FORESIGHT_CORE_PATHS_H_
#define FORESIGHT_CORE_PATHS_H_

#include <string>

namespace foresight {

// The repository root: $FORESIGHT_ROOT if set, else the source directory the binary was
// configured from (baked in at build time), so binaries run from any directory.
std::string RepoRoot();

// RepoRoot() + "/" + relative, unless `relative` is already absolute.
std::string RepoPath(const std::string& relative);

// The git revision the binary was built from ("unknown" outside a git checkout).
std::string GitRevision();

// Deletes `path` and everything under it, symlinks not followed; nothing to do if it does not
// exist. Throws foresight::Error naming the entry it could not remove. Use it instead of
// std::filesystem::remove_all: on the GPU machine the pip package's libtorch.so exports its own
// std::filesystem::remove_all, the binary binds to it, and it calls a null function pointer
// (the demo crash, one per task, found by session 6's probe).
void RemoveTree(const std::string& path);

// Writes `text` to a temporary file beside `path` (named by process id and a counter), then
// renames it over `path`: a reader, e.g. another sweep shard starting in the same directory,
// sees the old file or the whole new one, never a half-written one. Throws foresight::Error
// naming the path on failure.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace foresight

#endif  // FORESIGHT_CORE_PATHS_H_
