#include "policy/preprocess/image_resize.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace foresight::preprocess {
namespace {

constexpr int kPrecisionBits = 32 - 8 - 2;  // PIL's PRECISION_BITS

struct Coeffs {
  int ksize = 0;
  std::vector<int> bounds;   // per output pixel: first input index, count
  std::vector<int> weights;  // per output pixel: ksize fixed-point weights
};

double Triangle(double x) {
  x = std::fabs(x);
  return x < 1.0 ? 1.0 - x : 0.0;
}

// PIL precompute_coeffs + normalize_coeffs_8bpc for the bilinear filter (support 1).
Coeffs Precompute(int in_size, int out_size) {
  const double scale = static_cast<double>(in_size) / out_size;
  const double filterscale = scale < 1.0 ? 1.0 : scale;
  const double support = 1.0 * filterscale;
  Coeffs c;
  c.ksize = static_cast<int>(std::ceil(support)) * 2 + 1;
  c.bounds.resize(2 * out_size);
  c.weights.assign(static_cast<size_t>(out_size) * c.ksize, 0);
  std::vector<double> k(c.ksize);
  for (int xx = 0; xx < out_size; ++xx) {
    const double center = (xx + 0.5) * scale;
    const double ss = 1.0 / filterscale;
    int xmin = static_cast<int>(center - support + 0.5);
    if (xmin < 0) xmin = 0;
    int xmax = static_cast<int>(center + support + 0.5);
    if (xmax > in_size) xmax = in_size;
    xmax -= xmin;
    double ww = 0.0;
    for (int x = 0; x < xmax; ++x) {
      k[x] = Triangle((x + xmin - center + 0.5) * ss);
      ww += k[x];
    }
    for (int x = 0; x < xmax; ++x) {
      const double w = ww != 0.0 ? k[x] / ww : k[x];
      const double scaled = w * (1 << kPrecisionBits);
      c.weights[static_cast<size_t>(xx) * c.ksize + x] =
          static_cast<int>(w < 0 ? -0.5 + scaled : 0.5 + scaled);
    }
    c.bounds[2 * xx] = xmin;
    c.bounds[2 * xx + 1] = xmax;
  }
  return c;
}

std::uint8_t Clip8(int v) {
  const int s = v >> kPrecisionBits;
  return static_cast<std::uint8_t>(s < 0 ? 0 : (s > 255 ? 255 : s));
}

ImageU8 Horizontal(const ImageU8& in, int out_w) {
  const Coeffs c = Precompute(in.width, out_w);
  ImageU8 out{out_w, in.height, in.channels, {}};
  out.pixels.resize(static_cast<size_t>(out_w) * in.height * in.channels);
  for (int y = 0; y < in.height; ++y) {
    const std::uint8_t* src = in.Row(y);
    std::uint8_t* dst = out.Row(y);
    for (int xx = 0; xx < out_w; ++xx) {
      const int xmin = c.bounds[2 * xx], xmax = c.bounds[2 * xx + 1];
      const int* k = &c.weights[static_cast<size_t>(xx) * c.ksize];
      for (int ch = 0; ch < in.channels; ++ch) {
        int ss = 1 << (kPrecisionBits - 1);
        for (int x = 0; x < xmax; ++x) ss += src[(x + xmin) * in.channels + ch] * k[x];
        dst[xx * in.channels + ch] = Clip8(ss);
      }
    }
  }
  return out;
}

ImageU8 Vertical(const ImageU8& in, int out_h) {
  const Coeffs c = Precompute(in.height, out_h);
  ImageU8 out{in.width, out_h, in.channels, {}};
  out.pixels.resize(static_cast<size_t>(in.width) * out_h * in.channels);
  const int row = in.width * in.channels;
  for (int yy = 0; yy < out_h; ++yy) {
    const int ymin = c.bounds[2 * yy], ymax = c.bounds[2 * yy + 1];
    const int* k = &c.weights[static_cast<size_t>(yy) * c.ksize];
    std::uint8_t* dst = out.Row(yy);
    for (int i = 0; i < row; ++i) {
      int ss = 1 << (kPrecisionBits - 1);
      for (int y = 0; y < ymax; ++y) ss += in.Row(y + ymin)[i] * k[y];
      dst[i] = Clip8(ss);
    }
  }
  return out;
}

void CheckImage(const ImageU8& image, int width, int height) {
  FS_CHECK(image.width > 0 && image.height > 0 && image.channels > 0, "cannot resize an empty ",
           image.width, "x", image.height, "x", image.channels, " image");
  FS_CHECK(image.pixels.size() == static_cast<size_t>(image.width) * image.height * image.channels,
           "image holds ", image.pixels.size(), " bytes, expected ", image.width, "x", image.height,
           "x", image.channels);
  FS_CHECK(width > 0 && height > 0, "resize target ", width, "x", height, " must be positive");
}

}  // namespace

ImageU8 ResizeBilinear(const ImageU8& image, int width, int height) {
  CheckImage(image, width, height);
  // PIL skips a pass whose size is unchanged.
  ImageU8 out = image.width != width ? Horizontal(image, width) : image;
  if (image.height != height) out = Vertical(out, height);
  return out;
}

ImageU8 ResizeWithPad(const ImageU8& image, int width, int height) {
  CheckImage(image, width, height);
  if (image.width == width && image.height == height) return image;
  const double ratio = std::max(static_cast<double>(image.width) / width,
                                static_cast<double>(image.height) / height);
  const int resized_h = static_cast<int>(image.height / ratio);
  const int resized_w = static_cast<int>(image.width / ratio);
  FS_CHECK(resized_w > 0 && resized_h > 0, "image ", image.width, "x", image.height,
           " is too thin to resize into ", width, "x", height);
  const ImageU8 resized = ResizeBilinear(image, resized_w, resized_h);
  if (resized_w == width && resized_h == height) return resized;
  ImageU8 out{width, height, image.channels, {}};
  out.pixels.assign(static_cast<size_t>(width) * height * image.channels, 0);
  const int pad_h = std::max(0, static_cast<int>((height - resized_h) / 2.0));
  const int pad_w = std::max(0, static_cast<int>((width - resized_w) / 2.0));
  for (int y = 0; y < resized_h; ++y) {
    std::copy(resized.Row(y), resized.Row(y) + resized_w * image.channels,
              out.Row(y + pad_h) + pad_w * image.channels);
  }
  return out;
}

}  // namespace foresight::preprocess
