// Image resizing as openpi's client does it (PIL bilinear + zero padding), torch-free.
#ifndef FORESIGHT_POLICY_PREPROCESS_IMAGE_RESIZE_H_
#define FORESIGHT_POLICY_PREPROCESS_IMAGE_RESIZE_H_

#include "core/types.h"

namespace foresight::preprocess {

// PIL's Image.resize(BILINEAR) on 8-bit images: a separable triangle filter whose support
// widens with the downscale factor (antialiasing), 22-bit fixed-point coefficients, horizontal
// pass then vertical pass with rounding to uint8 between them. Same size returns a copy.
// Throws foresight::Error on an empty image or non-positive size.
ImageU8 ResizeBilinear(const ImageU8& image, int width, int height);

// openpi image_tools.resize_with_pad: scale by 1/max(w/W, h/H) (sizes truncated to int), paste
// centred (offsets truncated) onto a zero (black) W x H canvas. A square image into a square
// target is a plain resize; an image already W x H is returned as is.
ImageU8 ResizeWithPad(const ImageU8& image, int width, int height);

}  // namespace foresight::preprocess

#endif  // FORESIGHT_POLICY_PREPROCESS_IMAGE_RESIZE_H_
