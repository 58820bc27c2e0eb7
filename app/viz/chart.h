// SPDX-License-Identifier: Apache-2.0
#pragma once
// The pieces the views share: a heat map of per-pixel values with its colour bar, a title
// band, horizontal bars with labels, and number formats short enough for a label.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/viz/canvas.h"

namespace rvr::viz {

// Per-pixel values, row 0 at the top.
struct ValueGrid {
  int width = 0, height = 0;
  std::vector<uint64_t> values;
  uint64_t at(int x, int y) const { return values[size_t(y) * size_t(width) + size_t(x)]; }
  uint64_t max() const;
  uint64_t sum() const;
};

// Each pixel's value as viridis from 0 (dark) to `max` (yellow), at `scale` canvas pixels
// per value, top-left at (x, y). A zero is drawn black, so "no work" stands apart.
void draw_heatmap(Canvas& canvas, int x, int y, const ValueGrid& grid, uint64_t max, int scale = 1);

// A vertical colour bar of height h from 0 (bottom) to max (top), with tick labels at
// 0, max/2 and max to its right; its width with labels is kColorBarWidth.
inline constexpr int kColorBarWidth = 90;
void draw_color_bar(Canvas& canvas, int x, int y, int h, uint64_t max, std::string_view unit);

// A band of height kTitleHeight at the top of the canvas: a title and one line below it.
inline constexpr int kTitleHeight = 32;
void draw_title(Canvas& canvas, std::string_view title, std::string_view subtitle);

// "1234567" -> "1.23M", "12345" -> "12.3k", "999" -> "999".
std::string short_count(double n);
// "23.7 MB" (decimal megabytes, as the lecture counts them).
std::string megabytes_decimal(double bytes);

}  // namespace rvr::viz
