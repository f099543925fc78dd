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

}  // namespace foresight

#endif  // FORESIGHT_CORE_PATHS_H_
