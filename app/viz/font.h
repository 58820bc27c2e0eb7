// SPDX-License-Identifier: Apache-2.0
#pragma once
// A 5x7 bitmap font of our own for the views' titles, labels and totals: printable ASCII,
// each glyph seven rows of five bits (bit 4 the leftmost column), drawn in a 6x9 cell (one
// column and two rows of spacing) at an integer scale. A character outside printable ASCII
// draws as '?'.
#include <array>
#include <cstdint>
#include <string_view>

#include "app/viz/canvas.h"

namespace rvr::viz {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
inline constexpr int kCellWidth = 6, kCellHeight = 9;

using Glyph = std::array<uint8_t, kGlyphHeight>;
const Glyph& glyph(char c);

// Draws `text` with its cell's top-left corner at (x, y); '\n' starts a new line. Returns the
// x after the last character of the last line.
int draw_text(Canvas& canvas, int x, int y, std::string_view text, Rgb color, int scale = 1);
// Width and height in pixels of draw_text's text, at that scale.
int text_width(std::string_view text, int scale = 1);
int text_height(std::string_view text, int scale = 1);

}  // namespace rvr::viz
