// Writing images to disk (PNG via Debian's libstb) and composing frames side by side.
#ifndef FORESIGHT_CORE_IMAGE_IO_H_
#define FORESIGHT_CORE_IMAGE_IO_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace foresight {

// Writes an RGB or RGBA image as PNG; throws Error naming the path on failure.
void WritePng(const std::string& path, const ImageU8& image);

// Places images left to right on one canvas (heights may differ; missing rows are black).
ImageU8 HStack(const std::vector<const ImageU8*>& images);

// The image below a band of `rows` rows of value `fill` (room for a label above a frame).
ImageU8 PadTop(const ImageU8& image, int rows, std::uint8_t fill);

// Mean absolute per-channel difference between two images of the same size, in [0, 255].
double MeanAbsDiff(const ImageU8& a, const ImageU8& b);

}  // namespace foresight

#endif  // FORESIGHT_CORE_IMAGE_IO_H_
