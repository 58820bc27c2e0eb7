// SPDX-License-Identifier: Apache-2.0
#include "app/viz/canvas.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "common/frame/frame.h"
#include "common/util/error.h"
#include "common/util/output_file.h"
#include "raster/lines.h"

namespace rvr::viz {

namespace {

std::string hex(Rgb c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

// Text as XML character data.
std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  return out;
}

}  // namespace

Rgb to_display(glm::vec3 linear) {
  return {linear_to_srgb8(linear.x), linear_to_srgb8(linear.y), linear_to_srgb8(linear.z)};
}

Rgb blend(Rgb under, Rgb over, uint8_t coverage) {
  auto mix = [&](uint8_t u, uint8_t o) {
    return uint8_t((u * (255 - coverage) + o * coverage + 127) / 255);
  };
  return {mix(under.r, over.r), mix(under.g, over.g), mix(under.b, over.b)};
}

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), background_(background), theme_(&dark_theme()) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw_input_error("a picture of " + std::to_string(width) + "x" + std::to_string(height) +
                      " pixels is out of range (1 to " + std::to_string(kMaxImageSide) +
                      " a side)");
  pixels_.assign(size_t(width) * size_t(height), background);
}

Canvas::Canvas(int width, int height, const Theme& theme)
    : Canvas(width, height, theme.background) {
  theme_ = &theme;
}

void Canvas::fill_rect(int x, int y, int w, int h, Rgb c) {
  if (recording_ && w > 0 && h > 0) shapes_.push_back({Shape::Kind::Rect, {x, y}, {w, h}, c});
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
  if (recording_) shapes_.push_back({Shape::Kind::Line, a, b, c});
  raster::draw_line_bresenham(a, b, [&](int x, int y) { set(x, y, c); });
}

void Canvas::paste(const Canvas& source, int x, int y) {
  for (int sy = 0; sy < source.height(); ++sy)
    for (int sx = 0; sx < source.width(); ++sx) set(x + sx, y + sy, source.at(sx, sy));
}

void Canvas::blend(int x, int y, Rgb c, uint8_t coverage) {
  if (contains(x, y)) set(x, y, viz::blend(at(x, y), c, coverage));
}

void Canvas::add_text(TextBox box) {
  if (box.text.empty()) return;
  texts_.push_back(std::move(box));
  if (recording_) shapes_.push_back({Shape::Kind::Text, {}, {}, {}, texts_.size() - 1});
}

void Canvas::record_shapes() { recording_ = true; }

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

void Canvas::write(const std::string& path) const {
  if (!is_svg_path(path)) {
    write_image(path, to_image());
    return;
  }
  OutputFile file(path);
  file.write(svg());
  file.commit();
}

std::string Canvas::svg() const {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width_
    << "\" height=\"" << height_ << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << width_ << "\" height=\"" << height_ << "\" fill=\""
    << hex(background_) << "\"/>\n";
  for (const Shape& shape : shapes_) switch (shape.kind) {
      case Shape::Kind::Rect:
        s << "<rect x=\"" << shape.a.x << "\" y=\"" << shape.a.y << "\" width=\"" << shape.b.x
          << "\" height=\"" << shape.b.y << "\" fill=\"" << hex(shape.color) << "\"/>\n";
        break;
      case Shape::Kind::Line:  // through the pixel centres, as Bresenham's pixels lie
        s << "<line x1=\"" << shape.a.x + 0.5 << "\" y1=\"" << shape.a.y + 0.5 << "\" x2=\""
          << shape.b.x + 0.5 << "\" y2=\"" << shape.b.y + 0.5 << "\" stroke=\"" << hex(shape.color)
          << "\" stroke-width=\"1\"/>\n";
        break;
      case Shape::Kind::Text: {
        const TextBox& t = texts_[shape.text];
        std::istringstream lines(t.text);
        std::string line;
        for (int i = 0; std::getline(lines, line); ++i)
          s << "<text x=\"" << t.x << "\" y=\"" << t.baseline + i * t.line_height
            << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"" << t.size << "\" fill=\""
            << hex(t.color) << "\" xml:space=\"preserve\">" << escaped(line) << "</text>\n";
        break;
      }
    }
  s << "</svg>\n";
  return s.str();
}

bool is_svg_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return tail == ".svg";
}

}  // namespace rvr::viz
