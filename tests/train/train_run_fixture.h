// A gtest fixture for training runs: the synthetic fixture demos, a scratch directory per
// test, the tiny training config with overrides, and run options writing into the directory.
#ifndef FORESIGHT_TESTS_TRAIN_TRAIN_RUN_FIXTURE_H_
#define FORESIGHT_TESTS_TRAIN_TRAIN_RUN_FIXTURE_H_

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/paths.h"
#include "policy/correction/correction.h"
#include "policy/pi05/pi05_model.h"
#include "policy/train/checkpoint.h"
#include "policy/train/trainer.h"
#include "tests/train/fixture.h"

namespace foresight::train::testing {

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A trained checkpoint's model and correction module, loaded as the trainer loads init_from.
inline std::pair<pi05::Pi05Model, correction::FutureCorrection> LoadModelAndCorrection(
    const std::string& dir) {
  CheckpointInfo info = ReadCheckpointInfo(dir);
  const auto& c = info.model_config;
  pi05::Pi05Model m(c);
  correction::FutureCorrection corr(c.correction, c.vlm.width, c.expert.width, c.action_dim,
                                    c.proprio_dim);
  LoadCheckpointWeights(info, c, *m, corr.get());
  return {m, corr};
}

class TrainRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    source_ = std::make_unique<InMemoryDemoSource>(MakeFixture(2, 3, 24));
    dir_ =
        std::filesystem::temp_directory_path() /
        ("foresight_train_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  TrainConfig Config(std::vector<std::string> sets = {}) {
    return LoadTrainConfig(RepoPath("tests/train/data/tiny_train.yaml"), sets);
  }
  RunOptions Opts(const std::string& name) {
    RunOptions o;
    o.out_dir = (dir_ / name).string();
    o.progress = false;
    o.command_line = "test";
    return o;
  }
  // Trains `cfg` uninterrupted (run "full") and stopped after `stop_at` steps then resumed (run
  // "split"), and expects the two exports byte-identical.
  void ExpectResumeEqualsUninterrupted(const TrainConfig& cfg, std::int64_t stop_at) {
    Train(cfg, *source_, Opts("full"));
    RunOptions first = Opts("split");
    first.stop_at_step = stop_at;
    EXPECT_FALSE(Train(cfg, *source_, first).finished);
    RunOptions second = Opts("split");
    second.resume = true;
    const RunSummary b = Train(cfg, *source_, second);
    EXPECT_EQ(b.start_step, stop_at);
    EXPECT_TRUE(b.finished);
    const std::string x = ReadBytes((dir_ / "full/checkpoint/model.safetensors").string());
    ASSERT_FALSE(x.empty());
    EXPECT_TRUE(x == ReadBytes((dir_ / "split/checkpoint/model.safetensors").string()))
        << "the resumed run's export differs from the uninterrupted one's";
  }

  std::unique_ptr<InMemoryDemoSource> source_;
  std::filesystem::path dir_;
};

}  // namespace foresight::train::testing

#endif  // FORESIGHT_TESTS_TRAIN_TRAIN_RUN_FIXTURE_H_
