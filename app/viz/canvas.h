// SPDX-License-Identifier: Apache-2.0
#pragma once
// The teaching views' drawing surface: an 8-bit sRGB canvas with filled rectangles, lines and
// text (app/viz/font.h), written through common/image_io. Everything drawn is clipped to the
// canvas, so a caller may draw partly or wholly off it.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/image/image_file.h"

namespace rvr::viz {

// A display colour, 8-bit sRGB as it appears in the file.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kGrey{128, 128, 128};
inline constexpr Rgb kDarkGrey{48, 48, 48};
inline constexpr Rgb kPanel{24, 24, 28};  // the views' background
inline constexpr Rgb kRed{230, 50, 40};
inline constexpr Rgb kYellow{250, 220, 40};
inline constexpr Rgb kCyan{40, 200, 230};

// A linear RGB value (a render's colour) as it is displayed.
Rgb to_display(glm::vec3 linear);

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = kPanel);  // throws InputError if absurd
  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  Rgb at(int x, int y) const { return pixels_[size_t(y) * size_t(width_) + size_t(x)]; }

  void set(int x, int y, Rgb c) {
    if (contains(x, y)) pixels_[size_t(y) * size_t(width_) + size_t(x)] = c;
  }
  // [x, x + w) x [y, y + h), clipped.
  void fill_rect(int x, int y, int w, int h, Rgb c);
  // A one-pixel outline of the same rectangle.
  void frame_rect(int x, int y, int w, int h, Rgb c);
  // Both end pixels included (raster/lines.h's Bresenham).
  void line(glm::ivec2 a, glm::ivec2 b, Rgb c);
  // `source` pasted with its top-left corner at (x, y).
  void paste(const Canvas& source, int x, int y);

  Image to_image() const;  // linear RGB, for common/image_io
  void write(const std::string& path) const { write_image(path, to_image()); }

 private:
  int width_, height_;
  std::vector<Rgb> pixels_;
};

}  // namespace rvr::viz
