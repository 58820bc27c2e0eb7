// SPDX-License-Identifier: Apache-2.0
#include "app/viz/canvas.h"

#include <algorithm>

#include "common/frame/frame.h"
#include "common/util/error.h"
#include "raster/lines.h"

namespace rvr::viz {

Rgb to_display(glm::vec3 linear) {
  return {linear_to_srgb8(linear.x), linear_to_srgb8(linear.y), linear_to_srgb8(linear.z)};
}

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw_input_error("a picture of " + std::to_string(width) + "x" + std::to_string(height) +
                      " pixels is out of range (1 to " + std::to_string(kMaxImageSide) +
                      " a side)");
  pixels_.assign(size_t(width) * size_t(height), background);
}

void Canvas::fill_rect(int x, int y, int w, int h, Rgb c) {
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = std::min(x + w, width_), y1 = std::min(y + h, height_);
  for (int yy = y0; yy < y1; ++yy)
    std::fill_n(pixels_.begin() + std::ptrdiff_t(yy) * width_ + x0, std::max(x1 - x0, 0), c);
}

void Canvas::frame_rect(int x, int y, int w, int h, Rgb c) {
  fill_rect(x, y, w, 1, c);
  fill_rect(x, y + h - 1, w, 1, c);
  fill_rect(x, y, 1, h, c);
  fill_rect(x + w - 1, y, 1, h, c);
}

void Canvas::line(glm::ivec2 a, glm::ivec2 b, Rgb c) {
  raster::draw_line_bresenham(a, b, [&](int x, int y) { set(x, y, c); });
}

void Canvas::paste(const Canvas& source, int x, int y) {
  for (int sy = 0; sy < source.height(); ++sy)
    for (int sx = 0; sx < source.width(); ++sx) set(x + sx, y + sy, source.at(sx, sy));
}

Image Canvas::to_image() const {
  Image image;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(pixels_.size());
  std::transform(pixels_.begin(), pixels_.end(), image.pixels.begin(), [](Rgb c) {
    return glm::vec3(srgb8_to_linear(c.r), srgb8_to_linear(c.g), srgb8_to_linear(c.b));
  });
  return image;
}

}  // namespace rvr::viz
