#include "core/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"

namespace foresight {
namespace {

ImageU8 Solid(int w, int h, std::uint8_t v) {
  ImageU8 im;
  im.width = w;
  im.height = h;
  im.pixels.assign(static_cast<size_t>(w) * h * 3, v);
  return im;
}

TEST(ImageIoTest, HStackPlacesImagesSideBySide) {
  ImageU8 a = Solid(2, 2, 10), b = Solid(3, 1, 200);
  ImageU8 s = HStack({&a, &b});
  EXPECT_EQ(s.width, 5);
  EXPECT_EQ(s.height, 2);
  EXPECT_EQ(s.Row(0)[0], 10);
  EXPECT_EQ(s.Row(0)[2 * 3], 200);
  EXPECT_EQ(s.Row(1)[2 * 3], 0);  // b has one row only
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
