// Light, seeded image augmentation for training (torch-free).
#ifndef FORESIGHT_POLICY_TRAIN_AUGMENT_H_
#define FORESIGHT_POLICY_TRAIN_AUGMENT_H_

#include <vector>

#include "core/rng.h"
#include "core/types.h"
#include "policy/train/train_config.h"

namespace foresight::train {

// The image translated by (dx, dy) pixels (content moves right/down for positive values), edges
// replicated: a random crop of an edge-padded image.
ImageU8 ShiftImage(const ImageU8& image, int dx, int dy);

// Brightness / contrast jitter on CHW floats in [-1, 1]: x' = (x - mean) * contrast + mean +
// 2 * brightness, clamped to [-1, 1] (brightness is in [0, 1] image units).
void JitterChw(std::vector<float>& chw, double brightness, double contrast);

// Draws one set of augmentation parameters and applies it to one camera image; returns the
// model-space CHW floats (size x size). Without augmentation this is PrepareCamera.
std::vector<float> AugmentedCamera(const ImageU8& image, int size, const AugmentConfig& cfg,
                                   bool augment, Rng& rng);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_AUGMENT_H_
