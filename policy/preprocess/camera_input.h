// Camera images as the π0.5 model consumes them: resized with padding, float CHW in [-1, 1].
#ifndef FORESIGHT_POLICY_PREPROCESS_CAMERA_INPUT_H_
#define FORESIGHT_POLICY_PREPROCESS_CAMERA_INPUT_H_

#include <vector>

#include "core/types.h"

namespace foresight::preprocess {

// One camera slot of the model input.
struct CameraInput {
  int size = 0;            // square side, pixels
  std::vector<float> chw;  // 3 x size x size, channel-major, values in [-1, 1]
  bool valid = false;      // the image mask: false for a missing camera
};

// uint8 HWC (3 channels) -> float CHW with openpi's scaling, in float32 arithmetic:
// v / 255 * 2 - 1 (0 -> -1, 255 -> 1). Throws on a non-RGB image.
std::vector<float> ToChwFloat(const ImageU8& image);

// ResizeWithPad to size x size, then ToChwFloat, valid = true. An empty image is a missing
// camera: openpi feeds a zero uint8 image (every value -1 after scaling) with mask false.
CameraInput PrepareCamera(const ImageU8& image, int size);

}  // namespace foresight::preprocess

#endif  // FORESIGHT_POLICY_PREPROCESS_CAMERA_INPUT_H_
