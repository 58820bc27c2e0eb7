// SPDX-License-Identifier: Apache-2.0
#pragma once
// The teaching views' drawing surface: an 8-bit sRGB canvas with filled rectangles, lines and
// text (app/viz/font.h), in a theme's colours (app/viz/theme.h), written through
// common/image_io, or, for a chart drawn only in rectangles, lines and text, as SVG
// (record_shapes). Everything drawn is clipped to the canvas, so a caller may draw partly or
// wholly off it; the text boxes are recorded as drawn, unclipped, so that a test can check
// that every label lies inside the picture and no two overlap.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "app/viz/rgb.h"
#include "app/viz/theme.h"
#include "common/image/image_file.h"

namespace rvr::viz {

// A linear RGB value (a render's colour) as it is displayed.
Rgb to_display(glm::vec3 linear);

// One block of text as draw_text drew it: its box, and what the SVG needs to draw it again.
struct TextBox {
  int x = 0, y = 0, width = 0, height = 0;
  std::string text;
  Rgb color;
  int size = 0;      // pixels to the em
  int baseline = 0;  // the first line's baseline, below y
  int line_height = 0;
  bool intersects(const TextBox& o) const {
    return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
  }
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = kPanel);  // throws InputError if absurd
  Canvas(int width, int height, const Theme& theme);
  int width() const { return width_; }
  int height() const { return height_; }
  const Theme& theme() const { return *theme_; }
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
  // (x, y) mixed towards c by coverage 0 to 255 (font.cpp's antialiased glyphs).
  void blend(int x, int y, Rgb c, uint8_t coverage);

  // The text drawn so far (draw_text adds each block), in order.
  void add_text(TextBox box);
  const std::vector<TextBox>& texts() const { return texts_; }

  // From here on, fill_rect, frame_rect, line and draw_text are kept as shapes too, for
  // write_svg; set, blend and paste are not, so a picture with pixels of its own is PNG only.
  void record_shapes();
  bool recording_shapes() const { return recording_; }

  Image to_image() const;  // linear RGB, for common/image_io
  // The PNG (or any format common/image_io writes); ".svg" writes the recorded shapes.
  void write(const std::string& path) const;
  // The recorded shapes and text as SVG 1.1, one <rect>, <line> or <text> each, in order.
  std::string svg() const;

 private:
  struct Shape {
    enum class Kind { Rect, Line, Text } kind;
    glm::ivec2 a{0}, b{0};  // a rectangle's corner and size, a line's ends
    Rgb color;
    size_t text = 0;  // into texts_
  };
  int width_, height_;
  Rgb background_;
  const Theme* theme_;
  std::vector<Rgb> pixels_;
  std::vector<TextBox> texts_;
  bool recording_ = false;
  std::vector<Shape> shapes_;
};

// Whether `path` names an SVG file (by its extension, any case).
bool is_svg_path(const std::string& path);

}  // namespace rvr::viz
