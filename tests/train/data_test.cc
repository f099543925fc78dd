// Torch-free tests of the training data pipeline: alignment of VLASH offsets and correction
// deltas, batch determinism, config errors, HDF5 reading.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>

#include "core/error.h"
#include "core/paths.h"
#include "policy/pi05/config.h"
#include "policy/train/augment.h"
#include "policy/train/batch_maker.h"
#include "policy/train/batch_queue.h"
#include "policy/train/demo_source.h"
#include "policy/train/samplers.h"
#include "policy/train/train_config.h"
#include "tests/train/fixture.h"

namespace foresight::train {
namespace {

TEST(SamplersTest, BcTargetsStartAtTAndMaskPastTheEnd) {
  SampleAlignment s = AlignBc(3, 7, 10, 5);
  EXPECT_EQ(s.image_t, 7);
  EXPECT_EQ(s.state_t, 7);
  EXPECT_EQ(s.target_frames, (std::vector<int>{7, 8, 9, 9, 9}));
  EXPECT_EQ(s.step_valid, (std::vector<std::uint8_t>{1, 1, 1, 0, 0}));
}

// A perturbed frame's executed action was not its label, so every later target in the chunk
// is the expert's answer to noise the sample's input never showed; the frame's own stays.
TEST(SamplersTest, PerturbationMasksOnlyTheTargetsAfterIt) {
  const std::vector<std::uint8_t> perturbed = {0, 0, 0, 1, 1, 0, 0, 0, 0, 0};
  SampleAlignment s = AlignBc(0, 1, 10, 5);
  MaskAfterPerturbation(perturbed, s);
  EXPECT_EQ(s.step_valid, (std::vector<std::uint8_t>{1, 1, 1, 0, 0}));
  s = AlignBc(0, 4, 10, 5);  // starts on the burst's last frame
  MaskAfterPerturbation(perturbed, s);
  EXPECT_EQ(s.step_valid, (std::vector<std::uint8_t>{1, 0, 0, 0, 0}));
  s = AlignBc(0, 5, 10, 5);  // the recovery after it: all kept
  MaskAfterPerturbation(perturbed, s);
  EXPECT_EQ(s.step_valid, (std::vector<std::uint8_t>{1, 1, 1, 1, 1}));
  s = AlignBc(0, 7, 10, 5);  // past the end stays masked; no flags = nothing more masked
  MaskAfterPerturbation({}, s);
  EXPECT_EQ(s.step_valid, (std::vector<std::uint8_t>{1, 1, 1, 0, 0}));
}

TEST(SamplersTest, VlashShiftsStateAndTargetsButNotImages) {
  SampleAlignment s = AlignVlash(0, 4, 3, 20, 4);
  EXPECT_EQ(s.image_t, 4);
  EXPECT_EQ(s.state_t, 7);
  EXPECT_EQ(s.target_start, 7);
  EXPECT_EQ(s.target_frames, (std::vector<int>{7, 8, 9, 10}));
  // The offset is clamped so the state stays inside the episode.
  SampleAlignment e = AlignVlash(0, 18, 5, 20, 4);
  EXPECT_EQ(e.state_t, 19);
  EXPECT_EQ(e.offset, 1);
}

TEST(SamplersTest, CorrectionAlignsFutureCommittedAndTargets) {
  SampleAlignment s = AlignCorrection(2, 5, 3, 30, 4);
  EXPECT_EQ(s.image_t, 5);
  EXPECT_EQ(s.state_t, 5);
  EXPECT_EQ(s.future_image_t, 8);
  EXPECT_EQ(s.committed_frames, (std::vector<int>{5, 6, 7}));
  EXPECT_EQ(s.target_frames, (std::vector<int>{8, 9, 10, 11}));
  EXPECT_THROW(AlignCorrection(0, 8, 2, 10, 4), Error);
}

TEST(SamplersTest, DeltaIsUniformAndAlwaysFits) {
  FrameSampler sampler({0, 1}, {12, 30});
  Rng rng(3);
  std::vector<int> counts(11, 0);
  for (int i = 0; i < 20000; ++i) {
    auto [e, t, d] = sampler.DrawWithDelta(rng, 10);
    ASSERT_GE(d, 1);
    ASSERT_LE(d, 10);
    ASSERT_LT(t + d, sampler.length(e));
    counts[d]++;
  }
  for (int d = 1; d <= 10; ++d) EXPECT_NEAR(counts[d], 2000, 200) << "delta " << d;
}

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = std::make_unique<InMemoryDemoSource>(testing::MakeFixture(2, 3, 25));
    cfg_ = LoadTrainConfig(RepoPath("tests/train/data/tiny_train.yaml"));
    model_ = pi05::Pi05Config{};
    model_.vision.image_size_px = 32;
    model_.num_cameras = 2;
    model_.max_token_len = 8;
    model_.vocab_size = 64;
    model_.chunk_len = 6;
    model_.correction.max_prefix_len = 6;
    tok_ = text::LoadTokenizerConfig(RepoPath("tests/train/data/tiny_tokenizer.yaml"));
    episodes_ = TrainEpisodes(*source_, 1);
    stats_ = ComputeDemoNormStats(*source_, episodes_);
  }
  std::unique_ptr<InMemoryDemoSource> source_;
  TrainConfig cfg_;
  pi05::Pi05Config model_;
  text::TokenizerConfig tok_;
  std::vector<int> episodes_;
  preprocess::NormStatsSet stats_;
};

