#include "policy/pi05/input_processing.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace foresight::pi05 {

std::vector<float> SimpleImageTransform::ToModel(const ImageU8& image, int size_px) const {
  FS_CHECK(image.width > 0 && image.height > 0 && image.channels == 3 &&
               image.pixels.size() == static_cast<size_t>(image.width) * image.height * 3,
           "image must be non-empty RGB with width*height*3 bytes, got ", image.width, "x",
           image.height, "x", image.channels, " with ", image.pixels.size(), " bytes");
  std::vector<float> out(static_cast<size_t>(3) * size_px * size_px);
  const double sx = static_cast<double>(image.width) / size_px;
  const double sy = static_cast<double>(image.height) / size_px;
  for (int y = 0; y < size_px; ++y) {
    const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, image.height - 1.0);
    const int y0 = static_cast<int>(fy);
    const int y1 = std::min(y0 + 1, image.height - 1);
    const double wy = fy - y0;
    for (int x = 0; x < size_px; ++x) {
      const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, image.width - 1.0);
      const int x0 = static_cast<int>(fx);
      const int x1 = std::min(x0 + 1, image.width - 1);
      const double wx = fx - x0;
      for (int c = 0; c < 3; ++c) {
        auto px = [&](int yy, int xx) { return static_cast<double>(image.Row(yy)[xx * 3 + c]); };
        const double v = (1 - wy) * ((1 - wx) * px(y0, x0) + wx * px(y0, x1)) +
                         wy * ((1 - wx) * px(y1, x0) + wx * px(y1, x1));
        out[(static_cast<size_t>(c) * size_px + y) * size_px + x] = static_cast<float>(v / 127.5 - 1.0);
      }
    }
  }
  return out;
}

TokenizedPrompt ByteTokenizer::Tokenize(const std::string& prompt, int max_len) const {
  TokenizedPrompt t;
  t.ids.assign(max_len, 0);
  t.mask.assign(max_len, false);
  int n = 0;
  if (n < max_len) {
    t.ids[n] = 2;
    t.mask[n++] = true;
  }
  for (unsigned char c : prompt) {
    if (n >= max_len) break;
    t.ids[n] = 3 + static_cast<int>(c) % (vocab_size_ - 3);
    t.mask[n++] = true;
  }
  return t;
}

std::vector<double> IdentityNormalizer::StateToModel(const Proprio& state, int padded_dim) const {
  std::vector<double> v(padded_dim, 0.0);
  std::copy(state.begin(), state.end(), v.begin());
  return v;
}

std::vector<double> IdentityNormalizer::ActionToModel(const Action& action, int padded_dim) const {
  std::vector<double> v(padded_dim, 0.0);
  std::copy(action.begin(), action.end(), v.begin());
  return v;
}

Action IdentityNormalizer::ActionFromModel(const double* model_action) const {
  Action a{};
  std::copy(model_action, model_action + kActionDim, a.begin());
  return a;
}

InputProcessing SimpleInputProcessing(int vocab_size) {
  return {std::make_shared<SimpleImageTransform>(), std::make_shared<ByteTokenizer>(vocab_size),
          std::make_shared<IdentityNormalizer>()};
}

}  // namespace foresight::pi05
