// SPDX-License-Identifier: Apache-2.0
#include "app/viz/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

#include "common/util/error.h"

namespace rvr::viz {

struct Font::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  void size(int pixels) const {
    if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixels)) != 0)
      throw_input_error("the font cannot be drawn at " + std::to_string(pixels) + " pixels");
  }
};

Font::Font(const std::string& path) : face_(std::make_unique<Face>()) {
  if (FT_Init_FreeType(&face_->library) != 0) throw_input_error("FreeType failed to start");
  if (FT_New_Face(face_->library, path.c_str(), 0, &face_->face) != 0)
    throw_input_error(path +
                      ": cannot read this font (the views' text needs DejaVu Sans: install "
                      "fonts-dejavu-core, or configure with -DRVR_FONT=another.ttf)");
}

Font::~Font() = default;

const Font::Glyph& Font::glyph(char32_t code, int size) const {
  const std::lock_guard lock(mutex_);
  const auto key = std::make_pair(size, code);
  if (const auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;
  face_->size(size);
  FT_Face face = face_->face;
  // FT_LOAD_RENDER: an 8-bit antialiased coverage bitmap; the hinter keeps stems on pixels.
  if (FT_Load_Char(face, FT_ULong(code), FT_LOAD_RENDER) != 0 &&
      FT_Load_Glyph(face, 0, FT_LOAD_RENDER) != 0)
    throw_input_error("the font has no glyph for U+" + std::to_string(uint32_t(code)));
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  Glyph g;
  g.width = int(bitmap.width);
  g.height = int(bitmap.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = int((slot->advance.x + 32) >> 6);
  g.coverage.resize(size_t(g.width) * size_t(g.height));
  for (int row = 0; row < g.height; ++row)
    std::copy_n(bitmap.buffer + std::ptrdiff_t(row) * bitmap.pitch, g.width,
                g.coverage.begin() + std::ptrdiff_t(row) * g.width);
  return glyphs_.emplace(key, std::move(g)).first->second;
}

Font::Metrics Font::metrics(int size) const {
  const std::lock_guard lock(mutex_);
  if (const auto found = metrics_.find(size); found != metrics_.end()) return found->second;
  face_->size(size);
  const FT_Size_Metrics& m = face_->face->size->metrics;  // 26.6 fixed point
  Metrics out;
  out.ascent = int((m.ascender + 63) >> 6);
  out.descent = int((-m.descender + 63) >> 6);
  out.line_height = std::max(int((m.height + 63) >> 6), out.ascent + out.descent);
  return metrics_.emplace(size, out).first->second;
}

const char* view_font_path() { return RVR_FONT; }

const Font& view_font() {
  static const Font font(view_font_path());
  return font;
}

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  for (size_t i = 0; i < text.size();) {
    const auto lead = uint8_t(text[i]);
    const int length = lead < 0x80         ? 1
                       : lead >> 5 == 0x6  ? 2
                       : lead >> 4 == 0xE  ? 3
                       : lead >> 3 == 0x1E ? 4
                                           : 0;
    char32_t code = length == 1   ? lead
                    : length == 2 ? lead & 0x1F
                    : length == 3 ? lead & 0x0F
                                  : lead & 0x07;
    bool valid = length > 0 && i + size_t(length) <= text.size();
    for (int k = 1; valid && k < length; ++k) {
      const auto next = uint8_t(text[i + size_t(k)]);
      valid = next >> 6 == 0x2;
      code = (code << 6) | (next & 0x3F);
    }
    out.push_back(valid ? code : U'\uFFFD');
    i += valid ? size_t(length) : 1;
  }
  return out;
}

namespace {

// The advance of one line (no '\n' in it).
int line_width(const Font& font, std::u32string_view line, int size) {
  int width = 0;
  for (const char32_t c : line) width += font.glyph(c, size).advance;
  return width;
}

}  // namespace

int draw_text(Canvas& canvas, int x, int y, std::string_view text, Rgb color, int size) {
  const Font& font = view_font();
  const Font::Metrics m = font.metrics(size);
  int pen = x, baseline = y + m.ascent;
  for (const char32_t c : decode_utf8(text)) {
    if (c == U'\n') {
      pen = x;
      baseline += m.line_height;
      continue;
    }
    const Font::Glyph& g = font.glyph(c, size);
    for (int row = 0; row < g.height; ++row)
      for (int col = 0; col < g.width; ++col)
        if (const uint8_t a = g.coverage[size_t(row) * size_t(g.width) + size_t(col)])
          canvas.blend(pen + g.left + col, baseline - g.top + row, color, a);
    pen += g.advance;
  }
  canvas.add_text({x, y, text_width(text, size), text_height(text, size), std::string(text), color,
                   size, y + m.ascent, m.line_height});
  return pen;
}

int text_width(std::string_view text, int size) {
  const Font& font = view_font();
  const std::u32string all = decode_utf8(text);
  int widest = 0;
  for (size_t start = 0; start <= all.size();) {
    const size_t end = std::min(all.find(U'\n', start), all.size());
    widest = std::max(widest,
                      line_width(font, std::u32string_view(all).substr(start, end - start), size));
    start = end + 1;
  }
  return widest;
}

int line_height(int size) { return view_font().metrics(size).line_height; }

int text_height(std::string_view text, int size) {
  return int(1 + std::count(text.begin(), text.end(), '\n')) * line_height(size);
}

std::string wrap_text(std::string_view text, int width, int size) {
  std::string out, line;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view word = text.substr(start, end - start);
    const std::string candidate = line.empty() ? std::string(word) : line + " " + std::string(word);
    if (!line.empty() && text_width(candidate, size) > width) {
      out += line + "\n";
      line = std::string(word);
    } else {
      line = candidate;
    }
    start = end + 1;
  }
  return out + line;
}

}  // namespace rvr::viz
