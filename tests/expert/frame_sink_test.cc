// Frames of an episode as a PNG filmstrip: the grid's layout and which frames the sheet keeps.
#include "sim/demos/frame_sink.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "tests/core/solid_image.h"

namespace foresight::sim {
namespace {

using foresight::testing::Solid;

TEST(FrameGrid, PlacesFramesLeftToRightThenDown) {
  const ImageU8 g = FrameGrid({Solid(4, 2, 100), Solid(4, 2, 150), Solid(4, 2, 200)}, 2);
  EXPECT_EQ(g.width, 4 * 2 + 2);
  EXPECT_EQ(g.height, 2 * 2 + 2);
  EXPECT_EQ(g.Row(0)[0], 100);               // frame 0, top left
  EXPECT_EQ(g.Row(0)[(4 + 2) * 3], 150);     // frame 1, right of a 2 px gap
  EXPECT_EQ(g.Row(0)[4 * 3], 40);            // the gap
  EXPECT_EQ(g.Row(2 + 2)[0], 200);           // frame 2, second row
  EXPECT_EQ(g.Row(2 + 2)[(4 + 2) * 3], 40);  // no fourth frame
  EXPECT_THROW(FrameGrid({Solid(4, 2, 0), Solid(3, 2, 0)}, 2), Error);
  EXPECT_THROW(FrameGrid({}, 2), Error);
}

TEST(FrameSink, FilmstripKeepsEveryKthFrameAndTheLast) {
  const std::string dir = ::testing::TempDir() + "/frame_sink_test";
  std::filesystem::remove_all(dir);
  {
    FrameSink sink(dir + "/five.png", 2);
    for (int i = 0; i < 5; ++i) sink.Add(Solid(4, 2, static_cast<std::uint8_t>(i)));
    EXPECT_EQ(sink.Finish(), 3);  // frames 0, 2, 4 (4 is also the last)
  }
  {
    FrameSink sink(dir + "/six.png", 2);
    for (int i = 0; i < 6; ++i) sink.Add(Solid(4, 2, static_cast<std::uint8_t>(i)));
    EXPECT_EQ(sink.Finish(), 4);  // frames 0, 2, 4 and the last, 5
  }
  EXPECT_GT(std::filesystem::file_size(dir + "/six.png"), 0u);
  EXPECT_THROW(FrameSink(dir + "/x.gif"), Error);
  FrameSink empty(dir + "/empty.png");
  EXPECT_THROW(empty.Finish(), Error);
}

}  // namespace
}  // namespace foresight::sim
