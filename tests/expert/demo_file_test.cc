// HDF5 demo files: exact round trip, and clear errors for missing, corrupt or incomplete files.
#include "sim/demos/demo_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/error.h"

namespace foresight::sim {
namespace {

namespace fs = std::filesystem;

DemoEpisode MakeDemo(int n, int size, int seed) {
  DemoEpisode e;
  e.num_samples = n;
  e.init_index = seed;
  e.image_size = size;
  e.state_dim = 5;
  for (int i = 0; i < n * size * size * 3; ++i) {
    e.agentview_rgb.push_back(static_cast<std::uint8_t>((i * 7 + seed) & 0xFF));
    e.eye_in_hand_rgb.push_back(static_cast<std::uint8_t>((i * 13 + seed) & 0xFF));
  }
  auto fill = [&](std::vector<double>& v, int k, double base) {
    for (int i = 0; i < n * k; ++i) v.push_back(base + 0.1234567890123 * i - 1e-9 * seed);
  };
  fill(e.ee_pos, 3, 1.0);
  fill(e.ee_ori, 3, -3.1);
  fill(e.gripper_states, 2, 0.04);
  fill(e.joint_states, 7, 0.5);
  fill(e.actions, 7, -1.0);
  fill(e.states, 5, 10.0);
  e.rewards.assign(n, 0.0);
  e.dones.assign(n, 0);
  e.rewards.back() = 1;
  e.dones.back() = 1;
  return e;
}

DemoFileInfo MakeInfo() {
  DemoFileInfo info;
  info.language_instruction = "put the bowl on the plate";
  info.suite = "libero_goal";
  info.task_id = "libero_goal/08_bowl_on_plate";
  info.task_index = 8;
  info.arena = "tabletop";
  info.image_size = 8;
  info.git_revision = "abc123";
  info.env_args = "{\"k\": 1}";
  return info;
}

fs::path TempDir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("foresight_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(DemoFile, RoundTripIsExact) {
  const fs::path dir = TempDir("demo_rt");
  const std::string path = (dir / "t_demo.hdf5").string();
  std::vector<DemoEpisode> demos = {MakeDemo(5, 8, 1), MakeDemo(3, 8, 2)};
  demos[1].perturbed = {0, 1, 0};  // a noisy demo's flags round-trip; a clean one has none
  WriteDemoFile(path, MakeInfo(), demos);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  DemoReader r(path);
  EXPECT_EQ(r.info(), MakeInfo());
  ASSERT_EQ(r.demos().size(), 2u);
  EXPECT_EQ(r.demos()[0], "demo_0");
  EXPECT_TRUE(r.Read("demo_0") == demos[0]);
  EXPECT_TRUE(r.Read("demo_1") == demos[1]);
  EXPECT_TRUE(r.Read("demo_0").perturbed.empty());
  EXPECT_THROW(r.Read("demo_2"), Error);
  fs::remove_all(dir);
}

// `foresight demos --jobs N` writes and merges files from N threads at once (core/hdf5_lock.h).
TEST(DemoFile, ConcurrentWritersAndReadersRoundTrip) {
  const fs::path dir = TempDir("concurrent");
  constexpr int kThreads = 16, kFilesPerThread = 10;
  std::vector<std::thread> threads;
  std::vector<int> mismatches(kThreads, 0);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kFilesPerThread; ++i) {
        const int seed = t * 100 + i;
        const std::string path = (dir / ("f" + std::to_string(seed) + ".hdf5")).string();
        const DemoEpisode demo = MakeDemo(20, 24, seed);
        WriteDemoFile(path, MakeInfo(), {demo, demo});
        DemoReader r(path);
        for (const std::string& name : r.demos()) mismatches[t] += !(r.Read(name) == demo);
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
  fs::remove_all(dir);
}

TEST(DemoFile, ReaderRejectsMissingCorruptAndIncompleteFiles) {
  const fs::path dir = TempDir("demo_bad");
  try {
    DemoReader r((dir / "nope.hdf5").string());
    FAIL() << "missing file accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  // Truncated copy of a valid file.
  const std::string good = (dir / "good.hdf5").string();
  WriteDemoFile(good, MakeInfo(), {MakeDemo(4, 8, 3)});
  const std::string bad = (dir / "bad.hdf5").string();
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(bad, std::ios::binary).write(bytes.data(), bytes.size() / 3);
  }
  EXPECT_THROW(
      {
        DemoReader r(bad);
        r.Read(r.demos().at(0));
      },
      Error);
  // Garbage.
  const std::string junk = (dir / "junk.hdf5").string();
  std::ofstream(junk) << "not an hdf5 file";
  try {
    DemoReader r(junk);
    FAIL() << "garbage accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.hdf5"), std::string::npos) << e.what();
  }
  // A writer abandoned before Finish leaves nothing behind.
  {
    DemoFileWriter w((dir / "partial.hdf5").string(), MakeInfo());
    w.Append(MakeDemo(2, 8, 4));
  }
  EXPECT_FALSE(fs::exists(dir / "partial.hdf5"));
  EXPECT_FALSE(fs::exists(dir / "partial.hdf5.tmp"));
  fs::remove_all(dir);
}

TEST(DemoFile, WriterRejectsInconsistentArrays) {
  const fs::path dir = TempDir("demo_inc");
  DemoEpisode e = MakeDemo(3, 8, 5);
  e.actions.pop_back();
  DemoFileWriter w((dir / "x.hdf5").string(), MakeInfo());
  EXPECT_THROW(w.Append(e), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace foresight::sim
