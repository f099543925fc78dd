// RemoveTree: deletes a whole tree (files, nested directories, a symlink without following it),
// is a no-op for a missing path, and names the entry it cannot remove.
#include "core/paths.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace foresight {
namespace {

namespace fs = std::filesystem;

TEST(RemoveTree, DeletesNestedFilesAndDirectoriesButNotLinkTargets) {
  const fs::path root = fs::temp_directory_path() / ("fs_rmtree_" + std::to_string(getpid()));
  const fs::path keep = root.string() + "_keep";
  fs::create_directories(root / "a" / "b");
  fs::create_directories(keep);
  std::ofstream(root / "a" / "b" / "x.hdf5") << "x";
  std::ofstream(root / "y") << "y";
  std::ofstream(keep / "z") << "z";
  fs::create_directory_symlink(keep, root / "link");
  RemoveTree(root.string());
  EXPECT_FALSE(fs::exists(root));
  EXPECT_TRUE(fs::exists(keep / "z"));
  RemoveTree(root.string());  // missing: nothing to do
  RemoveTree(keep.string());
  EXPECT_FALSE(fs::exists(keep));
}

TEST(RemoveTree, NamesWhatItCannotRemove) {
  if (geteuid() == 0) GTEST_SKIP() << "root may remove anything";
  const fs::path root = fs::temp_directory_path() / ("fs_rmtree_ro_" + std::to_string(getpid()));
  fs::create_directories(root / "locked");
  std::ofstream(root / "locked" / "f") << "f";
  chmod((root / "locked").c_str(), 0500);
  try {
    RemoveTree(root.string());
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("locked/f: cannot remove"), std::string::npos) << e.what();
  }
  chmod((root / "locked").c_str(), 0700);
  RemoveTree(root.string());
  EXPECT_FALSE(fs::exists(root));
}

}  // namespace
}  // namespace foresight
