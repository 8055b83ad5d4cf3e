#pragma once
// A tiny built-in 5×7 bitmap font for chart titles, labels and legends, drawn in software onto an
// Image. Covers digits, A–Z (lower case is drawn as upper case), space and . , - + % : / ( ) = _ ' ! ?
// < > [ ] # *; any other character is drawn as a hollow box so it is visible, never silently dropped.
#include <Eigen/Core>
#include <string_view>

#include "render/image.h"

namespace render {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;     // glyph + one column of spacing, in font pixels
constexpr int kLineAdvance = 9;      // font pixels between baselines of '\n'-separated lines

// width and height in image pixels of `text` at integer `scale` (each font pixel is scale×scale)
int TextWidth(std::string_view text, int scale = 1);
int TextHeight(std::string_view text, int scale = 1);

// draws `text` with its top-left corner at (x, y); returns the width drawn
int DrawText(Image& image, int x, int y, std::string_view text, const Eigen::Vector4f& rgba, int scale = 1);

}  // namespace render
