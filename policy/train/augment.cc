#include "policy/train/augment.h"

#include <algorithm>

#include "policy/preprocess/camera_input.h"

namespace foresight::train {

ImageU8 ShiftImage(const ImageU8& image, int dx, int dy) {
  ImageU8 out = image;
  const int w = image.width, h = image.height, c = image.channels;
  for (int y = 0; y < h; ++y) {
    const int sy = std::clamp(y - dy, 0, h - 1);
    for (int x = 0; x < w; ++x) {
      const int sx = std::clamp(x - dx, 0, w - 1);
      for (int k = 0; k < c; ++k)
        out.pixels[(static_cast<size_t>(y) * w + x) * c + k] =
            image.pixels[(static_cast<size_t>(sy) * w + sx) * c + k];
    }
  }
  return out;
}

void JitterChw(std::vector<float>& chw, double brightness, double contrast) {
  if (chw.empty()) return;
  double sum = 0;
  for (float v : chw) sum += v;
  const double mean = sum / static_cast<double>(chw.size());
  for (float& v : chw) {
    const double x = (v - mean) * contrast + mean + 2.0 * brightness;
    v = static_cast<float>(std::clamp(x, -1.0, 1.0));
  }
}

std::vector<float> AugmentedCamera(const ImageU8& image, int size, const AugmentConfig& cfg,
                                   bool augment, Rng& rng) {
  if (!augment || !cfg.enabled) return preprocess::PrepareCamera(image, size).chw;
  const int s = cfg.max_shift_px;
  const int dx = s > 0 ? static_cast<int>(rng.Below(2 * s + 1)) - s : 0;
  const int dy = s > 0 ? static_cast<int>(rng.Below(2 * s + 1)) - s : 0;
  const double b = rng.Uniform(-cfg.brightness, cfg.brightness);
  const double c = 1.0 + rng.Uniform(-cfg.contrast, cfg.contrast);
  std::vector<float> chw = preprocess::PrepareCamera(ShiftImage(image, dx, dy), size).chw;
  JitterChw(chw, b, c);
  return chw;
}

}  // namespace foresight::train
