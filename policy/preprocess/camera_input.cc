#include "policy/preprocess/camera_input.h"

#include "core/error.h"
#include "policy/preprocess/image_resize.h"

namespace foresight::preprocess {

std::vector<float> ToChwFloat(const ImageU8& image) {
  FS_CHECK(image.channels == 3, "camera image must have 3 channels, got ", image.channels);
  FS_CHECK(image.pixels.size() == static_cast<size_t>(image.width) * image.height * 3,
           "camera image holds ", image.pixels.size(), " bytes, expected ", image.width, "x",
           image.height, "x3");
  const size_t plane = static_cast<size_t>(image.width) * image.height;
  std::vector<float> chw(3 * plane);
  for (size_t i = 0; i < plane; ++i) {
    for (int c = 0; c < 3; ++c) {
      const float v = static_cast<float>(image.pixels[3 * i + c]);
      chw[c * plane + i] = v / 255.0f * 2.0f - 1.0f;
    }
  }
  return chw;
}

CameraInput PrepareCamera(const ImageU8& image, int size) {
  FS_CHECK(size > 0, "camera input size must be positive, got ", size);
  CameraInput in;
  in.size = size;
  if (image.empty()) {
    in.chw.assign(3 * static_cast<size_t>(size) * size, -1.0f);
    in.valid = false;
    return in;
  }
  in.chw = ToChwFloat(ResizeWithPad(image, size, size));
  in.valid = true;
  return in;
}

}  // namespace foresight::preprocess
