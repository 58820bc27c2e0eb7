// SPDX-License-Identifier: Apache-2.0
#pragma once
// The pieces the views share: a heat map of per-pixel values with its colour bar, a title
// band, a legend, and number formats short enough for a label. Sizes are for pictures about
// kSlideWidth pixels wide, so that a projected slide's title reads from the back of a hall.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/viz/canvas.h"

namespace rvr::viz {

inline constexpr int kSlideWidth = 1280;

// Per-pixel values, row 0 at the top.
struct ValueGrid {
  int width = 0, height = 0;
  std::vector<uint64_t> values;
  uint64_t at(int x, int y) const { return values[size_t(y) * size_t(width) + size_t(x)]; }
  uint64_t max() const;
  uint64_t sum() const;
};

// The values a heat map's colours span: lo (the colour map's bottom) to hi (its top), linear
// or logarithmic. Values beyond either end take that end's colour; `above` and `below` say
// that some did, and the colour bar's end labels say so (">=", "<=").
struct ColorScale {
  double lo = 0, hi = 0;
  bool log = false;  // lo >= 1
  bool above = false, below = false;
  // 0 to 1 along the map; 1 when the scale is empty (hi <= lo), so that a lone value is the top.
  float position(double v) const;
};
// 0 to max, linear.
inline ColorScale linear_scale(uint64_t max) { return {0.0, double(max)}; }

// Each pixel's value as viridis on `s` (0 at its bottom, dark; 1 at its top, yellow), at
// `scale` canvas pixels per value, top-left at (x, y). A zero is drawn in the theme's "empty"
// (black, or white in the light theme), so "no work" stands apart from the colour map's darkest.
void draw_heatmap(Canvas& canvas, int x, int y, const ValueGrid& grid, const ColorScale& s,
                  int scale = 1);
inline void draw_heatmap(Canvas& canvas, int x, int y, const ValueGrid& grid, uint64_t max,
                         int scale = 1) {
  draw_heatmap(canvas, x, y, grid, linear_scale(max), scale);
}

// A vertical colour bar of `s` from bottom to top, at least three labels high, with tick labels
// to its right: its ends ("hi unit" at the top) and between them the middle, or on a log scale
// the powers of ten, each where it keeps clear of the others. With them it is kColorBarWidth
// wide. Returns the height it took.
inline constexpr int kColorBarWidth = 150;
int draw_color_bar(Canvas& canvas, int x, int y, int h, const ColorScale& s, std::string_view unit);
inline int draw_color_bar(Canvas& canvas, int x, int y, int h, uint64_t max,
                          std::string_view unit) {
  return draw_color_bar(canvas, x, y, h, linear_scale(max), unit);
}
int color_bar_height(int h);

// A band across the top of the canvas: the title, and below it the subtitle wrapped to the
// canvas's width over at most two lines (a third would run past the band). title_height() is
// the band's height.
int title_height();
void draw_title(Canvas& canvas, std::string_view title, std::string_view subtitle);
// One line of body text and the gap below it: a panel's caption above the panel.
int label_height();

// A legend: a mark in each item's colour and its label, left to right, onto further rows
// when `width` is full. Returns its height; legend_height measures without drawing.
struct LegendItem {
  enum class Mark { Swatch, Outline, Line };
  Rgb color;
  std::string label;
  Mark mark = Mark::Swatch;
};
int draw_legend(Canvas& canvas, int x, int y, int width, const std::vector<LegendItem>& items);
int legend_height(int width, const std::vector<LegendItem>& items);

// The scale a pixel view enlarges its images by: `requested` when it is positive, else the
// largest whole number that keeps `pixels_wide` image pixels (plus what stands beside them)
// within kSlideWidth, and at least 1.
int view_scale(int requested, int pixels_wide, int beside = 0);

// "1234567" -> "1.23M", "12345" -> "12.3k", "999" -> "999".
std::string short_count(double n);
// "23.7 MB" (decimal megabytes, as the lecture counts them).
std::string megabytes_decimal(double bytes);
// "scenes/bunny.json at 320x240" (and ", 4 spp" when spp > 1): every title names its input.
std::string scene_and_size(std::string_view scene, int width, int height, int spp = 1);

}  // namespace rvr::viz