TEST_F(BatchTest, HeldOutSplitIsPerTask) {
  EXPECT_EQ(episodes_, (std::vector<int>{0, 1, 3, 4}));
  EXPECT_EQ(HeldOutEpisodes(*source_, 1), (std::vector<int>{2, 5}));
}

TEST_F(BatchTest, VlashBatchHoldsStateAndTargetsFromTPlusK) {
  cfg_.mode = TrainMode::kVlash;
  cfg_.max_offset = 5;
  BatchMaker maker(*source_, episodes_, cfg_, model_, stats_, tok_);
  Batch b = maker.Make(3);
  bool saw_offset = false;
  for (int i = 0; i < b.size; ++i) {
    const SampleAlignment& s = b.samples[i];
    const DemoEpisode& ep = source_->episode(s.episode);
    EXPECT_EQ(s.state_t, s.image_t + s.offset);
    saw_offset |= s.offset > 0;
    auto q = StateToModel(ep.proprio[s.state_t], stats_.at("state"), model_.proprio_dim);
    for (int j = 0; j < model_.proprio_dim; ++j)
      EXPECT_FLOAT_EQ(b.state[i * model_.proprio_dim + j], q[j]);
    for (int h = 0; h < model_.chunk_len; ++h) {
      auto a = ActionToModel(ep.actions[std::min(s.state_t + h, ep.length() - 1)],
                             stats_.at("actions"), model_.action_dim);
      EXPECT_FLOAT_EQ(b.actions[(i * model_.chunk_len + h) * model_.action_dim], a[0]);
    }
  }
  // Over many steps some offset is non-zero.
  for (int step = 0; step < 20 && !saw_offset; ++step)
    for (const auto& s : maker.Make(step).samples) saw_offset |= s.offset > 0;
  EXPECT_TRUE(saw_offset);
}

TEST_F(BatchTest, CorrectionBatchHoldsCommittedActionsAndDelta) {
  cfg_.mode = TrainMode::kCorrectionStage2;
  cfg_.init_from = "x";
  BatchMaker maker(*source_, episodes_, cfg_, model_, stats_, tok_);
  Batch b = maker.Make(1);
  const int K = model_.correction.max_prefix_len, A = model_.action_dim;
  for (int i = 0; i < b.size; ++i) {
    const SampleAlignment& s = b.samples[i];
    const DemoEpisode& ep = source_->episode(s.episode);
    EXPECT_EQ(b.delta[i], s.offset);
    for (int k = 0; k < K; ++k) {
      EXPECT_EQ(b.committed_mask[i * K + k], k < s.offset ? 1 : 0);
      if (k < s.offset) {
        auto a = ActionToModel(ep.actions[s.image_t + k], stats_.at("actions"), A);
        EXPECT_FLOAT_EQ(b.committed[(i * K + k) * A + 1], a[1]);
      }
    }
    EXPECT_EQ(s.target_start, s.image_t + s.offset);
  }
}

// correction.future_state: stage 1's expert gets the state at t + delta (images stay at t);
// stage 2's correction module keeps q_t, and so does stage 1's module_state.
TEST_F(BatchTest, FutureStateShiftsOnlyStage1sState) {
  cfg_.init_from = "x";
  cfg_.future_state = true;
  for (TrainMode mode : {TrainMode::kCorrectionStage1, TrainMode::kCorrectionStage2}) {
    cfg_.mode = mode;
    BatchMaker maker(*source_, episodes_, cfg_, model_, stats_, tok_);
    const Batch b = maker.Make(2);
    for (int i = 0; i < b.size; ++i) {
      const SampleAlignment& s = b.samples[i];
      const int want = mode == TrainMode::kCorrectionStage1 ? s.image_t + s.offset : s.image_t;
      EXPECT_EQ(s.state_t, want);
      const int P = model_.proprio_dim;
      auto q = StateToModel(source_->episode(s.episode).proprio[want], stats_.at("state"), P);
      EXPECT_FLOAT_EQ(b.state[i * P], q[0]);
      // the correction module's own input stays at the image frame in both stages
      auto q_t =
          StateToModel(source_->episode(s.episode).proprio[s.image_t], stats_.at("state"), P);
      for (int j = 0; j < P; ++j) EXPECT_FLOAT_EQ(b.module_state[i * P + j], q_t[j]);
    }
  }
}

