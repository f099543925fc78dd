#include "core/image_io.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace foresight {

void WritePng(const std::string& path, const ImageU8& image) {
  FS_CHECK(!image.empty(), path, ": refusing to write an empty image");
  const int ok = stbi_write_png(path.c_str(), image.width, image.height, image.channels,
                                image.pixels.data(), image.width * image.channels);
  FS_CHECK(ok != 0, path, ": cannot write PNG (does the directory exist?)");
}

ImageU8 HStack(const std::vector<const ImageU8*>& images) {
  ImageU8 out;
  for (const ImageU8* im : images) {
    out.width += im->width;
    out.height = std::max(out.height, im->height);
  }
  out.channels = 3;
  out.pixels.assign(static_cast<size_t>(out.width) * out.height * 3, 0);
  int x0 = 0;
  for (const ImageU8* im : images) {
    FS_CHECK(im->channels == 3, "HStack expects RGB images, got ", im->channels, " channels");
    for (int y = 0; y < im->height; ++y) {
      std::memcpy(out.Row(y) + x0 * 3, im->Row(y), static_cast<size_t>(im->width) * 3);
    }
    x0 += im->width;
  }
  return out;
}

ImageU8 PadTop(const ImageU8& image, int rows, std::uint8_t fill) {
  FS_CHECK(rows >= 0, "PadTop: rows must be >= 0, got ", rows);
  ImageU8 out;
  out.width = image.width;
  out.height = image.height + rows;
  out.channels = image.channels;
  out.pixels.assign(static_cast<size_t>(out.width) * out.height * out.channels, fill);
  std::copy(image.pixels.begin(), image.pixels.end(),
            out.pixels.begin() + static_cast<std::ptrdiff_t>(rows) * out.width * out.channels);
  return out;
}

double MeanAbsDiff(const ImageU8& a, const ImageU8& b) {
  FS_CHECK(a.width == b.width && a.height == b.height && a.channels == b.channels,
           "MeanAbsDiff: image sizes differ");
  if (a.pixels.empty()) return 0.0;
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    sum += std::abs(static_cast<int>(a.pixels[i]) - static_cast<int>(b.pixels[i]));
  }
  return sum / static_cast<double>(a.pixels.size());
}

}  // namespace foresight
