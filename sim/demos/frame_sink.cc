#include "sim/demos/frame_sink.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/image_io.h"
#include "core/strings.h"
#include "sim/demos/bitmap_font.h"

namespace foresight::sim {

ImageU8 ComposeFrame(const Observation& obs, const std::string& line1, const std::string& line2) {
  const ImageU8 pair = HStack({&obs.agentview, &obs.wrist});
  const int scale = pair.width >= 400 ? 2 : 1;
  const int band = (kGlyphH + 3) * 2 * scale + 4;
  ImageU8 f = PadTop(pair, band, 20);
  auto fit = [&](std::string s) {
    const int max_chars = (f.width - 4) / ((kGlyphW + 1) * scale);
    if (static_cast<int>(s.size()) > max_chars) s = s.substr(0, std::max(0, max_chars - 2)) + "..";
    return s;
  };
  DrawText(f, 2, 2, fit(line1), {255, 255, 255}, scale);
  DrawText(f, 2, 2 + (kGlyphH + 3) * scale, fit(line2), {255, 210, 80}, scale);
  return f;
}

ImageU8 FrameGrid(const std::vector<ImageU8>& frames, int cols) {
  FS_CHECK(!frames.empty(), "FrameGrid: no frames");
  FS_CHECK(cols >= 1, "FrameGrid: cols must be >= 1, got ", cols);
  const ImageU8& first = frames.front();
  const int gap = 2;
  const int n = static_cast<int>(frames.size());
  const int c = std::min(cols, n);
  const int rows = (n + c - 1) / c;
  ImageU8 g;
  g.channels = first.channels;
  g.width = c * first.width + (c - 1) * gap;
  g.height = rows * first.height + (rows - 1) * gap;
  g.pixels.assign(static_cast<size_t>(g.width) * g.height * g.channels, 40);
  for (int i = 0; i < n; ++i) {
    const ImageU8& f = frames[i];
    FS_CHECK(f.width == first.width && f.height == first.height && f.channels == first.channels,
             "FrameGrid: frame ", i, " is ", f.width, "x", f.height, "x", f.channels, ", frame 0 ",
             first.width, "x", first.height, "x", first.channels);
    const int x0 = (i % c) * (first.width + gap);
    const int y0 = (i / c) * (first.height + gap);
    for (int y = 0; y < f.height; ++y) {
      std::memcpy(g.Row(y0 + y) + static_cast<size_t>(x0) * g.channels, f.Row(y),
                  static_cast<size_t>(f.width) * f.channels);
    }
  }
  return g;
}

FrameSink::FrameSink(std::string path, int every, int cols)
    : path_(std::move(path)), every_(every), cols_(cols) {
  png_ = EndsWith(path_, ".png");
  FS_CHECK(png_ || EndsWith(path_, ".mp4"), path_, ": the output must end in .mp4 or .png");
  FS_CHECK(every_ >= 1, path_, ": every must be >= 1, got ", every_);
  FS_CHECK(cols_ >= 1, path_, ": cols must be >= 1, got ", cols_);
  const auto parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

FrameSink::~FrameSink() {
  if (pipe_ != nullptr) pclose(pipe_);
}

void FrameSink::Add(const ImageU8& f) {
  if (png_) {
    last_kept_ = added_ % every_ == 0;
    if (last_kept_) kept_.push_back(f);
    last_ = f;
  } else {
    if (pipe_ == nullptr) {
      const std::string cmd =
          StrCat("ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s ", f.width, "x", f.height,
                 " -r 20 -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p "
                 "-crf 23 '",
                 path_, "'");
      pipe_ = popen(cmd.c_str(), "w");
      FS_CHECK(pipe_ != nullptr, "cannot start ffmpeg (is it installed?)");
    }
    FS_CHECK(std::fwrite(f.pixels.data(), 1, f.pixels.size(), pipe_) == f.pixels.size(), path_,
             ": the ffmpeg pipe closed early");
  }
  ++added_;
}

int FrameSink::Finish() {
  FS_CHECK(added_ > 0, path_, ": no frames to write");
  if (png_) {
    if (!last_kept_) kept_.push_back(last_);
    WritePng(path_, FrameGrid(kept_, cols_));
    return static_cast<int>(kept_.size());
  }
  FILE* p = pipe_;
  pipe_ = nullptr;
  FS_CHECK(pclose(p) == 0, "ffmpeg failed writing ", path_);
  return added_;
}

}  // namespace foresight::sim