TEST_F(BatchTest, PerturbedDemosMaskBcTargetsAndCorrectionRefusesThem) {
  std::vector<DemoEpisode> eps = testing::MakeFixture(2, 3, 25);
  for (auto& e : eps) {
    e.perturbed.assign(e.length(), 0);
    for (int t = 10; t < 13; ++t) e.perturbed[t] = 1;
  }
  InMemoryDemoSource noisy(eps);
  EXPECT_NE(noisy.Fingerprint(), source_->Fingerprint());
  BatchMaker maker(noisy, episodes_, cfg_, model_, stats_, tok_);
  const int H = model_.chunk_len;
  int masked = 0;
  for (int step = 0; step < 10; ++step) {
    const Batch b = maker.Make(step);
    for (int i = 0; i < b.size; ++i) {
      const SampleAlignment& s = b.samples[i];
      for (int h = 0; h < H; ++h) {
        const int f = s.target_start + h;
        // a flagged frame (10, 11, 12) in [target_start, f)
        const bool after_burst = std::max(s.target_start, 10) < std::min(f, 13);
        const bool past_end = f >= 25;
        EXPECT_EQ(b.step_mask[i * H + h], after_burst || past_end ? 0.0f : 1.0f)
            << "start " << s.target_start << " h " << h;
        masked += after_burst && !past_end;
      }
    }
  }
  EXPECT_GT(masked, 0);
  cfg_.mode = TrainMode::kCorrectionStage1;
  cfg_.init_from = "x";
  try {
    BatchMaker bad(noisy, episodes_, cfg_, model_, stats_, tok_);
    FAIL() << "correction training accepted noisy demos";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs clean demos"), std::string::npos) << e.what();
  }
}

TEST_F(BatchTest, BatchesDependOnlyOnTheStep) {
  BatchMaker maker(*source_, episodes_, cfg_, model_, stats_, tok_);
  Batch a = maker.Make(5), b = maker.Make(5), c = maker.Make(6);
  EXPECT_EQ(a.images, b.images);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_NE(a.images, c.images);
  // The queue gives the same batches in order with any number of workers.
  BatchQueue q1(maker, 2, 8, 1, 2), q3(maker, 2, 8, 3, 4);
  for (int s = 2; s < 8; ++s) {
    Batch x = q1.Next(), y = q3.Next();
    EXPECT_EQ(x.step, s);
    EXPECT_EQ(y.step, s);
    EXPECT_EQ(x.images, y.images);
    EXPECT_EQ(x.tokens, y.tokens);
  }
}

TEST(AugmentTest, ShiftMovesContentAndReplicatesEdges) {
  ImageU8 im = testing::SquareImage(16, 0, 0, 0);
  ImageU8 s = ShiftImage(im, 2, 1);
  const int c = (7 * 16 + 7) * 3;
  const int moved = ((7 + 1) * 16 + (7 + 2)) * 3;
  EXPECT_EQ(s.pixels[moved], im.pixels[c]);
  EXPECT_EQ(s.pixels[0], im.pixels[0]);
  std::vector<float> v{-1.f, 0.f, 1.f};
  JitterChw(v, 0.0, 2.0);
  EXPECT_FLOAT_EQ(v[0], -1.f);
  EXPECT_FLOAT_EQ(v[1], 0.f);
  EXPECT_FLOAT_EQ(v[2], 1.f);
}

