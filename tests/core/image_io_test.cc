#include "core/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "tests/core/solid_image.h"

namespace foresight {
namespace {

using foresight::testing::Solid;

TEST(ImageIoTest, HStackPlacesImagesSideBySide) {
  ImageU8 a = Solid(2, 2, 10), b = Solid(3, 1, 200);
  ImageU8 s = HStack({&a, &b});
  EXPECT_EQ(s.width, 5);
  EXPECT_EQ(s.height, 2);
  EXPECT_EQ(s.Row(0)[0], 10);
  EXPECT_EQ(s.Row(0)[2 * 3], 200);
  EXPECT_EQ(s.Row(1)[2 * 3], 0);  // b has one row only
}

TEST(ImageIoTest, PadTopPutsABandAboveTheImage) {
  const ImageU8 p = PadTop(Solid(3, 2, 90), 4, 7);
  EXPECT_EQ(p.width, 3);
  EXPECT_EQ(p.height, 6);
  EXPECT_EQ(p.channels, 3);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 3 * 3; ++x) EXPECT_EQ(p.Row(y)[x], y < 4 ? 7 : 90) << y << " " << x;
  }
  EXPECT_EQ(PadTop(Solid(3, 2, 90), 0, 7).pixels, Solid(3, 2, 90).pixels);
  EXPECT_THROW(PadTop(Solid(1, 1, 0), -1, 0), Error);
}

TEST(ImageIoTest, WritePngCreatesFileAndFailsOnBadDir) {
  const std::string path = ::testing::TempDir() + "x.png";
  WritePng(path, Solid(4, 4, 128));
  EXPECT_GT(std::filesystem::file_size(path), 0u);
  EXPECT_THROW(WritePng("/nonexistent_dir/x.png", Solid(4, 4, 1)), Error);
}

TEST(ImageIoTest, MeanAbsDiff) {
  EXPECT_DOUBLE_EQ(MeanAbsDiff(Solid(2, 2, 10), Solid(2, 2, 14)), 4.0);
}

}  // namespace
}  // namespace foresight
