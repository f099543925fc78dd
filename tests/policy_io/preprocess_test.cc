#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "policy/preprocess/camera_input.h"
#include "policy/preprocess/image_resize.h"
#include "policy/preprocess/norm_stats.h"
#include "tests/policy_io/test_util.h"

namespace foresight::preprocess {
namespace {

#include "tests/policy_io/resize_golden.inc"

using testing_util::ErrorOf;
using testing_util::TempPath;

// Same synthetic image as make_resize_golden.py.
ImageU8 Pattern(int w, int h) {
  ImageU8 im{w, h, 3, std::vector<std::uint8_t>(static_cast<size_t>(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        im.Row(y)[x * 3 + c] = static_cast<std::uint8_t>(
            (x * 37 + y * 91 + c * 53 + (x * y * (c + 1)) % 17 * 9) % 256);
  return im;
}

template <size_t N>
void ExpectMatchesPil(const int (&golden)[N]) {
  const int w = golden[0], h = golden[1], ow = golden[2], oh = golden[3];
  SCOPED_TRACE(StrCat(w, "x", h, " -> ", ow, "x", oh));
  const ImageU8 out = ResizeWithPad(Pattern(w, h), ow, oh);
  ASSERT_EQ(out.width, ow);
  ASSERT_EQ(out.height, oh);
  ASSERT_EQ(out.pixels.size() + 4, N);
  int mismatches = 0;
  for (size_t i = 0; i < out.pixels.size(); ++i) mismatches += out.pixels[i] != golden[i + 4];
  EXPECT_EQ(mismatches, 0);
}

TEST(ResizeTest, MatchesPillowResizeWithPad) {
  ExpectMatchesPil(kWide11x7To8x8);     // downscale, pad rows top and bottom
  ExpectMatchesPil(kWide11x7To16x16);   // upscale, pad rows
  ExpectMatchesPil(kTall5x13To6x6);     // pad columns
  ExpectMatchesPil(kSquare9x9To4x4);    // square: plain resize, no padding
  ExpectMatchesPil(kWide40x24To10x10);  // strong downscale: wide antialiasing support
}

TEST(ResizeTest, NonSquarePadsWithZerosCentred) {
  ImageU8 white{64, 32, 3, std::vector<std::uint8_t>(64 * 32 * 3, 255)};
  const ImageU8 out = ResizeWithPad(white, 32, 32);  // -> 32x16 content, 8 rows pad each side
  for (int y = 0; y < 32; ++y) {
    const bool content = y >= 8 && y < 24;
    EXPECT_EQ(out.Row(y)[0], content ? 255 : 0) << y;
    EXPECT_EQ(out.Row(y)[31 * 3 + 2], content ? 255 : 0) << y;
  }
  const ImageU8 same = ResizeWithPad(white, 64, 32);
  EXPECT_EQ(same.pixels, white.pixels);
  EXPECT_THROW(ResizeWithPad(ImageU8{}, 8, 8), Error);
  EXPECT_THROW(ResizeWithPad(white, 0, 8), Error);
}

TEST(CameraInputTest, ScalesToMinusOneOneChwAndMasksMissing) {
  ImageU8 im{2, 2, 3, {0, 255, 51, 0, 0, 0, 0, 0, 0, 255, 255, 255}};
  const CameraInput in = PrepareCamera(im, 2);
  ASSERT_TRUE(in.valid);
  ASSERT_EQ(in.chw.size(), 12u);
  EXPECT_EQ(in.chw[0], -1.0f);          // R of pixel 0
  EXPECT_EQ(in.chw[4], 1.0f);           // G of pixel 0
  EXPECT_NEAR(in.chw[8], -0.6f, 1e-6);  // B of pixel 0: 51 / 255 * 2 - 1
  EXPECT_EQ(in.chw[3], 1.0f);           // R of pixel 3
  const CameraInput missing = PrepareCamera(ImageU8{}, 4);
  EXPECT_FALSE(missing.valid);
  ASSERT_EQ(missing.chw.size(), 48u);
  for (float v : missing.chw) EXPECT_EQ(v, -1.0f);  // a zero uint8 image, as openpi feeds
  ImageU8 gray{2, 2, 1, std::vector<std::uint8_t>(4, 0)};
  EXPECT_THROW(PrepareCamera(gray, 2), Error);
}

NormStats Stats() {
  NormStats s;
  s.mean = {0.1, -0.2, 0.0};
  s.std = {0.5, 2.0, 1.0};
  s.q01 = {-1.0, -4.0, 0.0};
  s.q99 = {1.0, 2.0, 0.0};  // dim 2 degenerate: only the 1e-6 keeps it finite
  return s;
}

TEST(NormStatsTest, QuantileAndZScoreRoundTrip) {
  const NormStats s = Stats();
  const std::vector<float> x = {0.5f, -1.0f, 0.0f, 7.0f};  // 4th dim has no stats: passes through
  const auto q = Normalize(x, s, NormMode::kQuantile);
  EXPECT_NEAR(q[0], 0.5, 1e-5);
  EXPECT_NEAR(q[1], 0.0, 1e-5);
  EXPECT_EQ(q[3], 7.0f);
  const auto qb = Unnormalize(q, s, NormMode::kQuantile);
  const auto z = Normalize(x, s, NormMode::kZScore);
  EXPECT_NEAR(z[0], 0.8, 1e-5);
  const auto zb = Unnormalize(z, s, NormMode::kZScore);
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(qb[i], x[i], 1e-5) << i;
    EXPECT_NEAR(zb[i], x[i], 1e-5) << i;
  }
  // Out-of-range values are not clipped (openpi).
  EXPECT_NEAR(Normalize({3.0f}, s, NormMode::kQuantile)[0], 3.0, 1e-4);
  const auto padded = PadTo(q, 32);
  ASSERT_EQ(padded.size(), 32u);
  EXPECT_EQ(padded[31], 0.0f);
  EXPECT_THROW(PadTo(std::vector<float>(33), 32), Error);
  NormStats no_q = s;
  no_q.q01.clear();
  no_q.q99.clear();
  EXPECT_THROW(Normalize(x, no_q, NormMode::kQuantile), Error);
}

TEST(NormStatsTest, ComputeWriteLoadRoundTrip) {
  std::vector<float> samples;
  for (int i = 0; i <= 100; ++i) {
    samples.push_back(static_cast<float>(i));       // 0..100
    samples.push_back(static_cast<float>(-2 * i));  // 0..-200
  }
  const NormStats s = ComputeNormStats(samples, 2);
  EXPECT_DOUBLE_EQ(s.mean[0], 50.0);
  EXPECT_NEAR(s.std[0], std::sqrt(850.0), 1e-9);  // population std of 0..100
  EXPECT_DOUBLE_EQ(s.q01[0], 1.0);                // numpy.quantile(0..100, 0.01)
  EXPECT_DOUBLE_EQ(s.q99[0], 99.0);
  EXPECT_DOUBLE_EQ(s.q01[1], -198.0);
  const std::vector<float> three = {0, 10, 20};
  EXPECT_DOUBLE_EQ(ComputeNormStats(three, 1).q01[0], 0.2);  // linear interpolation
  EXPECT_THROW(ComputeNormStats({1, 2, 3}, 2), Error);

  const std::string path = TempPath("norm_stats.json");
  WriteNormStats(path, {{"actions", s}, {"state", Stats()}});
  const NormStatsSet back = LoadNormStats(path);
  EXPECT_EQ(back.at("actions").q99, s.q99);
  EXPECT_EQ(back.at("state").mean, Stats().mean);
  EXPECT_NE(ErrorOf([&] { GetStats(back, "proprio", path); }).find("'proprio'"), std::string::npos);
}

TEST(NormStatsTest, LoaderErrorsNameFileAndField) {
  struct Case {
    const char* name;
    const char* json;
    const char* expect;
  };
  const Case cases[] = {
      {"no_root", R"({"stats": {}})", "'norm_stats'"},
      {"no_mean", R"({"norm_stats": {"actions": {"std": [1]}}})",
       "norm_stats.actions.mean is missing"},
      {"bad_value", R"({"norm_stats": {"actions": {"mean": [1, "x"], "std": [1, 1]}}})",
       "norm_stats.actions.mean[1] must be a number"},
      {"len", R"({"norm_stats": {"state": {"mean": [1, 2], "std": [1]}}})", "std has 1 values"},
      {"q_len",
       R"({"norm_stats": {"state": {"mean": [1], "std": [1], "q01": [0, 0], "q99": [1]}}})",
       "q01 has 2 values"},
      {"syntax", R"({"norm_stats": )", "not valid JSON"},
  };
  for (const Case& c : cases) {
    const std::string path = TempPath(StrCat(c.name, ".json"));
    std::ofstream(path) << c.json;
    const std::string err = ErrorOf([&] { LoadNormStats(path); });
    EXPECT_NE(err.find(path), std::string::npos) << err;
    EXPECT_NE(err.find(c.expect), std::string::npos) << err;
  }
  // null quantiles are allowed (older openpi files): z-score only.
  const std::string path = TempPath("null_q.json");
  std::ofstream(path)
      << R"({"norm_stats": {"state": {"mean": [1], "std": [2], "q01": null, "q99": null}}})";
  EXPECT_FALSE(LoadNormStats(path).at("state").has_quantiles());
  EXPECT_THROW(LoadNormStats(TempPath("missing.json")), Error);
}

}  // namespace
}  // namespace foresight::preprocess