TEST(TrainConfigTest, OverridesAndErrorsNameTheField) {
  const std::string path = RepoPath("tests/train/data/tiny_train.yaml");
  TrainConfig c = LoadTrainConfig(path, {"optim.lr=0.5", "steps=3", "vlash.max_offset=2"});
  EXPECT_DOUBLE_EQ(c.optim.lr, 0.5);
  EXPECT_EQ(c.steps, 3);
  EXPECT_EQ(c.max_offset, 2);
  try {
    LoadTrainConfig(path, {"optim.lrr=1"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lrr"), std::string::npos) << e.what();
  }
  try {
    LoadTrainConfig(path, {"batch_size=-2"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("batch_size"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadTrainConfig(path, {"mode=correction2"}), Error);  // needs init_from
}

// Writes a LIBERO-layout file with the C API.
void WriteDemoFile(const std::string& path, const std::vector<DemoEpisode>& eps) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t data = H5Gcreate2(f, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  {
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const char* s = eps[0].instruction.c_str();
    hid_t a = H5Acreate2(data, "language_instruction", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, &s);
    H5Aclose(a);
    H5Tclose(type);
    H5Sclose(space);
  }
  auto write = [&](hid_t loc, const char* name, hid_t type, std::vector<hsize_t> dims,
                   const void* buf) {
    hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    H5Dclose(d);
    H5Sclose(space);
  };
  for (size_t i = 0; i < eps.size(); ++i) {
    const auto& e = eps[i];
    const hsize_t n = e.length(), h = e.agentview[0].height, w = e.agentview[0].width;
    hid_t g = H5Gcreate2(data, ("demo_" + std::to_string(i)).c_str(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT);
    hid_t obs = H5Gcreate2(g, "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<double> act, pos, ori, grip;
    std::vector<std::uint8_t> av, wr;
    for (hsize_t t = 0; t < n; ++t) {
      act.insert(act.end(), e.actions[t].begin(), e.actions[t].end());
      pos.insert(pos.end(), e.proprio[t].begin(), e.proprio[t].begin() + 3);
      ori.insert(ori.end(), e.proprio[t].begin() + 3, e.proprio[t].begin() + 6);
      grip.insert(grip.end(), e.proprio[t].begin() + 6, e.proprio[t].end());
      av.insert(av.end(), e.agentview[t].pixels.begin(), e.agentview[t].pixels.end());
      wr.insert(wr.end(), e.wrist[t].pixels.begin(), e.wrist[t].pixels.end());
    }
    write(g, "actions", H5T_NATIVE_DOUBLE, {n, 7}, act.data());
    write(obs, "ee_pos", H5T_NATIVE_DOUBLE, {n, 3}, pos.data());
    write(obs, "ee_ori", H5T_NATIVE_DOUBLE, {n, 3}, ori.data());
    write(obs, "gripper_states", H5T_NATIVE_DOUBLE, {n, 2}, grip.data());
    write(obs, "agentview_rgb", H5T_NATIVE_UINT8, {n, h, w, 3}, av.data());
    write(obs, "eye_in_hand_rgb", H5T_NATIVE_UINT8, {n, h, w, 3}, wr.data());
    if (!e.perturbed.empty()) write(g, "perturbed", H5T_NATIVE_UINT8, {n}, e.perturbed.data());
    H5Gclose(obs);
    H5Gclose(g);
  }
  H5Gclose(data);
  H5Fclose(f);
}

TEST(Hdf5DemosTest, RoundTripsTheLiberoLayout) {
  auto eps = testing::MakeFixture(1, 3, 9, 16);
  for (auto& e : eps) e.task = "pick_block";
  eps[1].perturbed = {0, 0, 1, 1, 0, 0, 0, 0, 0};
  const auto dir = std::filesystem::temp_directory_path() / "foresight_train_h5";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "pick_block_demo.hdf5").string();
  WriteDemoFile(path, eps);
  auto files = FindDemoFiles({dir.string()});
  ASSERT_EQ(files, std::vector<std::string>{path});
  auto src = LoadHdf5Demos(files, 2, 2);
  ASSERT_EQ(src->num_episodes(), 2);
  const DemoEpisode& e = src->episode(1);
  EXPECT_EQ(e.task, "pick_block");
  EXPECT_EQ(e.instruction, eps[1].instruction);
  EXPECT_EQ(e.actions, eps[1].actions);
  EXPECT_EQ(e.proprio, eps[1].proprio);
  EXPECT_EQ(e.agentview[4].pixels, eps[1].agentview[4].pixels);
  EXPECT_EQ(e.wrist[8].pixels, eps[1].wrist[8].pixels);
  EXPECT_EQ(e.perturbed, eps[1].perturbed);
  EXPECT_TRUE(src->episode(0).perturbed.empty());
  std::vector<DemoEpisode> first2(eps.begin(), eps.begin() + 2);
  EXPECT_EQ(src->Fingerprint(), FingerprintEpisodes(first2));
  // A file without the images fails naming the dataset.
  const std::string bad = (dir / "bad_demo.hdf5").string();
  {
    hid_t f = H5Fcreate(bad.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(H5Gcreate2(f, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Fclose(f);
  }
  try {
    LoadHdf5Demos({bad}, 0, 1);
    FAIL();
  } catch (const Error& ex) {
    EXPECT_NE(std::string(ex.what()).find("bad_demo.hdf5"), std::string::npos) << ex.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foresight::train
