// A one-colour RGB test image, for the image-composition tests.
#ifndef FORESIGHT_TESTS_CORE_SOLID_IMAGE_H_
#define FORESIGHT_TESTS_CORE_SOLID_IMAGE_H_

#include <cstdint>

#include "core/types.h"

namespace foresight::testing {

inline ImageU8 Solid(int w, int h, std::uint8_t v) {
  ImageU8 im;
  im.width = w;
  im.height = h;
  im.pixels.assign(static_cast<size_t>(w) * h * 3, v);
  return im;
}

}  // namespace foresight::testing

#endif  // FORESIGHT_TESTS_CORE_SOLID_IMAGE_H_
