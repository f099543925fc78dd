// A tiny built-in 5x7 bitmap font for labelling frames (videos, contact sheets).
// Letters are drawn upper-case; unknown characters draw as a hollow box.
#ifndef FORESIGHT_SIM_DEMOS_BITMAP_FONT_H_
#define FORESIGHT_SIM_DEMOS_BITMAP_FONT_H_

#include <array>
#include <cstdint>
#include <string>

#include "core/types.h"

namespace foresight::sim {

// Glyph cell: 5 x 7 pixels plus 1 px spacing, times `scale`.
inline constexpr int kGlyphW = 5, kGlyphH = 7;

// Draws `text` with its top-left corner at (x, y) (pixels, may clip) in `rgb`, each font pixel
// a scale x scale block. Returns the x after the last glyph.
int DrawText(ImageU8& image, int x, int y, const std::string& text, std::array<std::uint8_t, 3> rgb,
             int scale = 1);

// Width in pixels DrawText would use.
int TextWidth(const std::string& text, int scale = 1);

// Fills a rectangle (clipped) with `rgb`.
void FillRect(ImageU8& image, int x, int y, int w, int h, std::array<std::uint8_t, 3> rgb);

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_DEMOS_BITMAP_FONT_H_
